format: wbm-plan/1
task:
  path: benchmark_tasks/tier4/task_069.yaml
  blocks_sha256: 4dd8ef22c74e4616279bcaa96244f93ca26585ba4b0f819e4d03ee275e9a4d1f
  bricks: 6
solver:
  name: wbm-gen-abd
  version: 0.1.0
profile: workbenchmark-release
press_model: supported
status: certified
planning_ms: null
stats:
  states_explored: 7
  orders: 16
  orders_log10: 1.20412
  mean_branching: 1.538462
  orders_per_brick: 1.587401
  note: null
steps:
- step: 1
  name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - 0.08
  - 0.228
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
  - 0.08
  - 0.228
  - 0.0191
  depends_on: []
- step: 2
  name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.048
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
  - 0.048
  - 0.18
  - 0.0191
  depends_on: []
- step: 3
  name: 4x2_brick_4
  type: brick_4x2
  color: blue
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
    axis: x
    opening: 0.0678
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
- step: 4
  name: 2x2_brick_3
  type: brick_2x2
  color: blue
  pos:
  - 0.064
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
  - 0.064
  - 0.212
  - 0.0382
  depends_on:
  - 4x2_brick_1
  - 4x2_brick_2
- step: 5
  name: 4x2_brick_6
  type: brick_4x2
  color: blue
  pos:
  - 0.032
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
  - 0.032
  - 0.18
  - 0.0573
  depends_on:
  - 4x2_brick_4
- step: 6
  name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - 0.064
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
  - 0.064
  - 0.212
  - 0.0573
  depends_on:
  - 2x2_brick_3
reason: null
