blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.016
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - -0.032
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.016
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: blue
  pos:
  - 0.0
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - -0.016
  - 0.1
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_6
  type: brick_4x2
  color: green
  pos:
  - 0.032
  - 0.1
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_7
  type: brick_2x2
  color: red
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
  - 90
initial_blocks:
- name: 4x2_brick_4
  type: brick_4x2
  color: blue
  pos:
  - 0.269
  - -0.1221
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - 0.3686
  - -0.1253
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: blue
  pos:
  - 0.4886
  - -0.1152
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.6257
  - -0.1239
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: green
  pos:
  - 0.2672
  - -0.2154
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - 0.3855
  - -0.209
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: red
  pos:
  - 0.4959
  - -0.2123
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.6277
  - -0.2177
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
