blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: green
  pos:
  - -0.032
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - 0.0
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - -0.016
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
  - -0.016
  - 0.1
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - -0.048
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_6
  type: brick_4x2
  color: red
  pos:
  - -0.016
  - 0.132
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 4x2_brick_6
  type: brick_4x2
  color: red
  pos:
  - 0.2661
  - -0.1224
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.3836
  - -0.1261
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.4951
  - -0.1106
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.6175
  - -0.1285
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - 0.2698
  - -0.2152
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_1
  type: brick_2x2
  color: green
  pos:
  - 0.3766
  - -0.2004
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
