"""The trajectory generator keeps to each of a real Franka's joint limits, and cuts a step back it cannot make."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from wbm_gen.sim.control.trajectory import JointTrajectory
from wbm_gen.sim.world.params import load_sim_params

DT, PERIOD = 0.002, 0.05


def _arm(**changes):
    return dataclasses.replace(load_sim_params().arm_params, **changes)


def _run(traj: JointTrajectory, goals, velocities=None):
    """Plan each goal in turn for one period; every set point sampled, and the fractions planned."""
    points, fracs = [traj.now], []
    for k, g in enumerate(goals):
        v = np.zeros(7) if velocities is None else velocities[k]
        fracs.append(traj.plan(g, v))
        for _ in range(int(round(PERIOD / DT))):
            points.append(traj.advance())
    return points, fracs


def _peaks(points):
    dq = np.array([p.dq for p in points])
    ddq = np.array([p.ddq for p in points])
    jerk = np.abs(np.diff(ddq, axis=0)) / DT
    return np.abs(dq).max(0), np.abs(ddq).max(0), jerk.max(0)


def test_a_step_from_rest_is_cut_back_by_the_jerk_limit():
    # from rest, a joint whose acceleration and velocity limits are out of the way moves at most j T^3 / 6 in T
    # (constant jerk j from zero acceleration): 1 rad in one 50 ms tick is far more than that
    j = 100.0
    arm = _arm(limit_fraction=1.0, max_joint_jerk=(j,) * 7, max_joint_acceleration=(1e3,) * 7,
               max_joint_velocity=(1e3,) * 7)
    traj = JointTrajectory(arm, DT, PERIOD)
    traj.reset(np.zeros(7))
    goal = np.zeros(7)
    goal[1] = 1.0
    points, (frac,) = _run(traj, [goal])
    bound = j * PERIOD ** 3 / 6
    assert 0.0 < frac < 1.0
    assert points[-1].q[1] <= bound * (1 + 1e-6)
    assert _peaks(points)[2][1] <= j * (1 + 1e-6)


@pytest.mark.parametrize("which", ["velocity", "acceleration", "jerk"])
def test_a_fast_stream_of_goals_stays_within_each_limit(which):
    # a goal stream at 3 rad/s on every joint: past the velocity limit (2.175 / 2.61 rad/s), and started from rest in
    # one tick, past the acceleration and jerk limits too; each limit planned at limit_fraction
    arm = load_sim_params().arm_params
    traj = JointTrajectory(arm, DT, PERIOD)
    q0 = np.zeros(7)
    traj.reset(q0)
    speed = 3.0
    goals = [q0 + speed * PERIOD * (k + 1) for k in range(40)]
    vel = [np.full(7, speed)] * 40
    points, fracs = _run(traj, goals, vel)
    vmax, amax, jmax = _peaks(points)
    f = arm.limit_fraction
    limit = {"velocity": (vmax, arm.max_joint_velocity), "acceleration": (amax, arm.max_joint_acceleration),
             "jerk": (jmax, arm.max_joint_jerk)}[which]
    assert np.all(limit[0] <= f * np.asarray(limit[1]) * (1 + 1e-6))
    assert min(fracs) < 1.0  # the limits cut the stream back: it could not be followed


def test_the_torque_rate_bounds_the_jerk_by_the_inertia():
    # a joint of inertia I commanded at jerk j changes its torque at I j: 0.9 * 1,000 N m/s over 2 kg m^2 is 450 rad/s^3
    arm = load_sim_params().arm_params
    traj = JointTrajectory(arm, DT, PERIOD, inertia=[2.0] * 7)
    assert traj.max_jerk == pytest.approx(np.minimum(arm.limit_fraction * np.asarray(arm.max_joint_jerk), 450.0))


def test_a_reachable_step_is_met_exactly_at_the_period_end():
    arm = load_sim_params().arm_params
    traj = JointTrajectory(arm, DT, PERIOD)
    traj.reset(np.zeros(7))
    goal = np.full(7, 1e-4)  # 0.1 mrad: well within every limit in 50 ms
    points, (frac,) = _run(traj, [goal])
    assert frac == 1.0
    assert points[-1].q == pytest.approx(goal, abs=1e-12)
    assert np.all(points[-1].dq == pytest.approx(0.0, abs=1e-9))


def test_a_moving_set_point_told_to_stop_brakes_without_a_jump():
    arm = load_sim_params().arm_params
    traj = JointTrajectory(arm, DT, PERIOD)
    traj.reset(np.zeros(7))
    v = 1.0
    goals = [np.full(7, v * PERIOD * (k + 1)) for k in range(20)]
    points, _ = _run(traj, goals, [np.full(7, v)] * 20)
    # then the same goal again at rest: the set point is moving, it brakes (an overshoot within the limits)
    more, _ = _run(traj, [goals[-1]] * 10)
    allp = points + more[1:]
    _, amax, jmax = _peaks(allp)
    f = arm.limit_fraction
    assert np.all(amax <= f * np.asarray(arm.max_joint_acceleration) * (1 + 1e-6))
    assert np.all(jmax <= f * np.asarray(arm.max_joint_jerk) * (1 + 1e-6))
    assert np.abs(allp[-1].dq).max() < 1e-6
