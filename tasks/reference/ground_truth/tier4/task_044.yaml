blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - -0.048
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - -0.064
  - 0.1
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - -0.08
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: red
  pos:
  - -0.064
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: red
  pos:
  - -0.032
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - -0.032
  - 0.1
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_7
  type: brick_2x2
  color: red
  pos:
  - -0.032
  - 0.148
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: blue
  pos:
  - -0.048
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_9
  type: brick_2x2
  color: blue
  pos:
  - -0.064
  - 0.148
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_10
  type: brick_4x2
  color: yellow
  pos:
  - -0.048
  - 0.1
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_11
  type: brick_2x2
  color: yellow
  pos:
  - -0.064
  - 0.132
  - 0.0573
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 4x2_brick_4
  type: brick_4x2
  color: red
  pos:
  - 0.2703
  - -0.1268
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: red
  pos:
  - 0.3876
  - -0.1275
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.504
  - -0.1249
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: red
  pos:
  - 0.6193
  - -0.1106
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_10
  type: brick_4x2
  color: yellow
  pos:
  - 0.2642
  - -0.2105
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.379
  - -0.2087
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: blue
  pos:
  - 0.5103
  - -0.2059
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - 0.6311
  - -0.2068
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_9
  type: brick_2x2
  color: blue
  pos:
  - 0.2553
  - -0.3046
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_11
  type: brick_2x2
  color: yellow
  pos:
  - 0.3735
  - -0.3059
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - 0.4971
  - -0.2964
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
