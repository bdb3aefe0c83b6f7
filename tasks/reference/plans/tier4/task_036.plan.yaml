format: wbm-plan/1
task:
  path: benchmark_tasks/tier4/task_036.yaml
  blocks_sha256: 02cf09981da5f3d4977ac239d70c8aa505fcc09614c70d7c70ee17820300d3aa
  bricks: 9
solver:
  name: wbm-gen-abd
  version: 0.1.0
profile: workbenchmark-release
press_model: supported
status: certified
planning_ms: null
stats:
  states_explored: 9
  orders: 447
  orders_log10: 2.650308
  mean_branching: 2.047619
  orders_per_brick: 1.970056
  note: null
steps:
- step: 1
  name: 2x2_brick_3
  type: brick_2x2
  color: green
  pos:
  - -0.096
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 0
  layer: 0
  grasp:
    axis: x
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.096
  - 0.18
  - 0.0191
  depends_on: []
- step: 2
  name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - -0.096
  - 0.148
  - 0.0
  rotation:
  - 0
  - 0
  - 0
  layer: 0
  grasp:
    axis: x
    opening: 0.0678
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.096
  - 0.148
  - 0.0191
  depends_on: []
- step: 3
  name: 4x2_brick_1
  type: brick_4x2
  color: red
  pos:
  - -0.048
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 90
  layer: 0
  grasp:
    axis: x
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.048
  - 0.18
  - 0.0191
  depends_on: []
- step: 4
  name: 2x2_brick_8
  type: brick_2x2
  color: green
  pos:
  - -0.096
  - 0.196
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
  layer: 1
  grasp:
    axis: x
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.096
  - 0.196
  - 0.0382
  depends_on:
  - 2x2_brick_3
- step: 5
  name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - -0.112
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
  layer: 1
  grasp:
    axis: x
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.112
  - 0.132
  - 0.0382
  depends_on:
  - 4x2_brick_2
- step: 6
  name: 2x2_brick_4
  type: brick_2x2
  color: yellow
  pos:
  - -0.096
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
  layer: 1
  grasp:
    axis: x
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.096
  - 0.164
  - 0.0382
  depends_on:
  - 4x2_brick_2
  - 2x2_brick_3
- step: 7
  name: 2x2_brick_6
  type: brick_2x2
  color: red
  pos:
  - -0.064
  - 0.148
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
  layer: 1
  grasp:
    axis: y
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.064
  - 0.148
  - 0.0382
  depends_on:
  - 4x2_brick_1
  - 4x2_brick_2
- step: 8
  name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - -0.048
  - 0.18
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
  layer: 1
  grasp:
    axis: x
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.048
  - 0.18
  - 0.0382
  depends_on:
  - 4x2_brick_1
- step: 9
  name: 4x2_brick_9
  type: brick_4x2
  color: blue
  pos:
  - -0.064
  - 0.164
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
  layer: 2
  grasp:
    axis: x
    opening: 0.0678
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.064
  - 0.164
  - 0.0573
  depends_on:
  - 2x2_brick_4
  - 2x2_brick_5
  - 2x2_brick_6
reason: null
