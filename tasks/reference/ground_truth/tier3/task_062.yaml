blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - -0.016
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: red
  pos:
  - 0.0
  - 0.212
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
  - 0.196
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - -0.032
  - 0.196
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - 0.2524
  - -0.1238
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: green
  pos:
  - 0.3757
  - -0.1132
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.4928
  - -0.1092
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: red
  pos:
  - 0.6305
  - -0.1123
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
