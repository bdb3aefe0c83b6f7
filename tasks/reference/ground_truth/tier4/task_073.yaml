blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.0
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - -0.032
  - 0.116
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
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.016
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - -0.016
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - -0.032
  - 0.1
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 4x2_brick_3
  type: brick_4x2
  color: blue
  pos:
  - 0.2662
  - -0.1316
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - 0.3889
  - -0.1134
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.5074
  - -0.1167
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - 0.6096
  - -0.1143
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.2707
  - -0.1977
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - 0.384
  - -0.2155
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
