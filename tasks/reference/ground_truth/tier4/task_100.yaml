blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: green
  pos:
  - 0.0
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
  - 0.048
  - 0.116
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
  - 0.1
  - 0.0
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
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - 0.048
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - 0.032
  - 0.084
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: yellow
  pos:
  - 0.016
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: yellow
  pos:
  - 0.064
  - 0.148
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_9
  type: brick_4x2
  color: red
  pos:
  - 0.016
  - 0.116
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_10
  type: brick_4x2
  color: green
  pos:
  - 0.064
  - 0.132
  - 0.0573
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_11
  type: brick_4x2
  color: blue
  pos:
  - 0.016
  - 0.116
  - 0.0764
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 4x2_brick_9
  type: brick_4x2
  color: red
  pos:
  - 0.2657
  - -0.11
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_10
  type: brick_4x2
  color: green
  pos:
  - 0.3753
  - -0.1163
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - 0.5032
  - -0.1276
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_11
  type: brick_4x2
  color: blue
  pos:
  - 0.6129
  - -0.1135
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: yellow
  pos:
  - 0.268
  - -0.1982
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: green
  pos:
  - 0.3698
  - -0.2021
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: yellow
  pos:
  - 0.4901
  - -0.213
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - 0.6221
  - -0.1992
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - 0.2685
  - -0.3052
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.3698
  - -0.3055
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.5116
  - -0.3051
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
