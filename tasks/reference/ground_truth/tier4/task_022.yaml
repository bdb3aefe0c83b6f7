blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - -0.032
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: blue
  pos:
  - -0.048
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_3
  type: brick_2x2
  color: blue
  pos:
  - -0.032
  - 0.212
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - -0.048
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - -0.032
  - 0.196
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: green
  pos:
  - -0.016
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: red
  pos:
  - -0.032
  - 0.164
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_8
  type: brick_2x2
  color: blue
  pos:
  - 0.0
  - 0.196
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_9
  type: brick_2x2
  color: yellow
  pos:
  - -0.048
  - 0.164
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_10
  type: brick_2x2
  color: yellow
  pos:
  - 0.0
  - 0.212
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_11
  type: brick_4x2
  color: green
  pos:
  - -0.048
  - 0.164
  - 0.0764
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - 0.2542
  - -0.1169
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - 0.3758
  - -0.1246
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_10
  type: brick_2x2
  color: yellow
  pos:
  - 0.5105
  - -0.1154
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: blue
  pos:
  - 0.6153
  - -0.1255
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - 0.2661
  - -0.2036
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: green
  pos:
  - 0.3842
  - -0.2004
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: blue
  pos:
  - 0.5023
  - -0.2023
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: blue
  pos:
  - 0.6243
  - -0.2171
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: red
  pos:
  - 0.2612
  - -0.2869
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_9
  type: brick_2x2
  color: yellow
  pos:
  - 0.3783
  - -0.302
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_11
  type: brick_4x2
  color: green
  pos:
  - 0.5022
  - -0.3009
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
