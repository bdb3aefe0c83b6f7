"""The one robot interface: what the runner and the environment step, and what a driver of the robot reads.

A robot is the simulated hardware plus its low-level controller. It sees the simulator only through a
:class:`~..sensors.view.SimView` of its own joints, actuators, sensors and sites. Each 20 Hz tick, its
owner reads :meth:`Robot.proprioception` and hands it to whatever decides (the motion driver of the
executor, or a policy), then applies the action with :meth:`Robot.step`.
"""

from __future__ import annotations

from typing import Any, Mapping, Protocol, Sequence

import numpy as np


class Robot(Protocol):
    """A robot in a task scene.

    Attributes:
        name: Robot name as recorded in a run (``panda``, ``hand``).
        events: Controller events so far (goals cut back, joints on their limits).
    """

    name: str
    events: list

    def spec(self) -> Mapping[str, Any]:
        """What a policy may know of the robot: ``control_hz``, ``physics_timestep``, ``substeps``, ``max_dpos``,
        ``max_drot``, ``max_opening``, ``wrist_joint_range`` (None without a wrist joint)."""
        ...

    def proprioception(self) -> dict[str, np.ndarray]:
        """The robot's own state now, robosuite's names (see :data:`PROPRIO_KEYS`)."""
        ...

    def step(self, action: Sequence[float]) -> list:
        """One control tick: apply the action and run the physics for one control period; the tick's events."""
        ...

    def planner(self) -> Any:
        """The heading planner the motion driver consults (:class:`~..control.driver.HeadingPlanner`), or None."""
        ...


#: Proprioception keys and their sizes, for a 7-joint arm (a robot without an arm reports empty joint arrays).
#: ``_cmd`` entries are the controller's commanded pose and joints (libfranka's ``O_T_EE_c`` and ``q_d``).
PROPRIO_KEYS = {"robot0_eef_pos": 3, "robot0_eef_quat": 4, "robot0_gripper_qpos": 2, "robot0_joint_pos": 7,
                "robot0_joint_vel": 7, "robot0_eef_force": 3, "robot0_eef_torque": 3, "robot0_eef_pos_cmd": 3,
                "robot0_eef_quat_cmd": 4, "robot0_joint_pos_cmd": 7}


def quat_xyzw(R: np.ndarray) -> np.ndarray:
    """Quaternion (x, y, z, w) of a rotation matrix, robosuite's order."""
    global _mat2quat
    if _mat2quat is None:  # mujoco is imported on first use (sim/ imports it lazily), then kept: twice per tick
        from ..world.scene import import_mujoco

        _mat2quat = import_mujoco().mju_mat2Quat
    q = np.zeros(4)
    _mat2quat(q, np.asarray(R, float).reshape(-1))
    return q[[1, 2, 3, 0]]


_mat2quat = None


class ControlledRobot:
    """What the shipped robots share: a 20 Hz controller (``ctl``) and a physics timestep (``timestep``)."""

    wrist_range: tuple[float, float] | None = None

    @property
    def events(self) -> list:
        """The controller's events so far (joint-limit hits, unreachable goals; none for the hand)."""
        return self.ctl.events

    def spec(self) -> dict[str, Any]:
        c = self.ctl
        return {"control_hz": c.hz, "physics_timestep": self.timestep, "substeps": c.substeps,
                "max_dpos": c.max_dpos, "max_drot": c.max_drot, "max_opening": 2 * c.finger_max,
                "wrist_joint_range": None if self.wrist_range is None else list(self.wrist_range)}

    def step(self, action: Sequence[float]) -> list:
        return self.ctl.step(action)
