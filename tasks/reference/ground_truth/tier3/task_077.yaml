blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - 0.032
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.016
  - 0.196
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.016
  - 0.18
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_4
  type: brick_2x2
  color: red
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
  - 0.2552
  - -0.1247
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - 0.3749
  - -0.1237
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.5043
  - -0.1111
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.6233
  - -0.1281
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
