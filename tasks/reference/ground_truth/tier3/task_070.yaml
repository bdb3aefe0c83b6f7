blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: red
  pos:
  - 0.032
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - 0.064
  - 0.1
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_3
  type: brick_2x2
  color: blue
  pos:
  - 0.048
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - 0.048
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: red
  pos:
  - 0.048
  - 0.116
  - 0.0573
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 2x2_brick_5
  type: brick_2x2
  color: red
  pos:
  - 0.2562
  - -0.1271
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: red
  pos:
  - 0.3767
  - -0.1203
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: blue
  pos:
  - 0.4894
  - -0.1277
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - 0.6311
  - -0.114
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - 0.2523
  - -0.1972
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
