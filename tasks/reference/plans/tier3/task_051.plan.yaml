format: wbm-plan/1
task:
  path: benchmark_tasks/tier3/task_051.yaml
  blocks_sha256: 30287213ef2df5bfe7703471b6a8f5b74e47e6a0bef55b94100f1df14937c218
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
  orders: 4
  orders_log10: 0.60206
  mean_branching: 1.285714
  orders_per_brick: 1.319508
  note: null
steps:
- step: 1
  name: 4x2_brick_2
  type: brick_4x2
  color: yellow
  pos:
  - -0.016
  - 0.084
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
  - 0.084
  - 0.0191
  depends_on: []
- step: 2
  name: 4x2_brick_1
  type: brick_4x2
  color: yellow
  pos:
  - 0.016
  - 0.116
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
  - 0.016
  - 0.116
  - 0.0191
  depends_on: []
- step: 3
  name: 4x2_brick_4
  type: brick_4x2
  color: green
  pos:
  - 0.032
  - 0.1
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
  - 0.032
  - 0.1
  - 0.0382
  depends_on:
  - 4x2_brick_1
- step: 4
  name: 4x2_brick_3
  type: brick_4x2
  color: blue
  pos:
  - 0.0
  - 0.1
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
  - 0.016
  - 0.1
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
  - 0.016
  - 0.1
  - 0.0573
  depends_on:
  - 4x2_brick_3
  - 4x2_brick_4
reason: null
