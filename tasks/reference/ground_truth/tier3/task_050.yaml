blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: green
  pos:
  - -0.016
  - 0.164
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: red
  pos:
  - -0.048
  - 0.196
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: blue
  pos:
  - -0.016
  - 0.196
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: red
  pos:
  - -0.032
  - 0.196
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: red
  pos:
  - -0.016
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - -0.048
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - -0.048
  - 0.18
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: red
  pos:
  - -0.016
  - 0.18
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 2x2_brick_3
  type: brick_2x2
  color: blue
  pos:
  - 0.259
  - -0.1241
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - 0.3896
  - -0.1094
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - 0.5037
  - -0.125
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: red
  pos:
  - 0.6267
  - -0.111
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: green
  pos:
  - 0.2499
  - -0.2001
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: red
  pos:
  - 0.3771
  - -0.2059
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: red
  pos:
  - 0.5038
  - -0.213
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: red
  pos:
  - 0.6098
  - -0.1988
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
