"""The idealised floating hand: a Franka-Hand-like parallel gripper on a mocap weld, for fast runs.

Driven like the arm, by 20 Hz delta-pose actions (:class:`..control.hand.HandController`); its scene parts
(the mocap target, the weld, the finger actuators, the wrist force/torque sensor) are the scene's
(:mod:`..world.scene`). It sees the simulator only through a view of its own body, mocap target, finger
joints and actuators and wrist sensors.
"""

from __future__ import annotations

from typing import Any, Callable

import numpy as np

from ..control.hand import HandController
from ..sensors.view import SimView, robot_entries
from .base import ControlledRobot, quat_xyzw

#: The hand's joints (a free joint and two finger slides), actuators and sensors in the scene.
JOINTS = ("hand", "finger_left", "finger_right")
ACTUATORS = ("finger_left", "finger_right")
SENSORS = ("wrist_force", "wrist_torque")


class MocapHand(ControlledRobot):
    """The idealised hand of a task scene (see the module docstring).

    Args:
        scene: A scene from :func:`..world.scene.build_scene`.
        step_physics: Advances the physics one timestep (default: the scene's own step).
    """

    name = "hand"

    def __init__(self, scene: Any, step_physics: Callable[[], None] | None = None):
        m = scene.model
        allowed = robot_entries(m, joints=JOINTS, actuators=ACTUATORS, sensors=SENSORS, bodies=("hand",),
                                mocap_bodies=("hand_target",))
        self.view = SimView(scene.data, allowed)
        if step_physics is None:
            step_physics = _stepper(scene)
        self.ctl = HandController(m, self.view, scene.params, step_physics)
        self._force = int(m.sensor("wrist_force").adr[0])
        self._torque = int(m.sensor("wrist_torque").adr[0])
        self.timestep = float(m.opt.timestep)

    def proprioception(self) -> dict[str, np.ndarray]:
        c, v = self.ctl, self.view
        pos, R = c.measured_pose()
        sd = v.sensordata
        none = np.zeros(0)
        return {"robot0_eef_pos": pos, "robot0_eef_quat": quat_xyzw(R), "robot0_gripper_qpos": v.qpos[c.finger_qpos],
                "robot0_joint_pos": none, "robot0_joint_vel": none,
                "robot0_eef_force": sd[self._force:self._force + 3], "robot0_eef_torque": sd[self._torque:self._torque + 3],
                "robot0_eef_pos_cmd": c.cmd_pos.copy(), "robot0_eef_quat_cmd": quat_xyzw(c.cmd_rot),
                "robot0_joint_pos_cmd": none}

    def planner(self) -> None:
        """No wrist limit: every heading is fine."""
        return None


def _stepper(scene: Any) -> Callable[[], None]:
    """One physics step of ``scene`` (a closure: the robot keeps no handle on the scene; ``mj_step`` bound once)."""
    from ..world.scene import import_mujoco

    mj_step, model, data = import_mujoco().mj_step, scene.model, scene.data

    def step() -> None:
        mj_step(model, data)
    return step
