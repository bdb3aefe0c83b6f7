blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.032
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - -0.016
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
  - 0.0
  - 0.084
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: green
  pos:
  - 0.016
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - -0.032
  - 0.084
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: red
  pos:
  - 0.048
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - 0.048
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: blue
  pos:
  - 0.032
  - 0.132
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_9
  type: brick_2x2
  color: blue
  pos:
  - -0.032
  - 0.084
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
  - 0.164
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_11
  type: brick_4x2
  color: yellow
  pos:
  - 0.016
  - 0.084
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_12
  type: brick_2x2
  color: yellow
  pos:
  - 0.032
  - 0.132
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
initial_blocks:
- name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.2699
  - -0.119
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.3727
  - -0.1121
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_6
  type: brick_2x2
  color: red
  pos:
  - 0.4925
  - -0.1082
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_9
  type: brick_2x2
  color: blue
  pos:
  - 0.6097
  - -0.1228
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_10
  type: brick_2x2
  color: yellow
  pos:
  - 0.2667
  - -0.2026
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_11
  type: brick_4x2
  color: yellow
  pos:
  - 0.3716
  - -0.2007
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - 0.5057
  - -0.2184
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_8
  type: brick_2x2
  color: blue
  pos:
  - 0.6121
  - -0.2001
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - 0.2624
  - -0.2971
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_4
  type: brick_4x2
  color: green
  pos:
  - 0.3893
  - -0.2923
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_12
  type: brick_2x2
  color: yellow
  pos:
  - 0.5071
  - -0.307
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - 0.6294
  - -0.2843
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
