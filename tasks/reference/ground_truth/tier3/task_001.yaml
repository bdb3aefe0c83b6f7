blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: blue
  pos:
  - -0.032
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - -0.016
  - 0.084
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
  - -0.016
  - 0.1
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: blue
  pos:
  - 0.269
  - -0.1081
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.3782
  - -0.1271
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - 0.503
  - -0.1163
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: yellow
  pos:
  - 0.6155
  - -0.1316
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
