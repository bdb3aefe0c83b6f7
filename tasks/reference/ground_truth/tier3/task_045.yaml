blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - 0.016
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: red
  pos:
  - -0.016
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_3
  type: brick_2x2
  color: blue
  pos:
  - 0.0
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: yellow
  pos:
  - 0.0
  - 0.164
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 4x2_brick_2
  type: brick_4x2
  color: red
  pos:
  - 0.2613
  - -0.1232
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: blue
  pos:
  - 0.368
  - -0.1212
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: yellow
  pos:
  - 0.4961
  - -0.1085
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - 0.6256
  - -0.125
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
