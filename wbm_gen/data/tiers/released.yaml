# Tier rules measured on the released WorkBenchMark set (400 tasks); see
# `wbm-gen stats` for the figures. Bounds are inclusive.
name: released
tiers:
  1:
    bricks: [2, 2]
    layers: [2, 2]
    centered_at: [0.0, 0.148]   # every brick's centre
    same_type: true
    same_yaw: true
  2:
    bricks: [2, 4]
    layers: [2, 4]
    single_column: true         # one brick per layer, each resting on exactly one brick
    base_type: brick_4x2        # the column stands on a 4x2 centred on centered_on ...
    within_base: true           # ... and every brick above stays inside its footprint
    max_center_offset: 0.016    # every centre within one stud of centered_on
    centered_on: [0.0, 0.148]
  3:
    bricks: [4, 11]
    layers: [2, 5]
  4:
    bricks: [6, 12]
    layers: [2, 5]
    min_overhanging_bricks: 1   # every released tier-4 task has a brick < 100 % supported
