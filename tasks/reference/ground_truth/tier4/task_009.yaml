blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: green
  pos:
  - 0.0
  - 0.196
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - 0.032
  - 0.196
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.016
  - 0.212
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - 0.048
  - 0.196
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.016
  - 0.18
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - 0.032
  - 0.18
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
  - 0.2587
  - -0.1104
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - 0.3895
  - -0.1141
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.495
  - -0.1099
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - 0.6291
  - -0.1214
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: green
  pos:
  - 0.258
  - -0.2048
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.3774
  - -0.2101
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
