"""The Panda's drives: gravity is paid out of the motors' torque limits, friction is the identified one."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from wbm_gen.sim.robots.friction import coulomb_viscous, sigmoid_friction
from wbm_gen.sim.robots.kinematics import ARM_JOINTS, PREFIX, READY, ZERO_OFFSET, attach_panda, mount
from wbm_gen.sim.world.params import load_sim_params, with_overrides


def _panda(params) -> tuple[mujoco.MjModel, mujoco.MjData]:
    world = mujoco.MjSpec()
    world.option.timestep = 0.002
    world.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    attach_panda(world, mount(), params)
    m = world.compile()
    return m, mujoco.MjData(m)


def _hold(m, d, pose, steps=500):
    """Command the arm to hold ``pose`` (its actuators' set points) from there, at rest, for ``steps``."""
    joints = [PREFIX + n for n in ARM_JOINTS]
    for n, q in zip(joints, pose):
        d.qpos[m.joint(n).qposadr[0]] = q
    for n, q in zip(joints, pose):
        act = next(i for i in range(m.nu) if m.actuator_trnid[i][0] == m.joint(n).id)
        d.ctrl[act] = q
    mujoco.mj_forward(m, d)
    for _ in range(steps):
        mujoco.mj_step(m, d)
    return joints


# the arm stretched out horizontally: joint 2 carries the whole arm's weight (the ready pose's elbow folded back)
STRETCHED = [q - off for q, off in zip((0.0, math.pi / 2 - 0.2, 0.0, -0.3, 0.0, 1.0, 0.0), ZERO_OFFSET)]


def _gravity_torque(m, pose, joint):
    """Joint torque gravity puts on ``joint`` at ``pose`` at rest, by MuJoCo's inverse dynamics (no gravcomp)."""
    d = mujoco.MjData(m)
    for n, q in zip([PREFIX + j for j in ARM_JOINTS], pose):
        d.qpos[m.joint(n).qposadr[0]] = q
    m2 = m.__copy__()
    m2.body_gravcomp[:] = 0.0
    mujoco.mj_forward(m2, d)
    d.qacc[:] = 0.0  # at rest and held: the torque that keeps it from accelerating
    mujoco.mj_inverse(m2, d)
    return abs(float(d.qfrc_inverse[m.joint(PREFIX + joint).dofadr[0]]))


def test_gravity_is_inside_the_torque_budget_a_held_pose_at_the_limit_saturates():
    base = load_sim_params()
    m, d = _panda(base)
    g2 = _gravity_torque(m, STRETCHED, "joint2")
    assert 10.0 < g2 < 87.0  # the stretched arm's weight on joint 2 (N m), inside the datasheet's 87
    # with the datasheet's budget, the motors hold the pose: joint 2 stays put
    joints = _hold(m, d, STRETCHED)
    j2 = m.joint(joints[1])
    assert abs(d.qpos[j2.qposadr[0]] - STRETCHED[1]) < 0.01
    # a budget below the gravity torque: the motor saturates at its limit and the arm sags, as a real one would
    weak = with_overrides(base, {"arm": {"max_joint_torque": [87.0, 0.5 * g2, 87.0, 87.0, 12.0, 12.0, 12.0]}})
    m, d = _panda(weak)
    joints = _hold(m, d, STRETCHED, steps=50)
    dof = m.joint(joints[1]).dofadr[0]
    assert abs(d.qfrc_actuator[dof]) == pytest.approx(0.5 * g2, rel=1e-6)
    assert abs(d.qpos[m.joint(joints[1]).qposadr[0]] - STRETCHED[1]) > 0.01


def test_no_free_torque_no_passive_gravity_compensation_or_package_damping():
    m, _ = _panda(load_sim_params())
    for n in ARM_JOINTS:
        j = m.joint(PREFIX + n)
        assert m.jnt_actgravcomp[j.id] == 1  # gravity compensation through the actuators, clamped with them
        assert m.jnt_actfrclimited[j.id] == 1
        assert m.dof_damping[j.dofadr[0]] < 1.0  # not the package's 100 / 10 N m s/rad


def test_a_sharp_sigmoid_fits_as_pure_coulomb_friction():
    # p2 -> infinity: the sigmoid is a step from -p1/2 to +p1/2 (p3 = 0), which is Coulomb friction p1/2, no viscous part
    fc, fv = coulomb_viscous(0.8, 1e4, 0.0, 1.0)
    assert fc == pytest.approx(0.4, rel=1e-3)
    assert fv == pytest.approx(0.0, abs=1e-3)


def test_a_shallow_sigmoid_fits_as_pure_viscous_friction():
    # p2 small: the sigmoid is its tangent at 0, p1 p2 / 4 * v (the logistic's slope at 0 is 1/4), no Coulomb part
    p1, p2 = 0.8, 0.1
    fc, fv = coulomb_viscous(p1, p2, 0.0, 1.0)
    assert fv == pytest.approx(p1 * p2 / 4, rel=1e-3)
    assert fc == pytest.approx(0.0, abs=1e-4)


def test_the_identified_friction_is_zero_at_rest():
    arm = load_sim_params().arm_params
    for p in zip(arm.friction_p1, arm.friction_p2, arm.friction_p3):
        assert float(sigmoid_friction(0.0, *p)) == pytest.approx(0.0, abs=1e-12)


def test_the_ready_pose_is_held_within_a_millimetre_by_the_impedance_alone():
    m, d = _panda(load_sim_params())
    pose = [q - off for q, off in zip(READY, ZERO_OFFSET)]
    joints = _hold(m, d, pose, steps=1000)
    err = np.array([d.qpos[m.joint(n).qposadr[0]] for n in joints]) - pose
    # gravity compensated by the motors; Coulomb friction (< 0.3 N m) over 2,000 N m/rad leaves < 0.2 mrad
    assert np.abs(err).max() < 2e-4
