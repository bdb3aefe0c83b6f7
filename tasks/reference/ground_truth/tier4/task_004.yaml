blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.0
  - 0.1
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: green
  pos:
  - -0.032
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_3
  type: brick_2x2
  color: green
  pos:
  - -0.016
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.032
  - 0.1
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - -0.048
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: red
  pos:
  - -0.064
  - 0.132
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 2x2_brick_3
  type: brick_2x2
  color: green
  pos:
  - 0.2619
  - -0.1257
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - 0.3913
  - -0.1287
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: red
  pos:
  - 0.5049
  - -0.1158
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.621
  - -0.1254
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.248
  - -0.1988
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: green
  pos:
  - 0.384
  - -0.205
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
