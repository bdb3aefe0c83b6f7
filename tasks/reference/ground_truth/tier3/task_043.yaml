blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - 0.016
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.048
  - 0.084
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.048
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_4
  type: brick_4x2
  color: red
  pos:
  - 0.048
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - 0.016
  - 0.1
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_6
  type: brick_2x2
  color: green
  pos:
  - 0.016
  - 0.084
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: yellow
  pos:
  - 0.048
  - 0.1
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_8
  type: brick_2x2
  color: blue
  pos:
  - 0.016
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - 0.2501
  - -0.1144
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: red
  pos:
  - 0.383
  - -0.1159
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: yellow
  pos:
  - 0.4992
  - -0.1216
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: green
  pos:
  - 0.6179
  - -0.1212
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - 0.2697
  - -0.2179
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.3862
  - -0.2188
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: blue
  pos:
  - 0.5087
  - -0.2057
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.6276
  - -0.2164
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
