blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: green
  pos:
  - 0.0
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.0
  - 0.084
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: yellow
  pos:
  - 0.0
  - 0.1
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.0
  - 0.084
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.2487
  - -0.1151
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.3869
  - -0.1125
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: green
  pos:
  - 0.5015
  - -0.1315
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: yellow
  pos:
  - 0.625
  - -0.1087
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
