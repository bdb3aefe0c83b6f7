blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.016
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: green
  pos:
  - -0.032
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_3
  type: brick_2x2
  color: yellow
  pos:
  - -0.016
  - 0.116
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
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - 0.0
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: yellow
  pos:
  - 0.0
  - 0.116
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 4x2_brick_6
  type: brick_4x2
  color: yellow
  pos:
  - 0.2519
  - -0.1169
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: green
  pos:
  - 0.3685
  - -0.1213
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.4935
  - -0.1283
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - 0.6198
  - -0.1158
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.2508
  - -0.2121
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: yellow
  pos:
  - 0.3806
  - -0.2131
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
