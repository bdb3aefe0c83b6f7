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
  color: red
  pos:
  - 0.064
  - 0.068
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: green
  pos:
  - 0.08
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: yellow
  pos:
  - 0.032
  - 0.084
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.048
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - 0.08
  - 0.1
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: blue
  pos:
  - 0.096
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_8
  type: brick_4x2
  color: blue
  pos:
  - 0.064
  - 0.1
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_9
  type: brick_2x2
  color: green
  pos:
  - 0.096
  - 0.132
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_10
  type: brick_2x2
  color: yellow
  pos:
  - 0.032
  - 0.068
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_11
  type: brick_4x2
  color: green
  pos:
  - 0.064
  - 0.084
  - 0.0573
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_12
  type: brick_2x2
  color: blue
  pos:
  - 0.064
  - 0.084
  - 0.0764
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 4x2_brick_2
  type: brick_4x2
  color: red
  pos:
  - 0.2705
  - -0.1312
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: green
  pos:
  - 0.3745
  - -0.1305
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_9
  type: brick_2x2
  color: green
  pos:
  - 0.4987
  - -0.1196
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_11
  type: brick_4x2
  color: green
  pos:
  - 0.6151
  - -0.1173
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_10
  type: brick_2x2
  color: yellow
  pos:
  - 0.2626
  - -0.2155
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: red
  pos:
  - 0.3714
  - -0.2112
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_12
  type: brick_2x2
  color: blue
  pos:
  - 0.5058
  - -0.2022
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: blue
  pos:
  - 0.6218
  - -0.2009
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_8
  type: brick_4x2
  color: blue
  pos:
  - 0.2585
  - -0.3075
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - 0.3749
  - -0.2897
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: yellow
  pos:
  - 0.5063
  - -0.2858
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.6164
  - -0.2888
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
