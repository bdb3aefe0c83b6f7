blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - 0.016
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - 0.048
  - 0.212
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: blue
  pos:
  - 0.096
  - 0.212
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.064
  - 0.196
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - 0.016
  - 0.196
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_6
  type: brick_2x2
  color: red
  pos:
  - 0.048
  - 0.228
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: yellow
  pos:
  - 0.048
  - 0.212
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: yellow
  pos:
  - 0.048
  - 0.18
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_9
  type: brick_4x2
  color: blue
  pos:
  - 0.048
  - 0.212
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_10
  type: brick_4x2
  color: red
  pos:
  - 0.048
  - 0.164
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 4x2_brick_10
  type: brick_4x2
  color: red
  pos:
  - 0.254
  - -0.1239
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.3891
  - -0.1087
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: yellow
  pos:
  - 0.5083
  - -0.1178
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - 0.6224
  - -0.1299
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - 0.2642
  - -0.2056
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - 0.3854
  - -0.2164
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_9
  type: brick_4x2
  color: blue
  pos:
  - 0.4963
  - -0.213
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: red
  pos:
  - 0.6319
  - -0.205
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: blue
  pos:
  - 0.2649
  - -0.2927
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: yellow
  pos:
  - 0.3697
  - -0.3051
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
