blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: blue
  pos:
  - -0.048
  - 0.164
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_2
  type: brick_2x2
  color: red
  pos:
  - -0.016
  - 0.164
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - -0.064
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - -0.032
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - -0.048
  - 0.164
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - -0.016
  - 0.164
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - 0.266
  - -0.1234
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.3745
  - -0.129
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: red
  pos:
  - 0.4887
  - -0.1116
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - 0.6227
  - -0.1191
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - 0.2683
  - -0.2111
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_1
  type: brick_2x2
  color: blue
  pos:
  - 0.3796
  - -0.2171
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
