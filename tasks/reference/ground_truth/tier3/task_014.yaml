blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: yellow
  pos:
  - 0.032
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 90
- name: 4x2_brick_2
  type: brick_4x2
  color: red
  pos:
  - 0.08
  - 0.132
  - 0.0
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.048
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_4
  type: brick_2x2
  color: blue
  pos:
  - 0.048
  - 0.148
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - 0.048
  - 0.164
  - 0.0573
  rotation:
  - 0
  - 0
  - 90
initial_blocks:
- name: 4x2_brick_1
  type: brick_4x2
  color: yellow
  pos:
  - 0.2665
  - -0.1266
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_4
  type: brick_2x2
  color: blue
  pos:
  - 0.3871
  - -0.1144
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 4x2_brick_2
  type: brick_4x2
  color: red
  pos:
  - 0.5068
  - -0.1257
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_5
  type: brick_2x2
  color: blue
  pos:
  - 0.6179
  - -0.1209
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
- name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - 0.2555
  - -0.1978
  - 0.0495
  rotation:
  - 0
  - 0
  - 0
