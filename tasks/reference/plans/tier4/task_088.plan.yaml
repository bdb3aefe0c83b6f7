format: wbm-plan/1
task:
  path: benchmark_tasks/tier4/task_088.yaml
  blocks_sha256: 57e0b7b8ddde5e32071b470f47ba73edaf8d83cf428da5a40c415ac74aa46cde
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
  orders: 9
  orders_log10: 0.954243
  mean_branching: 1.454545
  orders_per_brick: 1.44225
  note: null
steps:
- step: 1
  name: 4x2_brick_2
  type: brick_4x2
  color: green
  pos:
  - -0.064
  - 0.068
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
  - -0.064
  - 0.068
  - 0.0191
  depends_on: []
- step: 2
  name: 4x2_brick_1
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
    axis: y
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.016
  - 0.1
  - 0.0191
  depends_on: []
- step: 3
  name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - -0.08
  - 0.052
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
  - -0.08
  - 0.052
  - 0.0382
  depends_on:
  - 4x2_brick_2
- step: 4
  name: 4x2_brick_3
  type: brick_4x2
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
    opening: 0.0678
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.064
  - 0.1
  - 0.0382
  depends_on:
  - 4x2_brick_1
  - 4x2_brick_2
- step: 5
  name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - -0.08
  - 0.052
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
  - -0.08
  - 0.052
  - 0.0573
  depends_on:
  - 4x2_brick_4
- step: 6
  name: 4x2_brick_6
  type: brick_4x2
  color: red
  pos:
  - -0.096
  - 0.068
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
  - -0.08
  - 0.068
  - 0.0764
  depends_on:
  - 4x2_brick_5
reason: null
