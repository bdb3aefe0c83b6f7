# WorkBenchMark workspace profile: the one place that holds every physical
# constant wbm-gen uses. Copy this file and pass it with --profile to describe
# another cell. Units: metres and degrees; frame: right-handed, z up.
name: workbenchmark-release
frame:
  up: z            # the release's z is vertical (its README's "y is vertical" is wrong)
  units: m
  angles: deg

grid:
  stud_pitch: 0.016          # LEGO Duplo stud pitch (2x LEGO System's 8 mm)
  layer_height: 0.0191       # release: target layer k sits at z = k * 0.0191 (real Duplo body: 19.2 mm)
  lattice_origin: [0.0, 0.004]  # stud-cell edges lie on x = i*pitch, y = 0.004 + j*pitch (all 2,009 released targets)

bricks:
  body_gap: 0.0002           # a Duplo body is 0.2 mm shorter than n*pitch (63.8 x 31.8 mm for a 4x2)
  stud_radius: 0.0047        # dm_control's calibrated Duplo 2x4
  stud_height: 0.0045        # stud above the top face; a brick resting on stud tops sits this much high
  types:                     # studs along the brick's own x and y at yaw 0
    brick_4x2: {studs: [4, 2]}
    brick_2x2: {studs: [2, 2]}
  colors: [red, blue, green, yellow]

assembly_plate:              # one 24x24-stud Duplo base plate
  center: [0.0, 0.148]       # edges x = +-0.192, y = -0.044 .. 0.340: every released target fits with margin
  studs: [24, 24]
  z: 0.0

pick_area:
  # Two 24x24 plates side by side along x, just below the assembly plate in y
  # (disjoint from it). The release does not state their bounds; these contain
  # every released initial brick (centres x 0.248..0.632, y -0.308..-0.108)
  # with at least 5 cm margin.
  plates:
    - {center: [0.248, -0.236], studs: [24, 24]}
    - {center: [0.632, -0.236], studs: [24, 24]}
  z: 0.0495                  # every released initial brick has pos z = 0.0495

gripper:
  # A Franka-Hand-like parallel gripper (Franka Emika Hand datasheet: 80 mm
  # stroke; fingertip about 20 mm wide and 10 mm thick). Any finger thickness
  # between the 0.2 mm body gap and the 16 mm stud pitch gives the same verdicts
  # on the stud lattice: a finger fits beside a brick only where the adjacent
  # stud column is free.
  name: franka-hand
  max_opening: 0.080         # finger-to-finger, fully open
  finger_width: 0.020        # finger extent along the gripped face
  finger_thickness: 0.010    # finger extent away from the gripped face
  clearance: 0.002           # air gap kept between an open finger and the brick face
  grip_depth: 0.012          # how far below the brick's top face the fingertips reach

limits:                      # defaults of the validators' limits (each one also a CLI/API argument)
  min_pick_gap: 0.03         # paper: initial bricks have at least 3 cm clearance
  min_support: 0.5           # paper: at least 50 % footprint support for upper bricks

tolerances:
  lattice: 1.6e-5            # 1e-3 stud: how far a target edge may sit off a grid line
  layer: 1.0e-4              # how far a target z may sit off k * layer_height
  angle: 1.0e-6              # degrees, for "multiple of 90" and "roll = pitch = 0"
  contact: 1.0e-5            # two bodies share volume only if they interpenetrate by more than this
  pick_z: 1.0e-3             # how far an initial brick's z may sit off pick_area.z

robot:
  # A Franka Emika Panda with its hand (wbm_gen/sim/robot.py; model from the gymnasium-robotics
  # package). The paper mounts a Panda beside the workspace inside a 1 x 1 x 2 m cell but does
  # not give its pose. This base is chosen with benchmarks/panda_reach.py: on the table plane,
  # right of the assembly plate and beyond the pick plates (link 0's 0.1 m footprint clears
  # both), facing the centre of the released bricks (0.260, -0.032); the Panda reaches every
  # released pick and place pose and pre-grasp, hand down, from here and from each base 0.1 m
  # off in x or y; the cell (base + every released brick) is 0.81 x 0.72 m. README: "Robot (Franka Panda)".
  name: franka-panda
  base_pos: [0.5, 0.3, 0.0]    # m: link0's origin on the table plane (z = assembly_plate.z)
  base_yaw: -125.9             # deg: the arm's x axis (its front) points along this heading
