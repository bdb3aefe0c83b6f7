format: wbm-plan/1
task:
  path: benchmark_tasks/tier4/task_045.yaml
  blocks_sha256: 60c237ae2f155a9ee7f794e434ec8bc90b6e8c0de854950cca0c014b7e34ceda
  bricks: 11
solver:
  name: wbm-gen-abd
  version: 0.1.0
profile: workbenchmark-release
press_model: supported
status: certified
planning_ms: null
stats:
  states_explored: 12
  orders: 840
  orders_log10: 2.924279
  mean_branching: 1.930233
  orders_per_brick: 1.844351
  note: null
steps:
- step: 1
  name: 2x2_brick_3
  type: brick_2x2
  color: yellow
  pos:
  - 0.032
  - 0.196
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
  - 0.196
  - 0.0191
  depends_on: []
- step: 2
  name: 4x2_brick_2
  type: brick_4x2
  color: green
  pos:
  - 0.08
  - 0.132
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
  - 0.08
  - 0.132
  - 0.0191
  depends_on: []
- step: 3
  name: 2x2_brick_1
  type: brick_2x2
  color: blue
  pos:
  - 0.048
  - 0.164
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
  - 0.048
  - 0.164
  - 0.0191
  depends_on: []
- step: 4
  name: 2x2_brick_6
  type: brick_2x2
  color: green
  pos:
  - 0.032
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
  - 0.032
  - 0.196
  - 0.0382
  depends_on:
  - 2x2_brick_3
- step: 5
  name: 2x2_brick_5
  type: brick_2x2
  color: green
  pos:
  - 0.08
  - 0.116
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
  - 0.08
  - 0.116
  - 0.0382
  depends_on:
  - 4x2_brick_2
- step: 6
  name: 4x2_brick_4
  type: brick_4x2
  color: green
  pos:
  - 0.064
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
  - 0.064
  - 0.164
  - 0.0382
  depends_on:
  - 2x2_brick_1
- step: 7
  name: 4x2_brick_8
  type: brick_4x2
  color: blue
  pos:
  - 0.032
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
  - 0.032
  - 0.18
  - 0.0573
  depends_on:
  - 4x2_brick_4
  - 2x2_brick_6
- step: 8
  name: 4x2_brick_7
  type: brick_4x2
  color: green
  pos:
  - 0.08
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
  - 0.08
  - 0.148
  - 0.0573
  depends_on:
  - 4x2_brick_4
  - 2x2_brick_5
- step: 9
  name: 2x2_brick_10
  type: brick_2x2
  color: green
  pos:
  - 0.032
  - 0.164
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
  - 0.032
  - 0.164
  - 0.0764
  depends_on:
  - 4x2_brick_8
- step: 10
  name: 4x2_brick_9
  type: brick_4x2
  color: blue
  pos:
  - 0.08
  - 0.148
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
  - 0.08
  - 0.148
  - 0.0764
  depends_on:
  - 4x2_brick_7
- step: 11
  name: 4x2_brick_11
  type: brick_4x2
  color: red
  pos:
  - 0.048
  - 0.148
  - 0.0764
  rotation:
  - 0
  - 0
  - 0
  layer: 4
  grasp:
    axis: x
    opening: 0.0678
    approach:
    - 0.0
    - 0.0
    - -1.0
  press_location:
  - 0.048
  - 0.148
  - 0.0955
  depends_on:
  - 4x2_brick_9
  - 2x2_brick_10
reason: null
