format: wbm-plan/1
task:
  path: benchmark_tasks/tier4/task_097.yaml
  blocks_sha256: 26255d9d4bf8b52af7200533ae05760bacd2afef24e36e0bd0a83e9eaff12ed0
  bricks: 9
solver:
  name: wbm-gen-abd
  version: 0.1.0
profile: workbenchmark-release
press_model: supported
status: certified
planning_ms: null
stats:
  states_explored: 10
  orders: 585
  orders_log10: 2.767156
  mean_branching: 2.04878
  orders_per_brick: 2.02984
  note: null
steps:
- step: 1
  name: 2x2_brick_3
  type: brick_2x2
  color: green
  pos:
  - -0.08
  - 0.18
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
  - -0.08
  - 0.18
  - 0.0191
  depends_on: []
- step: 2
  name: 2x2_brick_2
  type: brick_2x2
  color: blue
  pos:
  - -0.064
  - 0.132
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
  - 0.132
  - 0.0191
  depends_on: []
- step: 3
  name: 4x2_brick_1
  type: brick_4x2
  color: green
  pos:
  - -0.032
  - 0.164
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
  - -0.032
  - 0.164
  - 0.0191
  depends_on: []
- step: 4
  name: 2x2_brick_6
  type: brick_2x2
  color: yellow
  pos:
  - -0.08
  - 0.196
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
  - -0.08
  - 0.196
  - 0.0382
  depends_on:
  - 2x2_brick_3
- step: 5
  name: 4x2_brick_5
  type: brick_4x2
  color: yellow
  pos:
  - -0.064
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
  - -0.064
  - 0.148
  - 0.0382
  depends_on:
  - 4x2_brick_1
  - 2x2_brick_2
  - 2x2_brick_3
- step: 6
  name: 4x2_brick_4
  type: brick_4x2
  color: green
  pos:
  - 0.0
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
  - 0.0
  - 0.164
  - 0.0382
  depends_on:
  - 4x2_brick_1
- step: 7
  name: 2x2_brick_8
  type: brick_2x2
  color: red
  pos:
  - -0.08
  - 0.212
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
  - 0.196
  - 0.0573
  depends_on:
  - 2x2_brick_6
- step: 8
  name: 4x2_brick_7
  type: brick_4x2
  color: blue
  pos:
  - -0.032
  - 0.164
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
  - -0.032
  - 0.164
  - 0.0573
  depends_on:
  - 4x2_brick_4
  - 4x2_brick_5
- step: 9
  name: 4x2_brick_9
  type: brick_4x2
  color: yellow
  pos:
  - -0.08
  - 0.212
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
  - 0.196
  - 0.0764
  depends_on:
  - 2x2_brick_8
reason: null
