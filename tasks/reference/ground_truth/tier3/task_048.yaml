blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - 0.0
  - 0.132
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
  - 0.1
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: yellow
  pos:
  - 0.016
  - 0.116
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
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 2x2_brick_3
  type: brick_2x2
  color: yellow
  pos:
  - 0.2666
  - -0.1191
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - 0.3754
  - -0.1299
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - 0.4983
  - -0.1248
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: blue
  pos:
  - 0.6289
  - -0.1242
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
