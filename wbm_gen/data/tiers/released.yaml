# Tier rules measured on the released WorkBenchMark set (400 tasks): what `wbm-gen validate`
# checks (`wbm-gen stats` prints the figures; bounds are inclusive), and under `generator`
# what the tier generators draw from: the `measured` block of each tier is the output of
# `python -m wbm_gen.generators.fit $WBM_DATASET` (a test keeps them equal), the `rules` are
# the release's shape rules, stated, and `family` names the sampler (wbm_gen/generators/). Under `env`, the
# Gymnasium environment's step budget per episode (wbm_gen/env/assembly.py: truncated after max_steps).
#
# measured:
#   shapes       per-layer brick counts, bottom first ("2 1 1": 2 ground bricks, then 1, then 1)
#   span_studs   largest x/y extent of the structure in studs (with limit_span: drawn per task as a maximum)
#   yaw_weights  yaw mod 180
#   types        brick type per layer group: 0 ground, 1 first layer up, 2 everything above
#                (upper bricks draw their type jointly with their support, below)
#   support      per layer group, "<type> <support ratio> <number of supporters>" of the bricks placed there
name: released
generator:
  pick_slots:
    # Released initial layouts fill the first n of 12 slots, row by row, in a
    # random brick order: 4 columns x 3 rows, jittered uniformly, 4 decimals.
    origin: [0.26, -0.12]      # slot (0, 0) centre
    step: [0.12, -0.088]       # column and row spacing
    grid: [4, 3]               # columns, rows
    jitter: 0.012              # +- uniform, per axis
    decimals: 4
    yaw: 0
  center: [0.0, 0.148]         # assembly plate centre
  decimals: 4                  # target coordinates are written rounded to this many decimals
tiers:
  1:
    env:
      # 20 Hz steps before an episode is truncated: 2.5x the scripted executor's longest episode on the
      # release (wbm-gen run --robot panda, oracle perception: simulated seconds x 20), rounded up to 500;
      # tier 1: 798 steps
      max_steps: 2000
    bricks: [2, 2]
    layers: [2, 2]
    centered_at: [0.0, 0.148]   # every brick's centre
    same_type: true
    same_yaw: true
    generator:
      family: stack
      rules:
        same_type: true         # both bricks one type, one yaw, centred on the plate centre
        same_yaw: true
        centered: true
      measured:
        shapes: {"1 1": 100}
        span_studs: {2: 48, 4: 52}
        yaw_weights: {0: 106, 90: 94}
        types:
          0: {"brick_2x2": 48, "brick_4x2": 52}
          1: {"brick_2x2": 48, "brick_4x2": 52}
        support:
          1: {"brick_2x2 1.0 1": 48, "brick_4x2 1.0 1": 52}
  2:
    env:
      # 20 Hz steps before an episode is truncated: 2.5x the scripted executor's longest episode on the
      # release (wbm-gen run --robot panda, oracle perception: simulated seconds x 20), rounded up to 500;
      # tier 2: 1,687 steps
      max_steps: 4500
    bricks: [2, 4]
    layers: [2, 4]
    single_column: true         # one brick per layer, each resting on exactly one brick
    base_type: brick_4x2        # the column stands on a 4x2 centred on centered_on ...
    within_base: true           # ... and every brick above stays inside its footprint
    max_center_offset: 0.016    # every centre within one stud of centered_on
    centered_on: [0.0, 0.148]
    generator:
      family: column
      rules:
        base_type: brick_4x2     # every released column stands on a 4x2 centred on the plate
        centered: true
        within_base: true        # the bricks above stay inside the base's footprint
        single_supporter: true   # each brick rests on exactly the one below
      measured:
        shapes: {"1 1": 20, "1 1 1": 60, "1 1 1 1": 20}
        span_studs: {4: 100}
        yaw_weights: {0: 145, 90: 155}
        types:
          0: {"brick_4x2": 100}
          1: {"brick_2x2": 100}
          2: {"brick_2x2": 80, "brick_4x2": 20}
        support:
          1: {"brick_2x2 1.0 1": 100}
          2: {"brick_2x2 0.5 1": 51, "brick_2x2 1.0 1": 29, "brick_4x2 0.5 1": 20}
  3:
    env:
      # 20 Hz steps before an episode is truncated: 2.5x the scripted executor's longest episode on the
      # release (wbm-gen run --robot panda, oracle perception: simulated seconds x 20), rounded up to 500;
      # tier 3: 3,583 steps
      max_steps: 9000
    bricks: [4, 11]
    layers: [2, 5]
    generator:
      family: multicolumn
      # calibration: weights on the measured keys that pull the generated per-brick
      # distributions onto the release (python -m wbm_gen.generators.fit --calibrate 3 $WBM_DATASET 3)
      calibration: {"0 brick_2x2": 0.729, "0 brick_4x2": 1.005, "1 brick_2x2 0.5 1": 1.236, "1 brick_2x2 0.75 2": 0.547, "1 brick_2x2 1.0 1": 1.651, "1 brick_2x2 1.0 2": 0.587, "1 brick_4x2 0.5 1": 3.134, "1 brick_4x2 0.5 2": 0.474, "1 brick_4x2 0.625 2": 0.662, "1 brick_4x2 0.75 1": 4.0, "1 brick_4x2 0.75 2": 0.43, "1 brick_4x2 0.75 3": 2.57, "1 brick_4x2 0.875 2": 2.414, "1 brick_4x2 0.875 3": 2.882, "1 brick_4x2 1.0 1": 4.0, "1 brick_4x2 1.0 2": 0.66, "1 brick_4x2 1.0 3": 4.0, "2 brick_2x2 0.5 1": 0.323, "2 brick_2x2 0.5 2": 4.0, "2 brick_2x2 0.75 2": 2.447, "2 brick_2x2 1.0 1": 0.588, "2 brick_2x2 1.0 2": 2.898, "2 brick_2x2 1.0 3": 4.0, "2 brick_4x2 0.5 1": 0.665, "2 brick_4x2 0.5 2": 1.037, "2 brick_4x2 0.625 2": 1.937, "2 brick_4x2 0.625 3": 4.0, "2 brick_4x2 0.75 1": 2.451, "2 brick_4x2 0.75 2": 1.39, "2 brick_4x2 0.75 3": 4.0, "2 brick_4x2 0.875 2": 4.0, "2 brick_4x2 0.875 3": 4.0, "2 brick_4x2 1.0 1": 1.784, "2 brick_4x2 1.0 2": 3.443, "2 brick_4x2 1.0 3": 4.0, "2 brick_4x2 1.0 4": 4.0}
      rules:
        start_offset_studs: 2    # the first ground brick's centre within +-2 studs of the plate centre
        limit_span: true         # draw the largest extent from span_studs (tiers 1-2: set by the types)
        ground_touching: true    # every released ground brick touches another edge to edge
      measured:
        shapes: {"2 1 1": 16, "2 1 1 1": 11, "2 1 1 2": 1, "2 1 2": 2, "2 1 2 1": 1, "2 1 3": 2, "2 2": 6, "2 2 1": 9, "2 2 1 1": 2, "2 3": 2, "2 3 1": 3, "3 1 2 2": 1, "3 1 3 1": 1, "3 2 1 1": 5, "3 2 2": 2, "3 2 2 1": 3, "3 2 2 1 1": 1, "3 2 3": 1, "3 2 3 1": 1, "3 3 1": 7, "3 3 1 1": 3, "3 3 1 2": 1, "3 3 2": 6, "3 3 2 1 1": 1, "3 3 2 2 1": 1, "3 3 3": 1, "3 3 3 1": 1, "3 3 3 2": 1, "3 4 1": 2, "3 4 1 2 1": 1, "3 4 2": 3, "3 4 2 1 1": 1, "3 5 1": 1}
        span_studs: {4: 19, 5: 19, 6: 50, 7: 9, 8: 3}
        yaw_weights: {0: 307, 90: 325}
        types:
          0: {"brick_2x2": 88, "brick_4x2": 157}
          1: {"brick_2x2": 119, "brick_4x2": 90}
          2: {"brick_2x2": 107, "brick_4x2": 71}
        support:
          1: {"brick_2x2 0.5 1": 41, "brick_2x2 0.75 2": 31, "brick_2x2 1.0 1": 30, "brick_2x2 1.0 2": 17, "brick_4x2 0.5 1": 23, "brick_4x2 0.5 2": 2, "brick_4x2 0.625 2": 8, "brick_4x2 0.75 1": 4, "brick_4x2 0.75 2": 15, "brick_4x2 0.75 3": 5, "brick_4x2 0.875 2": 7, "brick_4x2 0.875 3": 6, "brick_4x2 1.0 1": 6, "brick_4x2 1.0 2": 13, "brick_4x2 1.0 3": 1}
          2: {"brick_2x2 0.5 1": 28, "brick_2x2 0.5 2": 1, "brick_2x2 0.75 2": 8, "brick_2x2 1.0 1": 53, "brick_2x2 1.0 2": 15, "brick_2x2 1.0 3": 2, "brick_4x2 0.5 1": 21, "brick_4x2 0.5 2": 3, "brick_4x2 0.625 2": 1, "brick_4x2 0.625 3": 1, "brick_4x2 0.75 1": 2, "brick_4x2 0.75 2": 8, "brick_4x2 0.75 3": 1, "brick_4x2 0.875 2": 1, "brick_4x2 0.875 3": 7, "brick_4x2 1.0 1": 12, "brick_4x2 1.0 2": 8, "brick_4x2 1.0 3": 5, "brick_4x2 1.0 4": 1}
  4:
    env:
      # 20 Hz steps before an episode is truncated: 2.5x the scripted executor's longest episode on the
      # release (wbm-gen run --robot panda, oracle perception: simulated seconds x 20), rounded up to 500;
      # tier 4: 4,517 steps
      max_steps: 11500
    bricks: [6, 12]
    layers: [2, 5]
    min_overhanging_bricks: 1   # every released tier-4 task has a brick < 100 % supported
    generator:
      family: overhang
      # calibration: weights on the measured keys that pull the generated per-brick
      # distributions onto the release (python -m wbm_gen.generators.fit --calibrate 4 $WBM_DATASET 3)
      calibration: {"0 brick_2x2": 0.987, "0 brick_4x2": 0.837, "1 brick_2x2 0.5 1": 0.629, "1 brick_2x2 0.5 2": 1.388, "1 brick_2x2 0.75 2": 0.686, "1 brick_2x2 0.75 3": 4.0, "1 brick_2x2 1.0 1": 1.48, "1 brick_2x2 1.0 2": 1.232, "1 brick_2x2 1.0 3": 4.0, "1 brick_4x2 0.5 1": 1.569, "1 brick_4x2 0.5 2": 0.733, "1 brick_4x2 0.625 2": 0.719, "1 brick_4x2 0.625 3": 4.0, "1 brick_4x2 0.75 1": 4.0, "1 brick_4x2 0.75 2": 0.738, "1 brick_4x2 0.75 3": 3.582, "1 brick_4x2 0.875 2": 4.0, "1 brick_4x2 0.875 3": 4.0, "1 brick_4x2 1.0 2": 4.0, "1 brick_4x2 1.0 3": 4.0, "2 brick_2x2 0.5 1": 0.471, "2 brick_2x2 0.5 2": 2.197, "2 brick_2x2 0.75 2": 1.172, "2 brick_2x2 1.0 1": 0.724, "2 brick_2x2 1.0 2": 1.947, "2 brick_2x2 1.0 3": 4.0, "2 brick_4x2 0.5 1": 0.793, "2 brick_4x2 0.5 2": 0.835, "2 brick_4x2 0.5 3": 4.0, "2 brick_4x2 0.625 2": 1.211, "2 brick_4x2 0.625 3": 4.0, "2 brick_4x2 0.75 1": 2.464, "2 brick_4x2 0.75 2": 0.899, "2 brick_4x2 0.75 3": 4.0, "2 brick_4x2 0.75 4": 4.0, "2 brick_4x2 0.875 2": 4.0, "2 brick_4x2 0.875 3": 4.0, "2 brick_4x2 0.875 4": 4.0, "2 brick_4x2 1.0 1": 1.496, "2 brick_4x2 1.0 2": 2.097, "2 brick_4x2 1.0 3": 4.0, "2 brick_4x2 1.0 4": 4.0, "2 brick_4x2 1.0 5": 4.0}
      rules:
        start_offset_studs: 3
        limit_span: true
        ground_touching: true
      measured:
        shapes: {"2 2 1 1": 3, "2 2 2": 16, "2 3 1": 13, "2 4": 3, "3 2 2": 1, "3 2 2 1": 1, "3 2 2 2 1": 1, "3 2 3": 1, "3 3 1": 2, "3 3 1 1": 2, "3 3 2": 2, "3 3 2 1": 4, "3 3 2 1 1": 1, "3 3 2 2": 1, "3 3 2 2 1": 2, "3 3 3": 1, "3 3 3 1": 1, "3 3 3 1 1": 1, "3 3 3 2": 3, "3 3 3 3": 2, "3 3 4 1": 2, "3 3 4 2": 2, "3 3 5 1": 5, "3 4": 1, "3 4 1": 2, "3 4 2": 3, "3 4 2 1": 1, "3 4 2 1 1": 1, "3 4 2 2": 1, "3 4 2 2 1": 1, "3 4 2 3": 1, "3 4 3": 3, "3 4 3 1": 2, "3 4 3 1 1": 1, "3 4 3 2": 1, "3 4 4": 1, "3 4 4 1": 4, "3 5 1": 2, "3 5 2 1": 1, "3 5 3": 1, "3 5 4": 2, "3 6 3": 1}
        span_studs: {5: 8, 6: 25, 7: 28, 8: 31, 9: 7, 10: 1}
        yaw_weights: {0: 491, 90: 386}
        types:
          0: {"brick_2x2": 133, "brick_4x2": 132}
          1: {"brick_2x2": 184, "brick_4x2": 134}
          2: {"brick_2x2": 149, "brick_4x2": 145}
        support:
          1: {"brick_2x2 0.5 1": 109, "brick_2x2 0.5 2": 10, "brick_2x2 0.75 2": 29, "brick_2x2 0.75 3": 2, "brick_2x2 1.0 1": 12, "brick_2x2 1.0 2": 19, "brick_2x2 1.0 3": 3, "brick_4x2 0.5 1": 49, "brick_4x2 0.5 2": 28, "brick_4x2 0.625 2": 8, "brick_4x2 0.625 3": 2, "brick_4x2 0.75 1": 4, "brick_4x2 0.75 2": 15, "brick_4x2 0.75 3": 12, "brick_4x2 0.875 2": 2, "brick_4x2 0.875 3": 10, "brick_4x2 1.0 2": 1, "brick_4x2 1.0 3": 3}
          2: {"brick_2x2 0.5 1": 56, "brick_2x2 0.5 2": 4, "brick_2x2 0.75 2": 13, "brick_2x2 1.0 1": 49, "brick_2x2 1.0 2": 22, "brick_2x2 1.0 3": 5, "brick_4x2 0.5 1": 53, "brick_4x2 0.5 2": 8, "brick_4x2 0.5 3": 1, "brick_4x2 0.625 2": 4, "brick_4x2 0.625 3": 1, "brick_4x2 0.75 1": 2, "brick_4x2 0.75 2": 19, "brick_4x2 0.75 3": 9, "brick_4x2 0.75 4": 1, "brick_4x2 0.875 2": 3, "brick_4x2 0.875 3": 4, "brick_4x2 0.875 4": 1, "brick_4x2 1.0 1": 11, "brick_4x2 1.0 2": 14, "brick_4x2 1.0 3": 12, "brick_4x2 1.0 4": 1, "brick_4x2 1.0 5": 1}
