format: wbm-plan/1
task:
  path: benchmark_tasks/tier2/task_014.yaml
  blocks_sha256: db6faf4e2cf6997eab5b64964e9ec1d2477ed43cef3fb3420a18514c83762ac4
  bricks: 3
solver:
  name: wbm-gen-abd
  version: 0.1.0
profile: workbenchmark-release
press_model: supported
status: certified
planning_ms: null
stats:
  states_explored: 3
  orders: 1
  orders_log10: 0.0
  mean_branching: 1.0
  orders_per_brick: 1.0
  note: null
steps:
- step: 1
  name: 4x2_brick_1
  type: brick_4x2
  color: blue
  pos:
  - 0.0
  - 0.148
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
  - 0.0
  - 0.148
  - 0.0191
  depends_on: []
- step: 2
  name: 2x2_brick_2
  type: brick_2x2
  color: blue
  pos:
  - 0.016
  - 0.148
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
  - 0.148
  - 0.0382
  depends_on:
  - 4x2_brick_1
- step: 3
  name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - 0.0
  - 0.148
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
  - 0.0
  - 0.148
  - 0.0573
  depends_on:
  - 2x2_brick_2
reason: null
