blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: red
  pos:
  - 0.0
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_2
  type: brick_2x2
  color: red
  pos:
  - -0.032
  - 0.164
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: blue
  pos:
  - -0.016
  - 0.18
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - -0.016
  - 0.196
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: red
  pos:
  - 0.2603
  - -0.1297
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: red
  pos:
  - 0.3722
  - -0.1309
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: blue
  pos:
  - 0.5006
  - -0.1152
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.6159
  - -0.1167
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
