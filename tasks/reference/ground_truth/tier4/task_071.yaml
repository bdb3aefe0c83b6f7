blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.048
  - 0.164
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_2
  type: brick_2x2
  color: blue
  pos:
  - 0.016
  - 0.164
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.048
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_4
  type: brick_4x2
  color: red
  pos:
  - 0.016
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - 0.032
  - 0.148
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_6
  type: brick_2x2
  color: red
  pos:
  - 0.064
  - 0.132
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.2673
  - -0.1206
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: red
  pos:
  - 0.3694
  - -0.111
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - 0.5039
  - -0.1192
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.6186
  - -0.1111
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: blue
  pos:
  - 0.248
  - -0.2127
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: red
  pos:
  - 0.3758
  - -0.2076
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
