format: wbm-plan/1
task:
  path: benchmark_tasks/tier3/task_091.yaml
  blocks_sha256: 7e414e1a6a14a49c88249d1f20ea34014793ce71727b75b3414f421f4358129b
  bricks: 5
solver:
  name: wbm-gen-abd
  version: 0.1.0
profile: workbenchmark-release
press_model: supported
status: certified
planning_ms: null
stats:
  states_explored: 5
  orders: 7
  orders_log10: 0.845098
  mean_branching: 1.444444
  orders_per_brick: 1.475773
  note: null
steps:
- step: 1
  name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - -0.064
  - 0.164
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
  - 0.164
  - 0.0191
  depends_on: []
- step: 2
  name: 4x2_brick_1
  type: brick_4x2
  color: red
  pos:
  - -0.016
  - 0.18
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
  - 0.18
  - 0.0191
  depends_on: []
- step: 3
  name: 2x2_brick_4
  type: brick_2x2
  color: yellow
  pos:
  - 0.016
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
  - 0.016
  - 0.18
  - 0.0382
  depends_on:
  - 4x2_brick_1
- step: 4
  name: 4x2_brick_3
  type: brick_4x2
  color: green
  pos:
  - -0.064
  - 0.164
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
  - 0.164
  - 0.0382
  depends_on:
  - 4x2_brick_1
  - 4x2_brick_2
- step: 5
  name: 2x2_brick_5
  type: brick_2x2
  color: yellow
  pos:
  - -0.08
  - 0.18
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
  - -0.08
  - 0.18
  - 0.0573
  depends_on:
  - 4x2_brick_3
reason: null
