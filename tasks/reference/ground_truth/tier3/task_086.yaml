blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: red
  pos:
  - 0.0
  - 0.164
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
  - 0.196
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_3
  type: brick_2x2
  color: yellow
  pos:
  - 0.016
  - 0.196
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: blue
  pos:
  - 0.0
  - 0.18
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.016
  - 0.196
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_6
  type: brick_4x2
  color: red
  pos:
  - -0.016
  - 0.18
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_7
  type: brick_2x2
  color: yellow
  pos:
  - 0.016
  - 0.164
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: yellow
  pos:
  - 0.0
  - 0.196
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - 0.2708
  - -0.1268
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: yellow
  pos:
  - 0.3731
  - -0.1157
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: yellow
  pos:
  - 0.498
  - -0.1084
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.6178
  - -0.1162
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: yellow
  pos:
  - 0.2686
  - -0.1973
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: red
  pos:
  - 0.3892
  - -0.2063
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: blue
  pos:
  - 0.5062
  - -0.2167
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: red
  pos:
  - 0.6244
  - -0.2181
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
