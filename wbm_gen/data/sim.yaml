# Physical parameters of wbm-gen's MuJoCo runner (wbm_gen/sim/): the one place
# that holds them. Geometry of the stud grid (pitch, layer height, stud radius
# and height, body gap, plate poses, gripper stroke) comes from the workspace
# profile (workspace.yaml); this file holds only what the simulation adds.
# Every value names its source. Units: SI (m, kg, s, N), degrees.
# "notes" = measured on the development machine with the probe each value states (see README
# 'Run in MuJoCo' for the figures the benchmarks reproduce);
# "tuned" = chosen with benchmarks/brick_physics.py, figures in its docstring;
# "chosen" = a design choice, not measured: the comment gives its reason.

solver:
  timestep: 0.002            # notes: steps/s do not depend on the timestep; 2 ms gives 4-6x real time
  cone: elliptic             # notes: held a 12-brick, 4-layer structure with cantilevers to < 1 mm
  impratio: 10               # notes: same probe
  iterations: 50             # half MuJoCo's default 100; the Newton solver ended in ~3 iterations on a 12-brick target
  ls_iterations: 20          # below MuJoCo's default 50; not compared separately (the solver converges in ~3 iterations)
  sleep: true                # MuJoCo 4 island sleeping: resting bricks stop being integrated until touched. tuned:
                             # 2.5-3x faster pick-and-place (tier4/task_002 3.2x -> 7.9x real time side by side; the
                             # same tasks placed). Drift is measured awake (benchmarks/brick_physics.py)
  sleep_tolerance: 0.0001    # m/s-scale velocity below which an island may sleep (MuJoCo default 1e-3, stricter here)
  gravity: [0.0, 0.0, -9.81]  # standard gravity, z up (workspace.yaml frame)

contact:
  condim: 4                  # notes: torsional friction stops seated bricks spinning on one stud
  solref: [0.004, 1.0]       # notes: timeconst 4 ms (2x timestep, MuJoCo's stability floor), critical damping
  solimp: [0.95, 0.99, 0.0005, 0.5, 2.0]  # notes; width 0.5 mm so a 0.1 mm squeeze reaches most of dmax
  friction: [0.35, 0.005, 0.0001]  # dm_control Duplo 2x4 (Apache-2.0): sliding 0.35; torsional/rolling MuJoCo-like

brick:
  density: 1050.0            # ABS (Duplo material) ~1.04-1.06 g/cm3 over the collision volume. The walls are solid
                             # (real ones are thinner, ribbed), so a 4x2 weighs 24 g, about twice a real one; the
                             # clutch below was tuned at this mass (MuJoCo contact force scales with it)
  top_thickness: 0.0015      # assumed ~1.5 mm, a typical moulded ABS wall (not measured here)
  # Walls and tubes squeeze the studs below them (interference, m, per type); the
  # squeeze times friction is the clutch. MuJoCo's soft contact force grows with
  # the contact's effective mass, so the squeeze is tuned per type to land both
  # types in the empirical 6-18 N (median ~12 N) on the plate and on a brick
  # (benchmarks/brick_physics.py). tuned: walls must grip too -- with a 0.1 mm
  # wall clearance and tube-only clutch, a one-row joint under a cantilever creeps
  # (tier4/task_066 drifted 3.2 mm in 5 s; 0.9 mm with these values).
  wall_interference: {brick_2x2: 0.00004, brick_4x2: 0.00001}  # tuned (see above)
  tube_interference: {brick_2x2: 0.00008, brick_4x2: 0.0}      # tuned (see above)
  tube_lift: 0.0005          # chosen: tubes end 0.5 mm above the bottom face so only walls rest on the brick below (fewer contacts)
  stud_chamfer: [0.0008, 0.0012]  # notes: convex chamfer 0.8 mm radial x 1.2 mm tall self-centres up to ~1 mm error
  stud_segments: 16          # chosen: polygon sides of the convex stud mesh; 8 measured 25 % faster with the same drift
                             # on a 12-brick target, kept at 16 for rounder studs (untested in pick-and-place)

plate:
  thickness: 0.004           # assumed ~4 mm base-plate body (not measured here); top face at assembly_plate.z
  collision_margin_studs: 1  # chosen: studs with collision only under the target footprint and this many cells around it
  color: [0.55, 0.62, 0.55, 1.0]  # grey-green base plate (visual only)

pick_plate:
  color: [0.62, 0.62, 0.66, 1.0]   # visual only; top face at pick_area.z (a raised, flat pick area)

table:
  size: [1.6, 1.2, 0.02]     # chosen: half extents; large enough for both pick plates and the assembly plate
  color: [0.45, 0.35, 0.25, 1.0]  # wood-like, visual only
  floor_depth: 0.75          # chosen: m from the table top down to the floor, a usual table height; a dropped brick lands there
  floor_color: [0.3, 0.3, 0.32, 1.0]  # visual only

gripper:
  # Franka Emika Hand (datasheet): 0.73 kg, 80 mm stroke, 70 N continuous grasp
  # force; fingertip ~20 mm wide (workspace.yaml). Mocap-driven: the hand is a
  # free body welded (softly) to a mocap target; a later arm replaces the mocap.
  hand_mass: 0.73            # Franka Hand datasheet
  flange_mass: 0.01          # chosen: kg of the light mount the mocap weld drags; the hand hangs below it through the
                             # wrist force/torque sensor, so the sensor carries the hand's 0.73 kg, not the mount's
  finger_mass: 0.015         # approx. a Franka finger (franka_ros hand description, ~15 g)
  finger_length: 0.054       # approx. Franka finger length (~54 mm); only its reach below the palm matters here
  grip_force: 20.0           # N per finger, below the 70 N rating. tuned: 35 N makes MuJoCo's soft pad contact on a
                             # 12 g brick oscillate; 20 N holds (48 N of friction) with a 0.45 mm squeeze
  finger_kp: 2000.0          # N/m: the grip is a spring, target = brick width - 2*grip_force/kp (tuned: a force-
                             # saturated actuator pushing a constant force into the contact limit-cycles)
  close_speed: 0.1           # chosen: m/s the finger-to-finger command closes at before a grip's squeeze (Franka Hand:
                             # up to 0.1 m/s per finger is its datasheet's 0.05 m/s x 2): a brick met off-centre slides along
  finger_damping: 30.0       # N s/m (tuned with finger_kp: the grip settles in ~60 ms without chatter)
  finger_armature: 0.0       # kg reflected drive inertia; tuned: any armature makes the pad contact stiffer-looking and less stable
  pad_friction: [1.2, 0.01, 0.0001]  # rubber-like pads (Franka fingertips are rubber-coated)
  # pads win contact mixing (priority 1) and use MuJoCo's default impedance: the stiffer
  # brick setting (dmax 0.99+) makes a pad squeezing a 12 g brick chatter (tuned)
  pad_solimp: [0.9, 0.95, 0.001, 0.5, 2.0]
  pad_solref: [0.004, 1.0]  # as the brick contacts (notes)
  weld_solref: [0.02, 1.0]   # tuned: hand follows the mocap within ~1 mm when moving; a press is a bounded spring push
  palm_height: 0.03          # palm box height above the finger roots (Franka Hand body ~0.06 m, halved)

executor:
  speed: 0.4                 # m/s transport speed (Franka cartesian max 1.7 m/s; tuned: the 20 N grip holds)
  vertical_speed: 0.08       # chosen: m/s in the last 1-3 cm above a grasp or a seat
  clearance_z: 0.06          # chosen: m above the highest brick for transport
  pregrasp_z: 0.03           # chosen: m above the brick top before descending
  press_depth: 0.004         # chosen (a stud is 4.5 mm tall): m the mocap target goes below the seat: weld spring gives the press force
  press_time: 0.1            # s held once seated (tuned with the seat-stopping press; the release run in
                             # benchmarks/run_release.py succeeds on 99.7 % of the tasks run with it)
  seat_check_tol: 0.0003     # tuned with press_time: m: the press stops lowering once the brick is this close to its seat
  straighten_tilt: 2.0       # chosen below the scorer's 3 deg (wbm_gen/data/scoring.yaml): a placed brick tilted more (a cantilever tipped by a press) is pressed down where it rests
  support_shift_max: 0.002   # chosen: m: a brick is aimed at its supporters' actual studs, shifted at most this far
                             # from its nominal target (farther means something else went wrong)
  straighten_rounds: 2       # chosen: at most this many straightening presses per step (each re-checks every placed brick)
  grip_time: 0.3             # chosen: s to close / open the fingers (34 mm per finger at ~0.13 m/s)
  settle_time: 1.0           # chosen: s simulated after the last step before reading the final state
  retries: 2                 # chosen: grasp retries after a failed grasp (issue 6: retry a failed grasp)
  grasp_check_lift: 0.01     # chosen: m lifted before checking the brick came along
  grasp_check_tol: 0.004     # chosen (the scorer's 4 mm planar tolerance): m a held brick may lag the hand and still count as grasped
  seated_tol: 0.001          # chosen (half the scorer's +-2 mm seat tolerance): m: a brick observed higher than this above its seat is pressed again at press_location
  seat_force: 2.0            # chosen: N of upward push on the wrist (over its reading before the press) that, with the hand
                             # at the seat height, says the brick bottomed out on its studs (a brick weighs 0.1-0.2 N;
                             # seating pushes peak at 9-30 N on tier2/task_079)
  press_force_max: 30.0      # chosen: N: a press stops at this push whatever the height, about twice the 13 N clutch (a 47 N
                             # push slipped a brick 4 mm up the grip; 225 N flung bricks off the table)
  engage_force: 8.0          # tuned: N: a held brick set on its studs before the plan's press elsewhere is let go once
                             # the wrist feels this push (at 1-4 N tier4/task_002 and 007 stay on the stud tops)
  grasp_width_tol: 0.003     # chosen: m: held iff the fingers stop this close to the brick's width (a grip on nothing closes
                             # 2 * grip_force / finger_kp = 20 mm inside it)
  press_centre_tol: 0.001    # chosen: m: a plan press location this close to the brick's centre is pressed through the grip
  centre_squeeze: true       # chosen: before a grasp, squeeze the brick across the grasp axis and let go, so it ends centred in
                             # the hand on both axes and square to it whatever the perception's error (the hand knows its pose)
  centre_force: 3.0          # tuned: N per finger of the centring squeeze (at the grip's 20 N, letting go kicked a 2x2 15 deg
                             # and 3 mm aside on tier3/task_008; sliding a brick on the plate needs ~0.04 N)
  pick_margin: 0.005         # chosen: m per side an open finger keeps beyond the brick face and the clearance at a pick:
                             # room for 5 sigma of a 1 mm perception error (a 4x2's long side then needs 77.8 of the 80 mm stroke)
  held_creep: 0.0004         # notes (measured here): m: how far a held brick creeps in the grip on the way to its target (the compliant Panda:
                             # 0.11 / 0.25 mm rms along / across, at most 0.73 mm, over 15 carries of tier4/task_011 and
                             # tier3/task_005, oracle looks against the grasp's estimate); weighs the looks at the held brick
                             # against the grasp's estimate (a look with a 1 mm bias gets 0.13 of the weight)
  held_looks: 20             # chosen: observations of the held brick averaged above its target (a camera's frames; with the
                             # noisy perception's independent draws per look, 1 mm noise becomes 0.22 mm)
  held_looks_between: 80     # chosen: as held_looks, for a brick going between two placed neighbours (0.1 mm each side:
                             # 1 mm noise over 80 looks is 0.11 mm; over 20, 0.22 mm tipped tier4/task_008 and 012)
  held_look_dt: 0.05         # chosen: s between those looks (a 20 Hz camera), the hand holding still
  neighbour_clearance: 0.0004  # chosen: m at most the set-down aims away from a placed neighbour on its layer (two body gaps;
                             # within the ~1 mm the stud chamfers centre); two standard deviations of the held brick's place below that
  moved_tol: 0.001           # chosen (a quarter of the scorer's 4 mm): m: a placed brick observed to move farther during a
                             # step is listed as moved (at least 3 sigma of the perception's noise on a difference)
  search_high: 0.0015        # chosen: m: a held brick pressed or set down with its hand higher above the seat than a stud
                             # (4.5 mm) less this has not gone in among the studs: it stalled on their tops, and is searched
  search_step: 0.0012        # chosen: m each search try sets the brick down aside of the last aim: the stud chamfers centre
                             # within about 1 mm, so steps of 1.2 mm along and across the grid leave no gap a 1 mm bias falls in
  search_fine: 0.00015       # chosen: m: the search step along an axis between two placed neighbours (the 0.2 mm body gap leaves
                             # 0.1 mm a side; a brick 0.12 mm off wedged between two on tier3/task_005 with a 1 mm bias)
  search_tries: 8            # chosen: tries of the seat search (the four grid directions, then the four diagonals)
  assumed_pose_bias: 0.001   # chosen: m per axis: the perception BIAS the executor (and the env's scripted policy) ASSUMES: an
                             # error per brick that more looks do not average away; never the perception's true one, which a
                             # robot does not know. 1 mm: the noisy perception's default, what a calibrated tabletop RGB-D
                             # pose estimate of a Duplo brick is usually quoted at (~1 mm)
  assumed_pose_jitter: 0.0003  # chosen: m per axis: the per-look jitter it assumes (averaged away over looks; the noisy
                             # perception's default). Looks at a held brick are taken while they still shrink the error

events:
  max_speed: 1.0             # chosen: m/s: a brick faster than this is an event (transport moves at 0.4 m/s)
  check_every: 5             # chosen: physics steps between checks (10 ms; a brick at 1 m/s moves 1 cm in between)
  merge_gap: 0.1             # chosen: s: detections of one kind and brick closer than this are one event

env:
  # The Gymnasium environment (wbm_gen/env/assembly.py): what a policy observes and when an episode ends.
  perception_hz: 5.0         # chosen: Hz at which the state observation's brick poses are refreshed (a tabletop pose
                             # estimator's usual rate); between updates the last report is repeated, bricks_age says how old
  success_settle: 1.0        # chosen: s the target must stay built, the robot touching no brick, before an episode ends as a
                             # success (as executor.settle_time, the runner's wait before it reads the final state: a
                             # toppling 4x2 falls in ~0.3 s)

controller:
  # The Panda's delta end-effector pose + gripper controller (wbm_gen/sim/control/arm.py), robosuite's
  # OSC_POSE semantics, implemented as differential IK (mink) whose joint goals a jerk-limited trajectory
  # generator (ruckig) turns into the joint impedance controller's set points (the 'arm' section).
  control_hz: 20.0           # robosuite: OSC_POSE's default control_freq (20 Hz policy rate; 25 physics steps of 2 ms)
  max_dpos: 0.05             # robosuite: OSC_POSE default output_max, m of translation per control step at |action| = 1
  max_drot: 0.5              # robosuite: OSC_POSE default output_max, rad of rotation per control step at |action| = 1
  ik_iterations: 20          # chosen: IK steps per action at most (a 5 cm step converges in 2-4; notes: 0.1-0.3 ms each)
  ik_pos_tol: 0.00001        # chosen: m: IK stops this close to the goal (notes: mink reaches < 0.1 mm)
  ik_rot_tol: 0.0001         # chosen: rad, as ik_pos_tol
  ik_damping: 0.001          # chosen: mink's Levenberg-Marquardt damping, as the reachability check (wbm_gen/sim/reach.py)
  posture_cost: 0.001        # chosen: pull towards the ready pose, as the reachability check: settles the redundant joint
  limit_margin: 0.01         # chosen: rad the IK keeps inside the datasheet joint limits (~0.6 deg); a joint on it is a
                             # joint-limit event
  reach_tol: 0.001           # chosen: m: a goal the IK misses by more is out of reach: the command stays where the IK got
  reach_rot_tol: 0.01        # chosen: rad, as reach_tol (the reachability check's ROT_TOL)
  move_pos_tol: 0.001        # chosen: m: move_to is done when the measured fingertips are this close (the reach check's 1 mm)
  move_rot_tol: 0.01         # chosen: rad, as move_pos_tol
  move_accel: 1.0            # chosen: m/s^2 a scripted move speeds up and slows down at (the Franka allows 13): a move started
                             # at full speed jerked a held brick 0.4-0.6 mm along the fingers (tier3/task_004)
  move_settle: 1.0           # chosen: s move_to keeps issuing deltas after the nominal travel time before it gives up

arm:
  # The Franka Emika Panda as the real robot is: its interface's limits, its joint impedance and its joint
  # friction (issue 18). Limits are libfranka's constants (include/franka/rate_limiting.h; the FCI
  # documentation's "Robot and interface specifications", Panda): the interface rejects a command past them.
  max_joint_velocity: [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]        # libfranka: rad/s
  max_joint_acceleration: [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0]         # libfranka: rad/s^2
  max_joint_jerk: [7500.0, 3750.0, 5000.0, 6250.0, 7500.0, 10000.0, 10000.0]  # libfranka: rad/s^3
  max_joint_torque: [87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0]              # libfranka: N m, gravity included
  max_torque_rate: 1000.0            # libfranka: N m/s per joint
  max_translation: [1.7, 13.0, 6500.0]   # libfranka: Cartesian velocity m/s, acceleration m/s^2, jerk m/s^3
  max_rotation: [2.5, 25.0, 12500.0]     # libfranka: rad/s, rad/s^2, rad/s^3
  max_grasp_force: [70.0, 140.0]     # Franka Hand datasheet: N continuous, N peak
  limit_fraction: 0.9                # chosen: the trajectory generator plans at this fraction of each joint limit, the
                                     # margin libfranka's own examples keep for the arm's tracking of its command
  # Joint impedance: libfranka's Robot::setJointImpedance defaults (N m/rad, the values the arm boots with), the
  # largest of the interface's usual range; a joint impedance controller, not a position servo
  joint_stiffness: [3000.0, 3000.0, 3000.0, 2500.0, 2500.0, 2000.0, 2000.0]
  damping_ratio: 1.0                 # chosen: critical damping of each joint on its own inertia at the ready pose
  # Joint friction identified on a real Panda: tau_f(dq) = p1 / (1 + exp(-p2 (dq + p3))) - p1 / (1 + exp(-p2 p3)),
  # C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano, A. De Luca, "Dynamic Identification of the Franka Emika
  # Panda Robot With Retrieval of Feasible Parameters Using Penalty-Based Optimization", IEEE RA-L 4(4), 2019
  # (their published model, github.com/marcocognetti/FrankaEmikaPandaDynModel). MuJoCo models it as Coulomb
  # friction (frictionloss) plus viscous damping fitted to that curve (wbm_gen/sim/robots/friction.py)
  friction_p1: [0.54615, 0.87224, 0.64068, 1.2794, 0.83904, 0.30301, 0.56489]      # Gaz et al. 2019: N m
  friction_p2: [5.1181, 9.0657, 10.136, 5.5903, 8.3469, 17.133, 10.336]           # Gaz et al. 2019: s/rad
  friction_p3: [0.039533, 0.025882, -0.04607, 0.036194, 0.026226, -0.021047, 0.0035526]  # Gaz et al. 2019: rad/s
  friction_fit_speed: 1.0            # chosen: rad/s: the Coulomb + viscous fit covers joint speeds up to this (the
                                     # executor's moves stay under 1 rad/s)
  # Reflected rotor inertia (kg m^2) Franka gives for its FR3 drives (drake's franka_description README); the Panda's
  # drives are of the same kind. Without it the light wrist links make a stiff impedance ring
  armature: [0.605721456, 0.605721456, 0.462474144, 0.462474144, 0.205544064, 0.205544064, 0.205544064]

render:
  width: 640                 # notes: 640x480 frames measured at ~150 ms
  height: 480                # chosen: 4:3, as the width's measurement (notes)
  camera_pos: [1.05, -1.05, 1.0]  # chosen: fixed external camera: the whole Panda, both plates and the pick area
  camera_target: [0.25, 0.05, 0.15]  # chosen: between the assembly plate, the pick plates and the arm
  fovy: 45                   # degrees, MuJoCo's default camera field of view
  closeup_offset: [0.17, -0.24, 0.21]  # chosen: m from the assembly plate's centre, the 'target' camera: the plate and a
                                       # 4-layer product fill the frame, from the side away from the arm's base
  closeup_look_z: 0.03       # chosen: m above the plate the target camera looks at (about a 2-layer product's middle)
  closeup_fovy: 45           # degrees, as fovy (MuJoCo's default camera field of view)

perception:
  # The camera perception (wbm_gen/sim/sensors/camera_perception.py): brick poses estimated from rendered RGB-D images.
  # Overhead: an Intel RealSense D415; wrist: a D405 (Intel RealSense D400 series product family datasheet, rev. 2019+,
  # and the D405 datasheet). RMS depth error (datasheet): z^2 * subpixel / (focal length in pixels * baseline).
  width: 640                 # datasheet: a D415 depth stream mode, 640x480
  height: 480                # datasheet: as width
  vfov: 40.0                 # D415 datasheet: depth FOV 65 x 40 deg (16:9); a 4:3 mode keeps the 40 deg vertical, square
                             # pixels: fx = fy = 240 / tan(20 deg) = 659 px, ~52 deg horizontal
  baseline: 0.055            # D415 datasheet: 55 mm stereo baseline
  subpixel: 0.08             # D400 datasheet: subpixel RMS 0.08 in the depth RMS error formula (textured, well-lit scene)
  depth_unit: 0.001          # datasheet: D400 z16 depth in 1 mm units (the default depth scale)
  disparity_search: 126      # datasheet: the D400 stereo matcher's disparity search range (pixels, default). Min-Z is
                             # f_px * baseline / 126: the D415 at 1280x720 0.44 m (datasheet ~0.45 m), here (f 659 px)
                             # 0.29 m; the D405 at the hand's wrist camera (f 343 px) 4.9 cm
  max_range: 10.0            # D415 datasheet: ~10 m maximum range (varies with calibration, scene and lighting)
  wrist_baseline: 0.018      # D405 datasheet: 18 mm baseline
  wrist_max_range: 0.5       # D405 datasheet: ideal range 7 cm to 50 cm (the near end is Min-Z at its full resolution)
  wrist_depth_unit: 0.0001   # datasheet: the D405's default depth unit is 0.1 mm (the D415's 1 mm)
  edge_jump: 0.01            # chosen: m of depth step between neighbouring pixels taken as a discontinuity; a stereo
                             # matcher leaves such edge pixels invalid (occluded in one imager), as the datasheet's fill rate notes
  mount_height: 0.95         # chosen: m the overhead camera looks straight down from, over the middle of the released
                             # targets and pick layouts: the assembly plate's targets and all four pick columns in view
  mount_xy: [0.25, -0.03]    # chosen: m, that middle (targets x -0.13..0.14, picks x 0.25..0.63, y -0.31..0.24)
  calibration_mm: 2.0        # chosen: mm of camera-position error per episode (a typical hand-eye / extrinsic calibration)
  calibration_deg: 0.2       # chosen: deg of camera-orientation error, as calibration_mm
  min_pixels: 40             # chosen: a brick blob with fewer valid pixels is not seen (a 2x2 top at 0.9 m is ~450 px)
  min_saturation: 0.45       # chosen: HSV saturation of a brick pixel. notes: rendered by the overhead camera, brick pixels
                             # have a median of 0.64 (5th percentile 0.47-0.56), everything else at most 0.43 (the table)
  hue_tolerance: 25.0        # chosen: deg a pixel's hue may be from its brick colour's rendered hue
  above_support: 0.008       # chosen: m a brick pixel lies above its support (a plate's 4.5 mm studs plus 2 sigma of noise)
