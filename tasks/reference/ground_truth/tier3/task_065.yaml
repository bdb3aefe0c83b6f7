blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: red
  pos:
  - 0.016
  - 0.116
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
  - 0.016
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_4
  type: brick_2x2
  color: blue
  pos:
  - 0.016
  - 0.132
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - 0.032
  - 0.132
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - 0.0
  - 0.132
  - 0.0573
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - 0.2532
  - -0.1228
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: blue
  pos:
  - 0.3915
  - -0.1139
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - 0.4918
  - -0.123
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: red
  pos:
  - 0.6149
  - -0.1241
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.2558
  - -0.2055
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: blue
  pos:
  - 0.3773
  - -0.2177
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
