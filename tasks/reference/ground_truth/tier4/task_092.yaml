blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: green
  pos:
  - 0.032
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - 0.016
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
  - 0.064
  - 0.1
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_4
  type: brick_2x2
  color: blue
  pos:
  - 0.08
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - 0.048
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: yellow
  pos:
  - 0.016
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_7
  type: brick_4x2
  color: green
  pos:
  - 0.016
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_8
  type: brick_2x2
  color: red
  pos:
  - 0.064
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_9
  type: brick_2x2
  color: yellow
  pos:
  - 0.096
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_10
  type: brick_2x2
  color: yellow
  pos:
  - 0.08
  - 0.116
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_11
  type: brick_4x2
  color: blue
  pos:
  - 0.016
  - 0.148
  - 0.0573
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_12
  type: brick_2x2
  color: green
  pos:
  - 0.016
  - 0.1
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - 0.2682
  - -0.1258
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: green
  pos:
  - 0.3906
  - -0.1222
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: yellow
  pos:
  - 0.5027
  - -0.1181
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: blue
  pos:
  - 0.6252
  - -0.1253
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_12
  type: brick_2x2
  color: green
  pos:
  - 0.2645
  - -0.2066
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_9
  type: brick_2x2
  color: yellow
  pos:
  - 0.3768
  - -0.2111
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_10
  type: brick_2x2
  color: yellow
  pos:
  - 0.5033
  - -0.2197
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: blue
  pos:
  - 0.6154
  - -0.2019
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_1
  type: brick_2x2
  color: green
  pos:
  - 0.251
  - -0.2986
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: red
  pos:
  - 0.383
  - -0.3035
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - 0.4999
  - -0.3003
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_11
  type: brick_4x2
  color: blue
  pos:
  - 0.6285
  - -0.3049
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
