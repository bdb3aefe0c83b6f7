blocks:
- name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - 0.0
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - -0.032
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.0
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - -0.016
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - -0.048
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: green
  pos:
  - -0.048
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: blue
  pos:
  - 0.0
  - 0.164
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.2653
  - -0.118
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: green
  pos:
  - 0.3783
  - -0.1088
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.5102
  - -0.121
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - 0.6149
  - -0.1138
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - 0.2714
  - -0.1966
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_7
  type: brick_4x2
  color: blue
  pos:
  - 0.3693
  - -0.2124
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - 0.4933
  - -0.2025
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
