blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - -0.048
  - 0.164
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_2
  type: brick_2x2
  color: red
  pos:
  - -0.08
  - 0.164
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - -0.096
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - -0.064
  - 0.18
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - -0.08
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - -0.08
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - -0.048
  - 0.196
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: yellow
  pos:
  - -0.096
  - 0.148
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_9
  type: brick_2x2
  color: red
  pos:
  - -0.08
  - 0.196
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_10
  type: brick_4x2
  color: red
  pos:
  - -0.048
  - 0.148
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_11
  type: brick_2x2
  color: red
  pos:
  - -0.08
  - 0.132
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - 0.2689
  - -0.1199
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - 0.3746
  - -0.1289
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: red
  pos:
  - 0.4904
  - -0.1107
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_10
  type: brick_4x2
  color: red
  pos:
  - 0.6143
  - -0.1176
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: yellow
  pos:
  - 0.2694
  - -0.218
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_9
  type: brick_2x2
  color: red
  pos:
  - 0.373
  - -0.2174
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - 0.5112
  - -0.2198
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - 0.6158
  - -0.2019
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.2664
  - -0.3067
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.3752
  - -0.2981
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_11
  type: brick_2x2
  color: red
  pos:
  - 0.5029
  - -0.3013
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
