blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.0
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: green
  pos:
  - -0.048
  - 0.116
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_3
  type: brick_4x2
  color: green
  pos:
  - 0.0
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - -0.032
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.016
  - 0.1
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: green
  pos:
  - -0.016
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_7
  type: brick_2x2
  color: red
  pos:
  - 0.016
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_8
  type: brick_4x2
  color: blue
  pos:
  - 0.0
  - 0.148
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_9
  type: brick_2x2
  color: blue
  pos:
  - -0.032
  - 0.116
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 4x2_brick_3
  type: brick_4x2
  color: green
  pos:
  - 0.2703
  - -0.1282
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: red
  pos:
  - 0.3816
  - -0.1114
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: green
  pos:
  - 0.4924
  - -0.1205
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.6319
  - -0.1283
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: green
  pos:
  - 0.2574
  - -0.1986
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.3852
  - -0.2073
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
  - -0.2002
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_9
  type: brick_2x2
  color: blue
  pos:
  - 0.6275
  - -0.203
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.2562
  - -0.2995
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
