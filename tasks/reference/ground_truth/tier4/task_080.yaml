blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - -0.016
  - 0.132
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
- name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - 0.016
  - 0.196
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: green
  pos:
  - -0.016
  - 0.18
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - -0.032
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - -0.016
  - 0.164
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_7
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
- name: 4x2_brick_8
  type: brick_4x2
  color: blue
  pos:
  - -0.032
  - 0.196
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - 0.2523
  - -0.1122
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: blue
  pos:
  - 0.3698
  - -0.1272
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - 0.5025
  - -0.129
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: green
  pos:
  - 0.6195
  - -0.1091
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: green
  pos:
  - 0.2494
  - -0.2133
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.3709
  - -0.2157
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - 0.5115
  - -0.2108
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - 0.6257
  - -0.2156
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
