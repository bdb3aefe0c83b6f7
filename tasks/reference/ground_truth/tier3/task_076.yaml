blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: yellow
  pos:
  - 0.0
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - -0.048
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.0
  - 0.084
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_4
  type: brick_2x2
  color: yellow
  pos:
  - -0.016
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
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
- name: 4x2_brick_6
  type: brick_4x2
  color: red
  pos:
  - -0.064
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_7
  type: brick_2x2
  color: red
  pos:
  - -0.016
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - 0.2567
  - -0.1264
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - 0.3802
  - -0.1238
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.491
  - -0.125
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: red
  pos:
  - 0.6246
  - -0.1278
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: yellow
  pos:
  - 0.2612
  - -0.1981
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: red
  pos:
  - 0.389
  - -0.2094
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: yellow
  pos:
  - 0.491
  - -0.2063
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
