format: wbm-plan/1
task:
  path: benchmark_tasks/tier4/task_020.yaml
  blocks_sha256: a0bb4afe96bbb3b4a3e870be1d3fc5d324bf750afef32f229808f7d86733e1d4
  bricks: 6
solver:
  name: wbm-gen-abd
  version: 0.1.0
profile: workbenchmark-release
press_model: supported
status: certified
planning_ms: null
stats:
  states_explored: 6
  orders: 30
  orders_log10: 1.477121
  mean_branching: 1.75
  orders_per_brick: 1.762734
  note: null
steps:
- step: 1
  name: 2x2_brick_2
  type: brick_2x2
  color: green
  pos:
  - -0.048
  - 0.1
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
  - -0.048
  - 0.1
  - 0.0191
  depends_on: []
- step: 2
  name: 2x2_brick_1
  type: brick_2x2
  color: blue
  pos:
  - -0.016
  - 0.116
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
  - -0.016
  - 0.116
  - 0.0191
  depends_on: []
- step: 3
  name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - 0.0
  - 0.116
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
  - 0.116
  - 0.0382
  depends_on:
  - 2x2_brick_1
- step: 4
  name: 2x2_brick_4
  type: brick_2x2
  color: yellow
  pos:
  - -0.064
  - 0.1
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
  - -0.064
  - 0.1
  - 0.0382
  depends_on:
  - 2x2_brick_2
- step: 5
  name: 2x2_brick_3
  type: brick_2x2
  color: yellow
  pos:
  - -0.032
  - 0.116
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
  - -0.032
  - 0.116
  - 0.0382
  depends_on:
  - 2x2_brick_1
  - 2x2_brick_2
- step: 6
  name: 2x2_brick_6
  type: brick_2x2
  color: red
  pos:
  - -0.032
  - 0.116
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
  - 0.116
  - 0.0573
  depends_on:
  - 2x2_brick_3
reason: null
