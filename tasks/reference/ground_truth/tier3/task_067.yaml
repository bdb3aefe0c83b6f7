blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - -0.016
  - 0.164
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - 0.0
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.0
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.0
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: red
  pos:
  - -0.016
  - 0.148
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - 0.016
  - 0.148
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - 0.2619
  - -0.1124
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: red
  pos:
  - 0.391
  - -0.128
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - 0.4888
  - -0.1294
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.6187
  - -0.1259
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - 0.2548
  - -0.2115
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.3808
  - -0.2126
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
