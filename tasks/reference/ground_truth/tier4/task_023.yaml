blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: green
  pos:
  - 0.032
  - 0.1
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.064
  - 0.068
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.064
  - 0.084
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_4
  type: brick_4x2
  color: blue
  pos:
  - 0.032
  - 0.068
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_5
  type: brick_4x2
  color: red
  pos:
  - 0.032
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - 0.08
  - 0.052
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - 0.2486
  - -0.1206
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: red
  pos:
  - 0.3855
  - -0.1277
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.4985
  - -0.1166
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: green
  pos:
  - 0.6181
  - -0.1244
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: blue
  pos:
  - 0.261
  - -0.2011
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.3817
  - -0.213
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
