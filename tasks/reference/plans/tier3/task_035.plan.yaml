format: wbm-plan/1
task:
  path: benchmark_tasks/tier3/task_035.yaml
  blocks_sha256: 18602e00b31c8b6d4f2601e5ba8866cd55fef48722626b6d06050d7f3b9b8cd7
  bricks: 8
solver:
  name: wbm-gen-abd
  version: 0.1.0
profile: workbenchmark-release
press_model: supported
status: certified
planning_ms: null
stats:
  states_explored: 8
  orders: 189
  orders_log10: 2.276462
  mean_branching: 1.862069
  orders_per_brick: 1.925563
  note: null
steps:
- step: 1
  name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.032
  - 0.18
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
  - 0.032
  - 0.18
  - 0.0191
  depends_on: []
- step: 2
  name: 2x2_brick_1
  type: brick_2x2
  color: blue
  pos:
  - -0.016
  - 0.18
  - 0.0
  rotation:
  - 0
  - 0
  - 90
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
  - 0.18
  - 0.0191
  depends_on: []
- step: 3
  name: 2x2_brick_2
  type: brick_2x2
  color: blue
  pos:
  - -0.016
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
  - -0.016
  - 0.212
  - 0.0191
  depends_on: []
- step: 4
  name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - 0.048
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
  - 0.048
  - 0.196
  - 0.0382
  depends_on:
  - 4x2_brick_3
- step: 5
  name: 4x2_brick_5
  type: brick_4x2
  color: green
  pos:
  - -0.016
  - 0.228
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
  - -0.016
  - 0.228
  - 0.0382
  depends_on:
  - 2x2_brick_2
- step: 6
  name: 2x2_brick_4
  type: brick_2x2
  color: blue
  pos:
  - 0.0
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
  - 0.0
  - 0.18
  - 0.0382
  depends_on:
  - 2x2_brick_1
  - 4x2_brick_3
- step: 7
  name: 2x2_brick_8
  type: brick_2x2
  color: green
  pos:
  - -0.016
  - 0.244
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
  - -0.016
  - 0.228
  - 0.0573
  depends_on:
  - 4x2_brick_5
- step: 8
  name: 4x2_brick_7
  type: brick_4x2
  color: yellow
  pos:
  - -0.016
  - 0.196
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
  - -0.016
  - 0.196
  - 0.0573
  depends_on:
  - 2x2_brick_4
  - 4x2_brick_5
reason: null
