blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: green
  pos:
  - 0.0
  - 0.1
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - -0.032
  - 0.084
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: blue
  pos:
  - 0.016
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: yellow
  pos:
  - -0.016
  - 0.084
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - 0.016
  - 0.1
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_6
  type: brick_4x2
  color: yellow
  pos:
  - 0.016
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - 0.0
  - 0.084
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: red
  pos:
  - -0.032
  - 0.084
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_9
  type: brick_4x2
  color: red
  pos:
  - 0.016
  - 0.148
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_10
  type: brick_4x2
  color: blue
  pos:
  - -0.016
  - 0.084
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_11
  type: brick_2x2
  color: yellow
  pos:
  - 0.032
  - 0.148
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: green
  pos:
  - 0.2593
  - -0.1099
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: yellow
  pos:
  - 0.3869
  - -0.1153
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - 0.501
  - -0.1237
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_9
  type: brick_4x2
  color: red
  pos:
  - 0.6278
  - -0.1137
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_10
  type: brick_4x2
  color: blue
  pos:
  - 0.2641
  - -0.215
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: yellow
  pos:
  - 0.3912
  - -0.2109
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
  - -0.215
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_11
  type: brick_2x2
  color: yellow
  pos:
  - 0.6098
  - -0.2173
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - 0.2688
  - -0.3043
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: blue
  pos:
  - 0.3809
  - -0.3075
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: red
  pos:
  - 0.5101
  - -0.293
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
