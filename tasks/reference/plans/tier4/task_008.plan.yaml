format: wbm-plan/1
task:
  path: benchmark_tasks/tier4/task_008.yaml
  blocks_sha256: 46b3a962c139a7912fd6259b2a2eeabad86657a12e35f61faec841fa0e1af8cc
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
  orders: 2042
  orders_log10: 3.310056
  mean_branching: 2.072727
  orders_per_brick: 1.999467
  note: null
steps:
- step: 1
  name: 4x2_brick_3
  type: brick_4x2
  color: red
  pos:
  - 0.0
  - 0.164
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
  - 0.164
  - 0.0191
  depends_on: []
- step: 2
  name: 2x2_brick_1
  type: brick_2x2
  color: blue
  pos:
  - -0.048
  - 0.148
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
  - -0.048
  - 0.148
  - 0.0191
  depends_on: []
- step: 3
  name: 2x2_brick_2
  type: brick_2x2
  color: yellow
  pos:
  - -0.048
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
  - -0.048
  - 0.116
  - 0.0191
  depends_on: []
- step: 4
  name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - -0.048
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
  - -0.048
  - 0.1
  - 0.0382
  depends_on:
  - 2x2_brick_2
- step: 5
  name: 2x2_brick_6
  type: brick_2x2
  color: green
  pos:
  - -0.032
  - 0.164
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
  - -0.032
  - 0.164
  - 0.0382
  depends_on:
  - 2x2_brick_1
  - 4x2_brick_3
- step: 6
  name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.0
  - 0.164
  - 0.0191
  rotation:
  - 0
  - 0
  - 90
  layer: 1
  grasp:
    axis: y
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - 0.0
  - 0.164
  - 0.0382
  depends_on:
  - 4x2_brick_3
- step: 7
  name: 2x2_brick_4
  type: brick_2x2
  color: blue
  pos:
  - -0.048
  - 0.132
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
  - -0.048
  - 0.132
  - 0.0382
  depends_on:
  - 2x2_brick_1
  - 2x2_brick_2
- step: 8
  name: 2x2_brick_9
  type: brick_2x2
  color: yellow
  pos:
  - -0.032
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
  - -0.032
  - 0.148
  - 0.0573
  depends_on:
  - 2x2_brick_4
  - 2x2_brick_6
- step: 9
  name: 2x2_brick_8
  type: brick_2x2
  color: yellow
  pos:
  - -0.048
  - 0.084
  - 0.0382
  rotation:
  - 0
  - 0
  - 0
  layer: 2
  grasp:
    axis: x
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.048
  - 0.1
  - 0.0573
  depends_on:
  - 2x2_brick_7
- step: 10
  name: 2x2_brick_10
  type: brick_2x2
  color: red
  pos:
  - -0.032
  - 0.148
  - 0.0573
  rotation:
  - 0
  - 0
  - 0
  layer: 3
  grasp:
    axis: x
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.032
  - 0.148
  - 0.0764
  depends_on:
  - 2x2_brick_9
- step: 11
  name: 2x2_brick_11
  type: brick_2x2
  color: red
  pos:
  - -0.032
  - 0.148
  - 0.0764
  rotation:
  - 0
  - 0
  - 90
  layer: 4
  grasp:
    axis: x
    opening: 0.0358
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - -0.032
  - 0.148
  - 0.0955
  depends_on:
  - 2x2_brick_10
reason: null
