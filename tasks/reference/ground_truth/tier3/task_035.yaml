blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: blue
  pos:
  - -0.016
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_2
  type: brick_2x2
  color: blue
  pos:
  - -0.016
  - 0.212
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.032
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: blue
  pos:
  - 0.0
  - 0.18
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: green
  pos:
  - -0.016
  - 0.228
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - 0.048
  - 0.196
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_7
  type: brick_4x2
  color: yellow
  pos:
  - -0.016
  - 0.196
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_8
  type: brick_2x2
  color: green
  pos:
  - -0.016
  - 0.244
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: blue
  pos:
  - 0.25
  - -0.1303
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: blue
  pos:
  - 0.387
  - -0.124
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: green
  pos:
  - 0.4937
  - -0.1243
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.6288
  - -0.1317
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: green
  pos:
  - 0.2576
  - -0.2156
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: blue
  pos:
  - 0.3754
  - -0.2112
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: yellow
  pos:
  - 0.5051
  - -0.204
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - 0.6226
  - -0.1968
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
