blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: yellow
  pos:
  - 0.048
  - 0.1
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - 0.016
  - 0.084
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: green
  pos:
  - 0.016
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_4
  type: brick_4x2
  color: blue
  pos:
  - 0.016
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - 0.032
  - 0.084
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - 0.0
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_7
  type: brick_2x2
  color: yellow
  pos:
  - 0.032
  - 0.1
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: blue
  pos:
  - 0.032
  - 0.132
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - 0.2679
  - -0.1132
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - 0.3856
  - -0.1283
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: blue
  pos:
  - 0.5006
  - -0.1194
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: yellow
  pos:
  - 0.6206
  - -0.119
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: yellow
  pos:
  - 0.2516
  - -0.2153
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: blue
  pos:
  - 0.3716
  - -0.2129
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - 0.5056
  - -0.2143
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: green
  pos:
  - 0.6085
  - -0.2085
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
