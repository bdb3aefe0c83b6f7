blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - -0.032
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - -0.08
  - 0.084
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: green
  pos:
  - -0.08
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - -0.08
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - -0.032
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_6
  type: brick_4x2
  color: green
  pos:
  - -0.064
  - 0.084
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: yellow
  pos:
  - -0.048
  - 0.132
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: green
  pos:
  - -0.048
  - 0.132
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.256
  - -0.125
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: yellow
  pos:
  - 0.3726
  - -0.1217
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: green
  pos:
  - 0.5025
  - -0.1278
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: green
  pos:
  - 0.6122
  - -0.124
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: green
  pos:
  - 0.2508
  - -0.2043
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - 0.3889
  - -0.2165
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - 0.4921
  - -0.1988
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - 0.6247
  - -0.2175
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
