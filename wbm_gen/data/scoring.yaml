# Scoring tolerances of `wbm-gen score` (wbm_gen.scoring). Copy this file and
# pass it with --tolerances to score with other limits. Units: metres, degrees.
# Every default is chosen so that each error the benchmark must catch (a brick
# one stud off, rotated, on the stud tops, tilted, left in the pick area) fails
# with a wide margin while simulator jitter and perception noise pass.
tolerances:
  # Planar centre error (and, for a connection, error of the relative offset).
  # A one-stud error is 16 mm and a half-stud error 8 mm; a brick whose studs
  # engage cannot sit more than ~1 mm off (Duplo stud clearance 0.1-1 mm), so
  # 4 mm (a quarter pitch) accepts simulator jitter and pose-estimate noise and
  # rejects every half-stud error. It is also below half the pitch, so snapping
  # an observed brick to its nearest lattice position is never ambiguous.
  planar: 0.004
  # Yaw error, modulo the brick's symmetry (90 deg for 2x2, 180 deg for 4x2).
  # 5 deg moves a 4x2's corner by 35.8 mm * sin(5 deg) = 3.1 mm, within the
  # planar tolerance; a 90 deg rotation is 18x beyond it.
  yaw: 5.0
  # Seated: |z - target z| of the bottom face (and of a connection's press-in
  # depth). A brick resting on stud tops sits 4.5 mm high (stud height) and a
  # brick one layer off 19.1 mm; 2 mm accepts contact penetration and jitter of
  # a physics engine (< 1 mm) and rejects stud tops with 2.5 mm to spare.
  # (lego_sim's 4 mm cannot tell a seated brick from one on stud tops.)
  seat_z: 0.002
  # Tilt: angle between the brick's up axis and world z, from roll/pitch or
  # quat. A 4x2 with one end on stud tops tilts asin(4.5 / 63.8) = 4.0 deg and
  # a 2x2 8.1 deg; 3 deg rejects both while a pressed brick is level (< 1 deg).
  tilt: 3.0
  # Perception: a perceived initial brick counts as a detection of a true one
  # (same type and colour) only within this planar distance. Initial bricks are
  # at least 3 cm apart edge to edge, so centres of neighbours are >= ~6 cm
  # apart: a detection within 3 cm cannot belong to a neighbour.
  perception_match: 0.03
