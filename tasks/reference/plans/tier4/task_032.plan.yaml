format: wbm-plan/1
task:
  path: benchmark_tasks/tier4/task_032.yaml
  blocks_sha256: 430c7d1ea020e6357fed1e0b89c60e9a2778f740379789e6f2131c5120ffd2a8
  bricks: 8
solver:
  name: wbm-gen-abd
  version: 0.1.0
profile: workbenchmark-release
press_model: supported
status: certified
planning_ms: null
stats:
  states_explored: 9
  orders: 289
  orders_log10: 2.460898
  mean_branching: 2.030303
  orders_per_brick: 2.030543
  note: null
steps:
- step: 1
  name: 2x2_brick_3
  type: brick_2x2
  color: yellow
  pos:
  - -0.064
  - 0.212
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
  - -0.064
  - 0.212
  - 0.0191
  depends_on: []
- step: 2
  name: 4x2_brick_2
  type: brick_4x2
  color: red
  pos:
  - 0.0
  - 0.212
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
  - 0.0
  - 0.212
  - 0.0191
  depends_on: []
- step: 3
  name: 2x2_brick_1
  type: brick_2x2
  color: green
  pos:
  - -0.032
  - 0.196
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
  - 0.196
  - 0.0191
  depends_on: []
- step: 4
  name: 2x2_brick_7
  type: brick_2x2
  color: yellow
  pos:
  - -0.08
  - 0.212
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
  - -0.08
  - 0.212
  - 0.0382
  depends_on:
  - 2x2_brick_3
- step: 5
  name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - -0.032
  - 0.212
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
  - -0.032
  - 0.212
  - 0.0382
  depends_on:
  - 2x2_brick_1
  - 4x2_brick_2
  - 2x2_brick_3
- step: 6
  name: 4x2_brick_6
  type: brick_4x2
  color: yellow
  pos:
  - -0.016
  - 0.18
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
  layer: 1
  grasp:
    axis: x
    opening: 0.0678
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.016
  - 0.18
  - 0.0382
  depends_on:
  - 2x2_brick_1
  - 4x2_brick_2
- step: 7
  name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.0
  - 0.244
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
  - 0.0
  - 0.244
  - 0.0382
  depends_on:
  - 4x2_brick_2
- step: 8
  name: 2x2_brick_8
  type: brick_2x2
  color: red
  pos:
  - -0.064
  - 0.212
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
  layer: 2
  grasp:
    axis: x
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.064
  - 0.212
  - 0.0573
  depends_on:
  - 4x2_brick_4
  - 2x2_brick_7
reason: null
