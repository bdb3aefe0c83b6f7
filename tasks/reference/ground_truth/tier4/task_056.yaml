blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: red
  pos:
  - 0.032
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - -0.016
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: blue
  pos:
  - 0.064
  - 0.1
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: blue
  pos:
  - 0.0
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - 0.048
  - 0.084
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: green
  pos:
  - 0.032
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: yellow
  pos:
  - 0.048
  - 0.084
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_8
  type: brick_4x2
  color: red
  pos:
  - 0.032
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_9
  type: brick_2x2
  color: green
  pos:
  - -0.016
  - 0.148
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_10
  type: brick_2x2
  color: red
  pos:
  - 0.016
  - 0.084
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_11
  type: brick_2x2
  color: green
  pos:
  - 0.016
  - 0.148
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_12
  type: brick_4x2
  color: red
  pos:
  - -0.016
  - 0.148
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 2x2_brick_7
  type: brick_2x2
  color: yellow
  pos:
  - 0.2603
  - -0.1155
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - 0.3778
  - -0.1239
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_10
  type: brick_2x2
  color: red
  pos:
  - 0.5062
  - -0.1233
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.6265
  - -0.1214
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_9
  type: brick_2x2
  color: green
  pos:
  - 0.2561
  - -0.2142
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: red
  pos:
  - 0.3728
  - -0.2076
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_11
  type: brick_2x2
  color: green
  pos:
  - 0.5101
  - -0.204
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: blue
  pos:
  - 0.6249
  - -0.2031
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: blue
  pos:
  - 0.2609
  - -0.2947
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: green
  pos:
  - 0.3725
  - -0.2957
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: red
  pos:
  - 0.4946
  - -0.3018
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_12
  type: brick_4x2
  color: red
  pos:
  - 0.6313
  - -0.2937
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
