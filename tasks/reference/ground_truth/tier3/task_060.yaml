blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: green
  pos:
  - -0.032
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_2
  type: brick_2x2
  color: green
  pos:
  - -0.064
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: green
  pos:
  - -0.016
  - 0.164
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - -0.032
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: red
  pos:
  - -0.016
  - 0.18
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - -0.08
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_7
  type: brick_2x2
  color: yellow
  pos:
  - -0.016
  - 0.164
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 2x2_brick_3
  type: brick_2x2
  color: green
  pos:
  - 0.2517
  - -0.1139
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: green
  pos:
  - 0.388
  - -0.108
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: red
  pos:
  - 0.4922
  - -0.1186
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: yellow
  pos:
  - 0.6149
  - -0.1224
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - 0.2573
  - -0.2032
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.3897
  - -0.2046
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_1
  type: brick_2x2
  color: green
  pos:
  - 0.489
  - -0.2145
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
