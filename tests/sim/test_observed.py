"""The policy's view of the Panda: its commanded pose follows the arm controller's, from observations alone."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from wbm_gen.sim.control.arm import ArmController
from wbm_gen.sim.control.observed import ObservedController, ObservedPanda, eef_rotation
from wbm_gen.sim.world.params import load_sim_params
from wbm_gen.sim.robots.kinematics import build_robot


@pytest.fixture(scope="module")
def robot():
    return build_robot()


def _obs(ctl: ArmController, data, robot) -> dict:
    """What the environment observes of the bare arm (episode.py's proprioception, robosuite's quaternion order)."""
    import mujoco as mj

    pos, R = ctl.measured_pose()
    q = np.zeros(4)
    mj.mju_mat2Quat(q, R.reshape(-1))
    fq = [robot.model.joint(n).qposadr[0] for n in robot.finger_joints]
    return {"robot0_eef_pos": pos, "robot0_eef_quat": np.array([q[1], q[2], q[3], q[0]]),
            "robot0_gripper_qpos": data.qpos[fq].copy(), "robot0_joint_pos": data.qpos[robot.arm_qpos].copy(),
            "robot0_eef_force": np.zeros(3), "robot0_eef_torque": np.zeros(3)}


def _pair(robot):
    import mujoco as mj

    data = mj.MjData(robot.model)
    data.qpos[:] = robot.home
    real = ArmController(robot.model, data, robot)

    def send(a):
        real.step(a)
        return _obs(real, data, robot)

    return real, ObservedController(load_sim_params(), send, _obs(real, data, robot))


def test_quaternion_order_round_trips(robot):
    real, shadow = _pair(robot)
    assert np.allclose(eef_rotation(shadow.obs), real.measured_pose()[1], atol=1e-12)


def test_a_goal_out_of_reach_is_replaced_as_the_controller_replaces_it(robot):
    # 2 m out along x in 5 cm steps: past the arm's reach (~0.85 m), where the controller keeps the pose its IK
    # reached and says so; the shadow runs the same IK from the same joints and must make the same calls
    real, shadow = _pair(robot)
    start = shadow.cmd_pos.copy()
    for _ in range(40):
        shadow.step([1, 0, 0, 0, 0, 0, 0])
    kinds = [e.kind for e in real.events if not e.goal_reached]
    assert kinds and [e.kind for e in shadow.events if not e.goal_reached] == kinds
    assert np.allclose(shadow.cmd_pos, real.cmd_pos, atol=1e-9)
    # not the sum of the actions (2 m further along x): the commands were cut back to what the IK reached
    assert np.linalg.norm(shadow.cmd_pos - (start + [2.0, 0, 0])) > 0.5


@settings(max_examples=6, deadline=None)
@given(st.lists(st.lists(st.floats(-0.3, 0.3), min_size=7, max_size=7), min_size=1, max_size=6))
def test_the_commanded_pose_follows_the_controllers(robot, actions):
    # small deltas from the ready pose stay in reach: the real controller keeps every goal, and the shadow's
    # integration of the same actions must land on the same commanded pose (and the same grip)
    real, shadow = _pair(robot)
    for a in actions:
        shadow.step(a)
        assert not [e for e in real.events if not e.goal_reached]
        assert np.allclose(shadow.cmd_pos, real.cmd_pos, atol=1e-12)
        assert np.allclose(shadow.cmd_rot, real.cmd_rot, atol=1e-12)
        assert shadow.grip == real.grip
    # its clock counts the physics steps the environment ran: 25 per action
    assert shadow.time == pytest.approx(real.time)


def test_the_hand_interface_moves_the_real_arm(robot):
    # PandaControl's move_to on the shadow drives the real arm there through actions alone
    real, shadow = _pair(robot)
    hand = ObservedPanda(shadow, load_sim_params())
    goal = hand.hand_pos + np.array([0.05, -0.03, -0.04])
    left = hand.move_to(goal, None, speed=0.25)
    assert left <= 0.001
    assert np.linalg.norm(real.measured_pose()[0] - goal) <= 0.001
    # the robot's clock counts the physics steps the executor waited; the environment has run the whole of the
    # last control period (observations come at its end): ahead by less than one period
    assert 0.0 <= real.time - hand.time < shadow.dt
