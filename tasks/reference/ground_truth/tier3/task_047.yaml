blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - -0.016
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - -0.016
  - 0.228
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_3
  type: brick_2x2
  color: green
  pos:
  - 0.016
  - 0.212
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.0
  - 0.228
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: red
  pos:
  - -0.016
  - 0.196
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - 0.016
  - 0.196
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_7
  type: brick_2x2
  color: yellow
  pos:
  - -0.032
  - 0.244
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: blue
  pos:
  - -0.016
  - 0.212
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_9
  type: brick_4x2
  color: blue
  pos:
  - -0.032
  - 0.212
  - 0.0573
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_10
  type: brick_4x2
  color: yellow
  pos:
  - 0.0
  - 0.212
  - 0.0573
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_11
  type: brick_2x2
  color: red
  pos:
  - -0.048
  - 0.228
  - 0.0764
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 2x2_brick_7
  type: brick_2x2
  color: yellow
  pos:
  - 0.2493
  - -0.1125
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_10
  type: brick_4x2
  color: yellow
  pos:
  - 0.3874
  - -0.111
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - 0.4978
  - -0.1227
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: red
  pos:
  - 0.6178
  - -0.1204
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_9
  type: brick_4x2
  color: blue
  pos:
  - 0.2657
  - -0.2191
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.374
  - -0.2182
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_11
  type: brick_2x2
  color: red
  pos:
  - 0.5067
  - -0.2037
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: blue
  pos:
  - 0.6085
  - -0.2165
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - 0.2691
  - -0.307
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.3685
  - -0.296
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: green
  pos:
  - 0.5079
  - -0.2988
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
