blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: yellow
  pos:
  - -0.016
  - 0.1
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: green
  pos:
  - -0.064
  - 0.068
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - -0.064
  - 0.1
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - -0.08
  - 0.052
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - -0.08
  - 0.052
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: red
  pos:
  - -0.096
  - 0.068
  - 0.0573
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - 0.2583
  - -0.1238
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: yellow
  pos:
  - 0.3688
  - -0.1298
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.5096
  - -0.1187
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: green
  pos:
  - 0.6177
  - -0.1302
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - 0.2704
  - -0.2159
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: red
  pos:
  - 0.3761
  - -0.2128
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
