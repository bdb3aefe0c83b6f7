format: wbm-plan/1
task:
  path: benchmark_tasks/tier4/task_096.yaml
  blocks_sha256: 35f53392ec60d13d2d2065aa1dca69156021577e224527ed58975d8e4e66acad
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
  orders: 80
  orders_log10: 1.90309
  mean_branching: 1.666667
  orders_per_brick: 1.729363
  note: null
steps:
- step: 1
  name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - -0.032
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
  - -0.032
  - 0.1
  - 0.0191
  depends_on: []
- step: 2
  name: 4x2_brick_2
  type: brick_4x2
  color: green
  pos:
  - 0.048
  - 0.132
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
  - 0.048
  - 0.132
  - 0.0191
  depends_on: []
- step: 3
  name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.0
  - 0.116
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
  - 0.0
  - 0.116
  - 0.0191
  depends_on: []
- step: 4
  name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - 0.0
  - 0.084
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
  - 0.0
  - 0.084
  - 0.0382
  depends_on:
  - 4x2_brick_1
  - 4x2_brick_3
- step: 5
  name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - 0.032
  - 0.116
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
  - 0.116
  - 0.0382
  depends_on:
  - 4x2_brick_1
  - 4x2_brick_2
- step: 6
  name: 4x2_brick_7
  type: brick_4x2
  color: yellow
  pos:
  - -0.016
  - 0.068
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
  - 0.068
  - 0.0573
  depends_on:
  - 4x2_brick_5
- step: 7
  name: 4x2_brick_6
  type: brick_4x2
  color: yellow
  pos:
  - 0.016
  - 0.1
  - 0.0382
  rotation:
  - 0
  - 0
  - 90
  layer: 2
  grasp:
    axis: y
    opening: 0.0678
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - 0.016
  - 0.1
  - 0.0573
  depends_on:
  - 4x2_brick_4
  - 4x2_brick_5
- step: 8
  name: 2x2_brick_8
  type: brick_2x2
  color: blue
  pos:
  - -0.016
  - 0.052
  - 0.0573
  rotation:
  - 0
  - 0
  - 90
  layer: 3
  grasp:
    axis: x
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.016
  - 0.068
  - 0.0764
  depends_on:
  - 4x2_brick_7
reason: null
