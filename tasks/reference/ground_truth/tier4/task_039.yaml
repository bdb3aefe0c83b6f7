blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - -0.032
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_2
  type: brick_2x2
  color: green
  pos:
  - -0.032
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.0
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - -0.016
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - -0.048
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - -0.048
  - 0.18
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_7
  type: brick_2x2
  color: red
  pos:
  - -0.032
  - 0.148
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - 0.2712
  - -0.1214
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: green
  pos:
  - 0.3718
  - -0.1175
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.4953
  - -0.1241
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - 0.619
  - -0.1222
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - 0.2528
  - -0.219
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: red
  pos:
  - 0.3833
  - -0.2043
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - 0.5026
  - -0.2145
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
