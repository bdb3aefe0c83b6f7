"""The delta end-effector pose controller on the bare Panda in physics (gravity on, no mocap)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from wbm_gen.model.errors import UsageError
from wbm_gen.sim.control.arm import CUT_BACK, JOINT_LIMIT, ArmController, as_action
from wbm_gen.sim.world.params import load_sim_params
from wbm_gen.model.rotation import rotation_angle as _rot_error
from wbm_gen.sim.robots.kinematics import build_robot

HOLD_OPEN = [0.0] * 6 + [-1.0]


@pytest.fixture(scope="module")
def robot():
    return build_robot()


def _fresh(robot):
    import mujoco as mj

    data = mj.MjData(robot.model)
    data.qpos[:] = robot.home
    return ArmController.on_model(robot.model, data, robot), data


def _rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def test_scales_and_rate_are_robosuites():
    # robosuite OSC_POSE defaults: output_max 0.05 m / 0.5 rad, control_freq 20 Hz; 500 Hz physics -> 25 substeps
    c = load_sim_params().controller
    assert (c["max_dpos"], c["max_drot"], c["control_hz"]) == (0.05, 0.5, 20.0)


def test_zero_action_holds_the_pose_with_gravity_on(robot):
    ctl, data = _fresh(robot)
    assert robot.model.opt.gravity[2] == pytest.approx(-9.81)
    assert ctl.substeps == 25  # 1 / (20 Hz * 2 ms)
    p0, R0 = ctl.measured_pose()
    for _ in range(40):  # 40 actions at 20 Hz = 2 s
        ctl.step(HOLD_OPEN)
    assert data.time == pytest.approx(2.0)
    p, R = ctl.measured_pose()
    assert np.linalg.norm(p - p0) < 1e-3
    assert _rot_error(R, R0) < 1e-3


def test_full_dx_from_rest_is_cut_back_by_the_arms_limits_and_reaches_a_10_cm_goal(robot):
    ctl, _ = _fresh(robot)
    p0, _ = ctl.measured_pose()
    ctl.step([1.0, 0, 0, 0, 0, 0, -1.0])
    # 5 cm in 50 ms from rest is 1 m/s reached at once: past every joint's acceleration and jerk limit. The step is cut
    # back (the commanded joints head for the goal's as fast as the limits allow), and the controller says so
    d = ctl.cmd_pos - p0
    assert 0.0 < d[0] < 0.05
    assert np.hypot(d[1], d[2]) < 0.1 * d[0]
    assert [e.kind for e in ctl.events] == [CUT_BACK]
    # asked again tick by tick (from the commanded pose, as every caller does), the command gets to 10 cm and stays
    goal = p0 + [0.10, 0.0, 0.0]
    for _ in range(60):
        ctl.step([*np.clip((goal - ctl.cmd_pos) / 0.05, -1, 1), 0, 0, 0, -1.0])
    assert ctl.cmd_pos == pytest.approx(goal, abs=1e-5)
    for _ in range(20):
        ctl.step(HOLD_OPEN)
    assert np.linalg.norm(ctl.measured_pose()[0] - (p0 + [0.10, 0.0, 0.0])) < 1e-3
    assert {e.kind for e in ctl.events} == {CUT_BACK}


def test_rotation_delta_turns_about_the_world_axis(robot):
    ctl, _ = _fresh(robot)
    p0, R0 = ctl.measured_pose()
    ctl.step([0, 0, 0, 0, 0, 0.02, -1.0])
    # daz = 0.02 * 0.5 rad = 0.01 rad about world z (small enough to make in one tick from rest), applied on the left:
    # R = Rz(0.01) R0
    assert ctl.cmd_rot == pytest.approx(_rz(0.01) @ R0, abs=1e-9)
    for _ in range(9):  # nine more: 0.1 rad in all
        ctl.step([0, 0, 0, 0, 0, 0.02, -1.0])
    for _ in range(30):
        ctl.step(HOLD_OPEN)
    p, R = ctl.measured_pose()
    assert _rot_error(R, _rz(0.1) @ R0) < 0.01
    assert _rot_error(R, R0) == pytest.approx(0.1, abs=0.01)
    assert np.linalg.norm(p - p0) < 1e-3  # the fingertip site turns in place


def test_actions_outside_the_box_are_clipped(robot):
    # clipped to the box: (3, -7, inf) -> (1, -1, 1); grip 5 -> 1 (closed)
    assert as_action([3.0, -7.0, math.inf, 0, 0, 0, 5.0]).tolist() == [1.0, -1.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    ctl, _ = _fresh(robot)
    ctl.apply([3.0, -7.0, math.inf, 0, 0, 0, 5.0])
    assert ctl.grip == 1.0 and ctl.finger_target(ctl.grip) == 0.0


@settings(max_examples=25, deadline=None)
@given(a=st.lists(st.floats(-2.0, 2.0), min_size=3, max_size=3))
def test_a_translation_goal_is_the_commanded_pose_plus_the_clipped_delta(robot, a):
    ctl, _ = _fresh(robot)
    p0 = ctl.cmd_pos.copy()
    small = [v / 500 for v in a]  # at most 0.1 mm per axis: a step the arm makes in one tick from rest
    ctl.apply([*small, 0, 0, 0, -1.0])
    want = np.clip(small, -1, 1) * 0.05
    assert ctl.cmd_pos - p0 == pytest.approx(want, abs=1e-12)
    # the IK solved it: the robot-only kinematics are at the goal
    assert np.linalg.norm(robot.ee_pose(ctl.ik.config.data)[0] - ctl.cmd_pos) < 1e-4


def test_nan_and_wrong_length_are_usage_errors(robot):
    ctl, _ = _fresh(robot)
    with pytest.raises(UsageError, match="index 3 are NaN"):
        ctl.step([0, 0, 0, math.nan, 0, 0, 0])
    with pytest.raises(UsageError, match="7 values"):
        ctl.step([0, 0, 0])


def test_a_goal_beyond_reach_stops_at_the_joint_limits_and_says_so(robot):
    ctl, data = _fresh(robot)
    p0, R0 = ctl.measured_pose()
    import mujoco as mj

    q = np.zeros(4)
    mj.mju_mat2Quat(q, R0.ravel())
    res = ctl.move_to(p0 + [2.0, 0.0, 0.0], q, timeout=6.0)  # 2 m away: the Panda reaches ~0.85 m
    assert not res.reached and res.events
    for _ in range(20):
        ctl.step(HOLD_OPEN)
    assert np.isfinite(data.qpos).all() and np.isfinite(ctl.cmd_pos).all()
    ev = [e for e in ctl.events if e.kind == JOINT_LIMIT and not e.goal_reached]
    assert ev and ev[-1].joints
    # the joints it names got near their clamp (limit - limit_margin): within the ground the trajectory had left to
    # cover when the goal was let go (the last steps were cut back); no joint went past its limit
    margin = load_sim_params().controller["limit_margin"]
    names = list(robot.arm_joints)
    for n in ev[-1].joints:
        i = names.index(n)
        v = data.qpos[robot.arm_qpos[i]]
        lo, hi = robot.limits[i]
        assert margin - 0.005 <= min(v - lo, hi - v) <= margin + 0.05
    q = data.qpos[robot.arm_qpos]
    assert np.all(q >= robot.limits[:, 0]) and np.all(q <= robot.limits[:, 1])
    # no wind-up: the command stayed where the arm can be (not 2 m out), so stepping back moves the arm back at
    # at once. A wound-up command (2 m out) would leave the arm where it is for 40 steps; here 8 steps of -5 cm
    # bring it >= 2 cm back (measured 3.1: from rest the arm's limits cut the first steps back, and the stretched arm
    # is near a singularity, where the damped IK is slow)
    before = ctl.measured_pose()[0]
    for _ in range(8):
        ctl.step([-1.0, 0, 0, 0, 0, 0, -1.0])
    assert before[0] - ctl.measured_pose()[0][0] >= 0.02


def test_move_to_converges_within_tolerance(robot):
    from wbm_gen.sim.robots.kinematics import hand_down_quat

    ctl, _ = _fresh(robot)
    p0, _ = ctl.measured_pose()
    goal = p0 + [0.0, 0.1, -0.15]
    res = ctl.move_to(goal, hand_down_quat(30.0), speed=0.3)
    assert res.reached and res.pos_error <= 1e-3 and res.rot_error <= 0.01
    # the hand also turns 114 deg (2.0 rad) to the new heading: at the arm's Cartesian rotation speed (0.9 * 2.5 rad/s)
    # that takes at least 0.89 s = 18 steps (the 0.18 m at 0.3 m/s only 12), more while the limits cut the first steps
    # back; the arm then settles within the move's timeout
    assert 18 <= res.steps <= 18 + 20


def test_the_impedance_with_velocity_feedforward_tracks_a_steady_motion(robot):
    import mujoco as mj

    data = mj.MjData(robot.model)
    data.qpos[:] = robot.home
    ctl = ArmController.on_model(robot.model, data, robot)
    for _ in range(20):  # 1 s at 0.1 m/s along y
        ctl.step([0.0, 0.1, 0.0, 0.0, 0.0, 0.0, -1.0])
    # K (q_d - q) + D (dq_d - dq): at a steady speed the error obeys a homogeneous (critically damped) equation and
    # dies out, so the arm does not lag its command (without the D dq_d lead it would lag by D / K * speed: 5 mm)
    assert ctl.tracking_error()[0] < 0.001


def test_the_ik_step_is_minks_to_the_last_bit(robot):
    """The controller's IK step (:class:`wbm_gen.sim.control.ik.QPStep`) against ``mink.solve_ik`` on the same
    configuration and target: near goals, goals out of reach, joints on and past their limits."""
    import mink

    from wbm_gen.sim.control.ik import IK

    ik = IK(robot, load_sim_params().controller)
    assert ik._step is not None  # this install has mink's native Lie operations: the fast step is in use
    G = ik._step._G.copy()
    rng = np.random.default_rng(7)
    lo, hi = robot.limits[:, 0], robot.limits[:, 1]
    home_pos, home_rot = robot.ee_pose(ik.config.data)
    compared = raised = 0
    for k in range(150):
        # joints anywhere in (and, one case in five, a little past) their range; goals from 1 cm to 1.5 m away
        q = lo + (hi - lo) * rng.uniform(-0.05 if k % 5 == 0 else 0.0, 1.05 if k % 5 == 0 else 1.0, 7)
        ik.set_arm(q)
        pos = home_pos + rng.normal(0.0, [0.01, 0.1, 0.5][k % 3], 3)
        rot = mink.SO3.exp(rng.normal(0.0, 0.8, 3)).as_matrix() @ home_rot
        ik.task.set_target(mink.SE3.from_rotation_and_translation(mink.SO3.from_matrix(rot), pos))
        for _ in range(3):  # a few steps along, as a solve takes them
            try:
                want = mink.solve_ik(ik.config, [ik.task, ik.posture], 1.0, "daqp", damping=ik.damping,
                                     limits=ik.limits)
            except mink.NoSolutionFound:
                with pytest.raises(mink.NoSolutionFound):
                    ik.qp_step()
                raised += 1
                break
            got = ik.qp_step()
            assert got.dtype == want.dtype and np.array_equal(got, want), (k, got - want)
            compared += 1
            ik.config.integrate_inplace(want, 1.0)
    assert compared > 300 and np.array_equal(ik._step._G, G)  # and the constant constraints stay constant
