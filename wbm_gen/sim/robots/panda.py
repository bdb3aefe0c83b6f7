"""The Franka Panda of a task scene: the 20 Hz delta-pose controller (:mod:`..control.arm`) on the arm.

The scene is :func:`.panda_model.build_panda_scene`'s. The robot sees the simulator only through a view of
its arm and finger joints, their actuators, the wrist force/torque sensor and the fingertip site. Its
proprioception is robosuite's (fingertip pose, fingers, joints, wrist wrench) plus the controller's
commanded pose and joints, which a real Franka's interface reports too.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from ..control.arm import ArmController, WristPlanner
from ..sensors.view import SimView, robot_entries
from .base import ControlledRobot, quat_xyzw
from .kinematics import PREFIX, build_robot
from .mocap_hand import _stepper
from .panda_model import PandaScene, build_panda_scene  # noqa: F401  (re-exported)


class Panda(ControlledRobot):
    """The Panda of a :class:`~.panda_model.PandaScene` (see the module docstring).

    Args:
        scene: The scene.
        step_physics: Advances the physics one timestep (and whatever watches it); default the scene's step.
    """

    name = "panda"

    def __init__(self, scene: PandaScene, step_physics: Callable[[], None] | None = None):
        m, r = scene.model, scene.robot
        by_joint = {int(m.actuator_trnid[i][0]): i for i in range(m.nu)}
        actuators = [m.actuator(by_joint[m.joint(n).id]).name for n in r.arm_joints + r.finger_joints]
        allowed = robot_entries(m, joints=r.arm_joints + r.finger_joints, actuators=actuators,
                                sensors=(PREFIX + "wrist_force", PREFIX + "wrist_torque"), sites=(r.ee_site,))
        self.view = SimView(scene.data, allowed)
        self.kinematics = build_robot(scene.profile, base=r.base)
        self.params = scene.params
        self.ctl = ArmController(m, self.view, self.kinematics, scene.params, step_physics or _stepper(scene))
        self._force = int(m.sensor(PREFIX + "wrist_force").adr[0])
        self._torque = int(m.sensor(PREFIX + "wrist_torque").adr[0])
        self._dq = np.array([m.joint(n).dofadr[0] for n in r.arm_joints])
        self.timestep = float(m.opt.timestep)
        self.wrist_range = tuple(float(v) for v in m.joint(r.arm_joints[-1]).range)

    def proprioception(self) -> dict[str, np.ndarray]:
        c, v = self.ctl, self.view
        pos, R = c.measured_pose()
        sd = v.sensordata
        return {"robot0_eef_pos": pos, "robot0_eef_quat": quat_xyzw(R), "robot0_gripper_qpos": v.qpos[c.finger_qpos],
                "robot0_joint_pos": v.qpos[c.arm_qpos], "robot0_joint_vel": v.qvel[self._dq],
                "robot0_eef_force": sd[self._force:self._force + 3], "robot0_eef_torque": sd[self._torque:self._torque + 3],
                "robot0_eef_pos_cmd": c.cmd_pos.copy(), "robot0_eef_quat_cmd": quat_xyzw(c.cmd_rot),
                "robot0_joint_pos_cmd": c.q_cmd.copy()}

    def planner(self) -> WristPlanner:
        """Joint 7's room along a path, from the arm's own kinematics (a separate IK)."""
        return WristPlanner(self.kinematics, self.params)
