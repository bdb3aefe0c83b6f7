format: wbm-plan/1
task:
  path: benchmark_tasks/tier4/task_021.yaml
  blocks_sha256: 2f76158d2983e2510655c3b432e8d5e37f034ad8038d3c008b2d1f19fa3a98af
  bricks: 7
solver:
  name: wbm-gen-abd
  version: 0.1.0
profile: workbenchmark-release
press_model: supported
status: certified
planning_ms: null
stats:
  states_explored: 7
  orders: 13
  orders_log10: 1.113943
  mean_branching: 1.5
  orders_per_brick: 1.442563
  note: null
steps:
- step: 1
  name: 4x2_brick_3
  type: brick_4x2
  color: blue
  pos:
  - 0.032
  - 0.1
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
  - 0.032
  - 0.1
  - 0.0191
  depends_on: []
- step: 2
  name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - 0.032
  - 0.148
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
  - 0.032
  - 0.148
  - 0.0191
  depends_on: []
- step: 3
  name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - 0.064
  - 0.148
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
  - 0.064
  - 0.148
  - 0.0191
  depends_on: []
- step: 4
  name: 2x2_brick_6
  type: brick_2x2
  color: red
  pos:
  - 0.064
  - 0.132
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
  - 0.064
  - 0.132
  - 0.0382
  depends_on:
  - 2x2_brick_2
- step: 5
  name: 4x2_brick_4
  type: brick_4x2
  color: blue
  pos:
  - 0.032
  - 0.148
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
  - 0.032
  - 0.148
  - 0.0382
  depends_on:
  - 2x2_brick_1
  - 4x2_brick_3
- step: 6
  name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.048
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
  - 0.048
  - 0.1
  - 0.0382
  depends_on:
  - 4x2_brick_3
- step: 7
  name: 4x2_brick_7
  type: brick_4x2
  color: red
  pos:
  - 0.048
  - 0.116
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
  - 0.048
  - 0.116
  - 0.0573
  depends_on:
  - 4x2_brick_4
  - 2x2_brick_5
  - 2x2_brick_6
reason: null
