blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: green
  pos:
  - -0.032
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - -0.064
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - -0.048
  - 0.18
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_4
  type: brick_4x2
  color: green
  pos:
  - -0.048
  - 0.18
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - -0.048
  - 0.164
  - 0.0573
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.2635
  - -0.1144
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: green
  pos:
  - 0.3778
  - -0.1161
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: green
  pos:
  - 0.4942
  - -0.1169
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - 0.6286
  - -0.1244
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - 0.2648
  - -0.2159
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
