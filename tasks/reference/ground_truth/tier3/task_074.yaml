blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: yellow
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
  color: yellow
  pos:
  - -0.032
  - 0.1
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_3
  type: brick_2x2
  color: green
  pos:
  - 0.0
  - 0.084
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - -0.048
  - 0.1
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - -0.016
  - 0.1
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - -0.048
  - 0.084
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - -0.032
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: blue
  pos:
  - -0.016
  - 0.084
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - 0.2714
  - -0.1094
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.3861
  - -0.1279
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - 0.5073
  - -0.1084
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - 0.6133
  - -0.1132
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: green
  pos:
  - 0.2699
  - -0.2029
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - 0.3744
  - -0.197
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - 0.4979
  - -0.2001
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: blue
  pos:
  - 0.6171
  - -0.1972
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
