format: wbm-plan/1
task:
  path: benchmark_tasks/tier4/task_062.yaml
  blocks_sha256: b784001447512a1ac8984412cd15913d13460f6d055557a4ee60a23b95946b11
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
  orders: 672
  orders_log10: 2.827369
  mean_branching: 2.022727
  orders_per_brick: 1.807314
  note: null
steps:
- step: 1
  name: 2x2_brick_3
  type: brick_2x2
  color: red
  pos:
  - -0.032
  - 0.068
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
  - -0.032
  - 0.068
  - 0.0191
  depends_on: []
- step: 2
  name: 2x2_brick_2
  type: brick_2x2
  color: blue
  pos:
  - 0.0
  - 0.084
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
  - 0.0
  - 0.084
  - 0.0191
  depends_on: []
- step: 3
  name: 2x2_brick_1
  type: brick_2x2
  color: yellow
  pos:
  - 0.032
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
  - 0.032
  - 0.1
  - 0.0191
  depends_on: []
- step: 4
  name: 2x2_brick_7
  type: brick_2x2
  color: green
  pos:
  - -0.032
  - 0.052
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
  - 0.052
  - 0.0382
  depends_on:
  - 2x2_brick_3
- step: 5
  name: 2x2_brick_6
  type: brick_2x2
  color: red
  pos:
  - 0.048
  - 0.1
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
  - 0.1
  - 0.0382
  depends_on:
  - 2x2_brick_1
- step: 6
  name: 2x2_brick_5
  type: brick_2x2
  color: red
  pos:
  - -0.016
  - 0.084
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
  - -0.016
  - 0.084
  - 0.0382
  depends_on:
  - 2x2_brick_2
  - 2x2_brick_3
- step: 7
  name: 2x2_brick_4
  type: brick_2x2
  color: red
  pos:
  - 0.016
  - 0.1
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
  - 0.016
  - 0.1
  - 0.0382
  depends_on:
  - 2x2_brick_1
  - 2x2_brick_2
- step: 8
  name: 4x2_brick_9
  type: brick_4x2
  color: blue
  pos:
  - -0.016
  - 0.052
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
  - -0.016
  - 0.052
  - 0.0573
  depends_on:
  - 2x2_brick_7
- step: 9
  name: 4x2_brick_8
  type: brick_4x2
  color: blue
  pos:
  - 0.016
  - 0.084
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
  - 0.016
  - 0.084
  - 0.0573
  depends_on:
  - 2x2_brick_4
  - 2x2_brick_5
  - 2x2_brick_6
- step: 10
  name: 4x2_brick_10
  type: brick_4x2
  color: red
  pos:
  - 0.016
  - 0.052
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
  - 0.0096
  - 0.0648
  - 0.0764
  depends_on:
  - 4x2_brick_8
  - 4x2_brick_9
- step: 11
  name: 4x2_brick_11
  type: brick_4x2
  color: red
  pos:
  - 0.032
  - 0.068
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
  - 0.0288
  - 0.0744
  - 0.0955
  depends_on:
  - 4x2_brick_10
reason: null
