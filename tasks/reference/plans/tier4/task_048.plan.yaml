format: wbm-plan/1
task:
  path: benchmark_tasks/tier4/task_048.yaml
  blocks_sha256: 516b2357b96b75d6a5c734166d0f020d98607e33688c76e3cf538cc04fec7a76
  bricks: 12
solver:
  name: wbm-gen-abd
  version: 0.1.0
profile: workbenchmark-release
press_model: supported
status: certified
planning_ms: null
stats:
  states_explored: 12
  orders: 26432
  orders_log10: 4.42213
  mean_branching: 2.411765
  orders_per_brick: 2.336204
  note: null
steps:
- step: 1
  name: 4x2_brick_3
  type: brick_4x2
  color: blue
  pos:
  - -0.016
  - 0.164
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
  - -0.016
  - 0.164
  - 0.0191
  depends_on: []
- step: 2
  name: 4x2_brick_1
  type: brick_4x2
  color: yellow
  pos:
  - 0.016
  - 0.196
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
  - 0.016
  - 0.196
  - 0.0191
  depends_on: []
- step: 3
  name: 2x2_brick_2
  type: brick_2x2
  color: green
  pos:
  - -0.032
  - 0.212
  - 0.0
  rotation:
  - 0
  - 0
  - 0
  layer: 0
  grasp:
    axis: y
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.032
  - 0.212
  - 0.0191
  depends_on: []
- step: 4
  name: 2x2_brick_9
  type: brick_2x2
  color: yellow
  pos:
  - -0.048
  - 0.212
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
  - 0.212
  - 0.0382
  depends_on:
  - 2x2_brick_2
- step: 5
  name: 2x2_brick_5
  type: brick_2x2
  color: red
  pos:
  - -0.016
  - 0.212
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
  layer: 1
  grasp:
    axis: y
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.016
  - 0.212
  - 0.0382
  depends_on:
  - 4x2_brick_1
  - 2x2_brick_2
- step: 6
  name: 2x2_brick_4
  type: brick_2x2
  color: green
  pos:
  - 0.0
  - 0.18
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
  - 0.0
  - 0.18
  - 0.0382
  depends_on:
  - 4x2_brick_1
  - 4x2_brick_3
- step: 7
  name: 2x2_brick_6
  type: brick_2x2
  color: red
  pos:
  - 0.032
  - 0.18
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
  - 0.032
  - 0.18
  - 0.0382
  depends_on:
  - 4x2_brick_1
- step: 8
  name: 2x2_brick_8
  type: brick_2x2
  color: red
  pos:
  - 0.032
  - 0.212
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
  - 0.032
  - 0.212
  - 0.0382
  depends_on:
  - 4x2_brick_1
- step: 9
  name: 4x2_brick_7
  type: brick_4x2
  color: red
  pos:
  - -0.032
  - 0.148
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
  - -0.032
  - 0.148
  - 0.0382
  depends_on:
  - 4x2_brick_3
- step: 10
  name: 4x2_brick_12
  type: brick_4x2
  color: red
  pos:
  - 0.0
  - 0.18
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
  - 0.0
  - 0.18
  - 0.0573
  depends_on:
  - 2x2_brick_4
  - 2x2_brick_6
  - 4x2_brick_7
- step: 11
  name: 2x2_brick_11
  type: brick_2x2
  color: blue
  pos:
  - -0.016
  - 0.132
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
  layer: 2
  grasp:
    axis: x
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.016
  - 0.148
  - 0.0573
  depends_on:
  - 4x2_brick_7
- step: 12
  name: 2x2_brick_10
  type: brick_2x2
  color: red
  pos:
  - -0.032
  - 0.212
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
  layer: 2
  grasp:
    axis: x
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.032
  - 0.212
  - 0.0573
  depends_on:
  - 2x2_brick_5
  - 2x2_brick_9
reason: null
