blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: blue
  pos:
  - 0.048
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - 0.08
  - 0.164
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: green
  pos:
  - 0.032
  - 0.196
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.048
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - 0.016
  - 0.196
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_6
  type: brick_4x2
  color: green
  pos:
  - 0.048
  - 0.212
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_7
  type: brick_4x2
  color: green
  pos:
  - 0.032
  - 0.196
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: yellow
  pos:
  - 0.032
  - 0.164
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_9
  type: brick_2x2
  color: yellow
  pos:
  - 0.064
  - 0.228
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_10
  type: brick_2x2
  color: red
  pos:
  - 0.048
  - 0.132
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_11
  type: brick_2x2
  color: yellow
  pos:
  - 0.032
  - 0.18
  - 0.0573
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: blue
  pos:
  - 0.2692
  - -0.1148
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - 0.3793
  - -0.1138
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: yellow
  pos:
  - 0.4995
  - -0.1309
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: green
  pos:
  - 0.6088
  - -0.1237
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.2654
  - -0.2027
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_9
  type: brick_2x2
  color: yellow
  pos:
  - 0.3853
  - -0.2164
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: green
  pos:
  - 0.4983
  - -0.2169
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: green
  pos:
  - 0.6144
  - -0.218
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - 0.2514
  - -0.3044
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_10
  type: brick_2x2
  color: red
  pos:
  - 0.3734
  - -0.3054
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_11
  type: brick_2x2
  color: yellow
  pos:
  - 0.4915
  - -0.2877
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
