blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: yellow
  pos:
  - 0.032
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_2
  type: brick_2x2
  color: blue
  pos:
  - 0.0
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - 0.016
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.016
  - 0.148
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.2514
  - -0.1256
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: blue
  pos:
  - 0.3828
  - -0.1151
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: yellow
  pos:
  - 0.5042
  - -0.1184
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - 0.612
  - -0.1168
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
