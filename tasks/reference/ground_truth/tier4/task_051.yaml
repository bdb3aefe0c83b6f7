blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.032
  - 0.196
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
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.0
  - 0.164
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_4
  type: brick_4x2
  color: red
  pos:
  - 0.032
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - -0.016
  - 0.18
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: red
  pos:
  - 0.016
  - 0.164
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - 0.064
  - 0.164
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 4x2_brick_4
  type: brick_4x2
  color: red
  pos:
  - 0.261
  - -0.1201
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: green
  pos:
  - 0.3873
  - -0.1164
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.4938
  - -0.112
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.6133
  - -0.1201
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: red
  pos:
  - 0.27
  - -0.2018
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.3798
  - -0.2095
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - 0.4988
  - -0.2079
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
