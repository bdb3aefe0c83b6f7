format: wbm-plan/1
task:
  path: benchmark_tasks/tier4/task_060.yaml
  blocks_sha256: c9a9a030eba51cd382fd449a66074652dcbf46aae7c1d92b23f971d3f17f1d80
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
  orders: 258
  orders_log10: 2.41162
  mean_branching: 2.0
  orders_per_brick: 2.001946
  note: null
steps:
- step: 1
  name: 2x2_brick_3
  type: brick_2x2
  color: red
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
- step: 2
  name: 2x2_brick_2
  type: brick_2x2
  color: green
  pos:
  - 0.048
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
  - 0.048
  - 0.068
  - 0.0191
  depends_on: []
- step: 3
  name: 4x2_brick_1
  type: brick_4x2
  color: yellow
  pos:
  - 0.016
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
  - 0.016
  - 0.1
  - 0.0191
  depends_on: []
- step: 4
  name: 2x2_brick_6
  type: brick_2x2
  color: green
  pos:
  - 0.048
  - 0.148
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
  - 0.148
  - 0.0382
  depends_on:
  - 2x2_brick_3
- step: 5
  name: 4x2_brick_5
  type: brick_4x2
  color: green
  pos:
  - 0.0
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
  - 0.0
  - 0.116
  - 0.0382
  depends_on:
  - 4x2_brick_1
- step: 6
  name: 4x2_brick_4
  type: brick_4x2
  color: red
  pos:
  - 0.048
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
  - 0.048
  - 0.084
  - 0.0382
  depends_on:
  - 4x2_brick_1
  - 2x2_brick_2
- step: 7
  name: 2x2_brick_8
  type: brick_2x2
  color: green
  pos:
  - 0.032
  - 0.132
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
  - 0.032
  - 0.132
  - 0.0573
  depends_on:
  - 4x2_brick_5
  - 2x2_brick_6
- step: 8
  name: 4x2_brick_7
  type: brick_4x2
  color: green
  pos:
  - 0.048
  - 0.068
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
  - 0.048
  - 0.068
  - 0.0573
  depends_on:
  - 4x2_brick_4
reason: null
