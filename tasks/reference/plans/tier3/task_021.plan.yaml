format: wbm-plan/1
task:
  path: benchmark_tasks/tier3/task_021.yaml
  blocks_sha256: aed9ad560aafef8429f96a9077ccb4d621fcc20352abe2bf0e42aa108d3ecfda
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
  orders: 5
  orders_log10: 0.69897
  mean_branching: 1.428571
  orders_per_brick: 1.495349
  note: null
steps:
- step: 1
  name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - -0.016
  - 0.1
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
  - 0.1
  - 0.0191
  depends_on: []
- step: 2
  name: 2x2_brick_1
  type: brick_2x2
  color: green
  pos:
  - -0.016
  - 0.132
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
  - -0.016
  - 0.132
  - 0.0191
  depends_on: []
- step: 3
  name: 2x2_brick_4
  type: brick_2x2
  color: blue
  pos:
  - -0.032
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
  - -0.032
  - 0.1
  - 0.0382
  depends_on:
  - 4x2_brick_2
- step: 4
  name: 4x2_brick_3
  type: brick_4x2
  color: blue
  pos:
  - 0.0
  - 0.116
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
  layer: 1
  grasp:
    axis: y
    opening: 0.0678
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
  - 4x2_brick_2
reason: null
