format: wbm-plan/1
task:
  path: benchmark_tasks/tier1/task_067.yaml
  blocks_sha256: 62cf7274b425aab2b7a00575f0e08f7eba90494727dfdfc35cef1b6ae5cd286e
  bricks: 2
solver:
  name: wbm-gen-abd
  version: 0.1.0
profile: workbenchmark-release
press_model: supported
status: certified
planning_ms: null
stats:
  states_explored: 2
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
  name: 4x2_brick_2
  type: brick_4x2
  color: green
  pos:
  - 0.0
  - 0.148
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
  - 0.148
  - 0.0382
  depends_on:
  - 4x2_brick_1
reason: null
