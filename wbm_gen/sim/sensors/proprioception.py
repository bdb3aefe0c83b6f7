"""Proprioception: the robot's own state as its driver knows it, from robosuite-named observations."""

from __future__ import annotations

import math
from typing import Mapping, Sequence

import numpy as np

Obs = Mapping[str, np.ndarray]


def quat_xyzw_to_mat(q: Sequence[float]) -> np.ndarray:
    """Rotation matrix of a quaternion (x, y, z, w), robosuite's order."""
    x, y, z, w = (float(v) for v in q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def hand_down(yaw_deg: float) -> np.ndarray:
    """Rotation of the fingertip frame pointing down, closing along ``yaw_deg``: Rz(yaw) Rx(pi)."""
    c, s = math.cos(math.radians(yaw_deg)), math.sin(math.radians(yaw_deg))
    return np.array([[c, s, 0.0], [s, -c, 0.0], [0.0, 0.0, -1.0]])


class RobotState:
    """The robot as the executor knows it: proprioception at the last tick, and the driver's own goal.

    Attributes:
        time: The robot's clock (s): control ticks so far times the period.
        dt: Control period (s).
        hand_pos: Measured fingertip position (m).
        hand_rot: Measured fingertip rotation matrix.
        cmd_pos, cmd_rot: The controller's commanded fingertip pose.
        joints_cmd: The controller's commanded arm joints (rad; empty for a robot without joints).
        opening: Finger-to-finger distance (m) from the finger joints.
        force, torque: Wrist force (N) and torque (N m), sensor frame (z up with the hand down).
        target: The hand's goal (m): where the current or last move or set-target goes.
        max_opening: Largest finger opening (m).
    """

    def __init__(self, dt: float, max_opening: float):
        self.time = 0.0
        self.dt = float(dt)
        self.max_opening = float(max_opening)
        self.hand_pos = np.zeros(3)
        self.hand_rot = np.eye(3)
        self.cmd_pos = np.zeros(3)
        self.cmd_rot = np.eye(3)
        self.joints_cmd = np.zeros(0)
        self.opening = 0.0
        self.force = np.zeros(3)
        self.torque = np.zeros(3)
        self.target = np.zeros(3)

    def update(self, obs: Obs) -> None:
        """Take a tick's proprioception (robosuite names, plus ``robot0_eef_pos_cmd`` / ``_quat_cmd`` /
        ``robot0_joint_pos_cmd``)."""
        self.hand_pos = np.array(obs["robot0_eef_pos"], float)
        self.hand_rot = quat_xyzw_to_mat(obs["robot0_eef_quat"])
        self.cmd_pos = np.array(obs["robot0_eef_pos_cmd"], float)
        self.cmd_rot = quat_xyzw_to_mat(obs["robot0_eef_quat_cmd"])
        self.joints_cmd = np.array(obs.get("robot0_joint_pos_cmd", ()), float)
        self.opening = float(np.sum(obs["robot0_gripper_qpos"]))
        self.force = np.array(obs["robot0_eef_force"], float)
        self.torque = np.array(obs["robot0_eef_torque"], float)

    @property
    def hand_yaw(self) -> float:
        """Measured heading of the closing axis (deg)."""
        R = self.hand_rot
        return math.degrees(math.atan2(R[1, 0], R[0, 0]))

    def wrench(self) -> tuple[np.ndarray, np.ndarray]:
        """Wrist force (N) and torque (N m)."""
        return self.force.copy(), self.torque.copy()

    def push_since(self, tare: float) -> float:
        """Upward push on the hand (N) since the wrist's z force read ``tare`` (before contact): a push from below
        lowers the reading."""
        return tare - float(self.force[2])
