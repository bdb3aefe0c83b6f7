blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.0
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_2
  type: brick_4x2
  color: green
  pos:
  - 0.048
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - -0.032
  - 0.1
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.032
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - 0.0
  - 0.084
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: yellow
  pos:
  - 0.016
  - 0.1
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_7
  type: brick_4x2
  color: yellow
  pos:
  - -0.016
  - 0.068
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_8
  type: brick_2x2
  color: blue
  pos:
  - -0.016
  - 0.052
  - 0.0573
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 4x2_brick_6
  type: brick_4x2
  color: yellow
  pos:
  - 0.2523
  - -0.1147
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - 0.3845
  - -0.1117
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.4913
  - -0.123
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: blue
  pos:
  - 0.6149
  - -0.12
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.262
  - -0.1974
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - 0.3791
  - -0.2023
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: green
  pos:
  - 0.4895
  - -0.2113
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: yellow
  pos:
  - 0.6191
  - -0.2121
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
