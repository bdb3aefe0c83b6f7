blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - -0.016
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_2
  type: brick_2x2
  color: green
  pos:
  - -0.016
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: blue
  pos:
  - 0.032
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.0
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - -0.016
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: green
  pos:
  - 0.032
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - 0.032
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: red
  pos:
  - 0.032
  - 0.132
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_9
  type: brick_2x2
  color: blue
  pos:
  - 0.0
  - 0.132
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_10
  type: brick_4x2
  color: red
  pos:
  - 0.0
  - 0.148
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_11
  type: brick_4x2
  color: red
  pos:
  - 0.032
  - 0.148
  - 0.0764
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 2x2_brick_9
  type: brick_2x2
  color: blue
  pos:
  - 0.2582
  - -0.1117
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: green
  pos:
  - 0.3849
  - -0.119
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: blue
  pos:
  - 0.4947
  - -0.1181
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: green
  pos:
  - 0.6158
  - -0.127
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - 0.2628
  - -0.2052
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_10
  type: brick_4x2
  color: red
  pos:
  - 0.3701
  - -0.2008
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - 0.4984
  - -0.2008
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_11
  type: brick_4x2
  color: red
  pos:
  - 0.6308
  - -0.2114
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.2484
  - -0.2936
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: red
  pos:
  - 0.382
  - -0.2956
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - 0.5021
  - -0.2916
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
