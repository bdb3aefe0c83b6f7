format: wbm-plan/1
task:
  path: benchmark_tasks/tier3/task_068.yaml
  blocks_sha256: 7eee39b7b83ccf6438d6b87b53ad6bbc5241bb42a05c855d631fa76d03a6a533
  bricks: 4
solver:
  name: wbm-gen-abd
  version: 0.1.0
profile: workbenchmark-release
press_model: supported
status: certified
planning_ms: null
stats:
  states_explored: 4
  orders: 4
  orders_log10: 0.60206
  mean_branching: 1.333333
  orders_per_brick: 1.414214
  note: null
steps:
- step: 1
  name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - 0.0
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
  - 0.0
  - 0.18
  - 0.0191
  depends_on: []
- step: 2
  name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.032
  - 0.164
  - 0.0
  rotation:
  - 0
  - 0
  - 90
  layer: 0
  grasp:
    axis: y
    opening: 0.0678
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - 0.032
  - 0.164
  - 0.0191
  depends_on: []
- step: 3
  name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - 0.016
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
  - 0.016
  - 0.18
  - 0.0382
  depends_on:
  - 4x2_brick_1
  - 2x2_brick_2
- step: 4
  name: 2x2_brick_3
  type: brick_2x2
  color: blue
  pos:
  - 0.016
  - 0.148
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
  - 0.016
  - 0.148
  - 0.0382
  depends_on:
  - 4x2_brick_1
reason: null
