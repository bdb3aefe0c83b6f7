format: wbm-plan/1
task:
  path: benchmark_tasks/tier3/task_077.yaml
  blocks_sha256: 661f17830efd1c77fe55c20e4aa5ca73dcd3821ea66886d28a3bdd42cbf6cd29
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
  orders: 2
  orders_log10: 0.30103
  mean_branching: 1.2
  orders_per_brick: 1.189207
  note: null
steps:
- step: 1
  name: 4x2_brick_2
  type: brick_4x2
  color: blue
  pos:
  - 0.016
  - 0.196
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
  - 0.016
  - 0.196
  - 0.0191
  depends_on: []
- step: 2
  name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - 0.032
  - 0.148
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
  - 0.032
  - 0.148
  - 0.0191
  depends_on: []
- step: 3
  name: 4x2_brick_3
  type: brick_4x2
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
  - 2x2_brick_1
  - 4x2_brick_2
- step: 4
  name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - 0.016
  - 0.148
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
  - 0.148
  - 0.0573
  depends_on:
  - 4x2_brick_3
reason: null
