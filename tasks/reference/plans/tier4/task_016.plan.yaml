format: wbm-plan/1
task:
  path: benchmark_tasks/tier4/task_016.yaml
  blocks_sha256: 85f2d9ed7d64c7da9950a7b482ac2c909a72d86814330677f7bcd27019fc51b2
  bricks: 11
solver:
  name: wbm-gen-abd
  version: 0.1.0
profile: workbenchmark-release
press_model: supported
status: certified
planning_ms: null
stats:
  states_explored: 11
  orders: 1840
  orders_log10: 3.264818
  mean_branching: 2.0
  orders_per_brick: 1.980622
  note: null
steps:
- step: 1
  name: 4x2_brick_3
  type: brick_4x2
  color: yellow
  pos:
  - 0.112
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
  - 0.112
  - 0.148
  - 0.0191
  depends_on: []
- step: 2
  name: 2x2_brick_2
  type: brick_2x2
  color: red
  pos:
  - 0.08
  - 0.116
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
  - 0.08
  - 0.116
  - 0.0191
  depends_on: []
- step: 3
  name: 2x2_brick_1
  type: brick_2x2
  color: red
  pos:
  - 0.048
  - 0.1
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
  - 0.048
  - 0.1
  - 0.0191
  depends_on: []
- step: 4
  name: 2x2_brick_7
  type: brick_2x2
  color: red
  pos:
  - 0.128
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
  - 0.128
  - 0.132
  - 0.0382
  depends_on:
  - 4x2_brick_3
- step: 5
  name: 4x2_brick_6
  type: brick_4x2
  color: green
  pos:
  - 0.08
  - 0.132
  - 0.0191
  rotation:
  - 0
  - 0
  - 0
  layer: 1
  grasp:
    axis: y
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - 0.08
  - 0.132
  - 0.0382
  depends_on:
  - 2x2_brick_2
  - 4x2_brick_3
- step: 6
  name: 4x2_brick_5
  type: brick_4x2
  color: blue
  pos:
  - 0.112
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
  - 0.112
  - 0.164
  - 0.0382
  depends_on:
  - 4x2_brick_3
- step: 7
  name: 4x2_brick_4
  type: brick_4x2
  color: red
  pos:
  - 0.08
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
  - 0.08
  - 0.1
  - 0.0382
  depends_on:
  - 2x2_brick_1
  - 2x2_brick_2
- step: 8
  name: 2x2_brick_11
  type: brick_2x2
  color: green
  pos:
  - 0.048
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
  - 0.048
  - 0.132
  - 0.0573
  depends_on:
  - 4x2_brick_6
- step: 9
  name: 4x2_brick_10
  type: brick_4x2
  color: red
  pos:
  - 0.128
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
  - 0.128
  - 0.132
  - 0.0573
  depends_on:
  - 4x2_brick_5
  - 2x2_brick_7
- step: 10
  name: 4x2_brick_9
  type: brick_4x2
  color: red
  pos:
  - 0.08
  - 0.1
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
  layer: 2
  grasp:
    axis: y
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - 0.08
  - 0.1
  - 0.0573
  depends_on:
  - 4x2_brick_4
- step: 11
  name: 2x2_brick_8
  type: brick_2x2
  color: green
  pos:
  - 0.096
  - 0.164
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
  layer: 2
  grasp:
    axis: y
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - 0.096
  - 0.164
  - 0.0573
  depends_on:
  - 4x2_brick_5
reason: null
