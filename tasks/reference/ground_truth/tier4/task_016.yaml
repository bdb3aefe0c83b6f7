blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - 0.048
  - 0.1
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_2
  type: brick_2x2
  color: red
  pos:
  - 0.08
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - 0.112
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
  - 0.08
  - 0.1
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - 0.112
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: green
  pos:
  - 0.08
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: red
  pos:
  - 0.128
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_8
  type: brick_2x2
  color: green
  pos:
  - 0.096
  - 0.164
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_9
  type: brick_4x2
  color: red
  pos:
  - 0.08
  - 0.1
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_10
  type: brick_4x2
  color: red
  pos:
  - 0.128
  - 0.132
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_11
  type: brick_2x2
  color: green
  pos:
  - 0.048
  - 0.132
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - 0.2608
  - -0.1163
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_10
  type: brick_4x2
  color: red
  pos:
  - 0.3873
  - -0.1267
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - 0.5063
  - -0.1197
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_11
  type: brick_2x2
  color: green
  pos:
  - 0.6317
  - -0.1209
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_6
  type: brick_4x2
  color: green
  pos:
  - 0.2666
  - -0.2036
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: green
  pos:
  - 0.3861
  - -0.2067
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - 0.4958
  - -0.2018
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_2
  type: brick_2x2
  color: red
  pos:
  - 0.6266
  - -0.2192
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: red
  pos:
  - 0.2525
  - -0.2873
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_9
  type: brick_4x2
  color: red
  pos:
  - 0.3898
  - -0.2933
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: red
  pos:
  - 0.498
  - -0.2916
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
