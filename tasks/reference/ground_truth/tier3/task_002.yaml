blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: blue
  pos:
  - -0.016
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: red
  pos:
  - 0.0
  - 0.084
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - -0.032
  - 0.084
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_4
  type: brick_4x2
  color: red
  pos:
  - 0.0
  - 0.1
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - -0.032
  - 0.132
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
  - 0.068
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_7
  type: brick_4x2
  color: green
  pos:
  - -0.016
  - 0.084
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: yellow
  pos:
  - 0.0
  - 0.084
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: blue
  pos:
  - 0.2573
  - -0.1251
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.3877
  - -0.1095
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: green
  pos:
  - 0.5026
  - -0.1103
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: red
  pos:
  - 0.6202
  - -0.1218
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - 0.2689
  - -0.2081
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - 0.3782
  - -0.204
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: red
  pos:
  - 0.49
  - -0.1985
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: yellow
  pos:
  - 0.6254
  - -0.2049
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
