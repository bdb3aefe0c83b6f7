format: wbm-plan/1
task:
  path: benchmark_tasks/tier3/task_060.yaml
  blocks_sha256: dbd8f6fd18b314005dcc4c25efc47780e68f1dcf60d61f88dba800f01614821d
  bricks: 7
solver:
  name: wbm-gen-abd
  version: 0.1.0
profile: workbenchmark-release
press_model: supported
status: certified
planning_ms: null
stats:
  states_explored: 7
  orders: 33
  orders_log10: 1.518514
  mean_branching: 1.611111
  orders_per_brick: 1.647899
  note: null
steps:
- step: 1
  name: 2x2_brick_3
  type: brick_2x2
  color: green
  pos:
  - -0.016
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
  - -0.016
  - 0.164
  - 0.0191
  depends_on: []
- step: 2
  name: 2x2_brick_1
  type: brick_2x2
  color: green
  pos:
  - -0.032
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
  - -0.032
  - 0.132
  - 0.0191
  depends_on: []
- step: 3
  name: 2x2_brick_2
  type: brick_2x2
  color: green
  pos:
  - -0.064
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
  - -0.064
  - 0.148
  - 0.0191
  depends_on: []
- step: 4
  name: 2x2_brick_6
  type: brick_2x2
  color: blue
  pos:
  - -0.08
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
  - -0.08
  - 0.148
  - 0.0382
  depends_on:
  - 2x2_brick_2
- step: 5
  name: 4x2_brick_4
  type: brick_4x2
  color: yellow
  pos:
  - -0.032
  - 0.148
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
  - -0.032
  - 0.148
  - 0.0382
  depends_on:
  - 2x2_brick_1
  - 2x2_brick_2
  - 2x2_brick_3
- step: 6
  name: 2x2_brick_5
  type: brick_2x2
  color: red
  pos:
  - -0.016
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
  - -0.016
  - 0.18
  - 0.0382
  depends_on:
  - 2x2_brick_3
- step: 7
  name: 2x2_brick_7
  type: brick_2x2
  color: yellow
  pos:
  - -0.016
  - 0.164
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
  - -0.016
  - 0.164
  - 0.0573
  depends_on:
  - 4x2_brick_4
  - 2x2_brick_5
reason: null
