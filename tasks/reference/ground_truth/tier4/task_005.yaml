blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - -0.032
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: green
  pos:
  - -0.016
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - -0.032
  - 0.18
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_4
  type: brick_4x2
  color: blue
  pos:
  - -0.032
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - -0.064
  - 0.132
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: yellow
  pos:
  - -0.064
  - 0.132
  - 0.0573
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 4x2_brick_6
  type: brick_4x2
  color: yellow
  pos:
  - 0.2719
  - -0.1285
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: green
  pos:
  - 0.3711
  - -0.1189
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: blue
  pos:
  - 0.4925
  - -0.1176
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.6106
  - -0.1118
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.2505
  - -0.2161
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.3782
  - -0.2147
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
