"""The arm's Cartesian limits on a planned tick: how fast the fingertips' set point moves, speeds up and jerks.

A motion inside every joint's limits can still move the hand past the Franka's Cartesian ones (1.7 m/s,
13 m/s^2, 6,500 m/s^3; 2.5 rad/s, 25 rad/s^2, 12,500 rad/s^3: several joints add up). :class:`CartesianRates`
takes a tick's planned joint set points, the fingertips' pose at each by forward kinematics, and their finite
differences physics step by physics step (:func:`rates`, continued from the ticks before), and says by
how much the worst of them exceeds ``limit_fraction`` of its limit; the trajectory generator plans again slower
until none does. The run's limits report (:mod:`..run.limits`) measures the set points the arm was given with the same rates.
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from ..world.common import import_mujoco
from ..world.params import ArmParams


def rates(p: np.ndarray, R: np.ndarray, dt: float, skip: int = 0) -> np.ndarray:
    """Per-step |v|, |a|, |j| of the translation, then of the rotation, of poses ``dt`` s apart.

    Args:
        p: (n, 3) positions. R: (n, 3, 3) rotation matrices, in time order.
        dt: The time between two poses (s).
        skip: The first ``skip`` poses are history: rates are given for the poses after them only.

    Returns:
        (n - skip, 6): row k is the rates ending at pose ``skip + k`` (0 where fewer earlier poses than the rate
        needs). The turn between two poses is the rotation vector of ``R_k R_{k-1}^T`` (world frame), from its skew
        part: exact to the third order in the step's angle (a 2 ms step at the Franka's 2.5 rad/s turns 5 mrad).
    """
    n = len(p)
    out = np.zeros((n, 6))
    if n >= 2:
        M = np.einsum("kij,klj->kil", R[1:], R[:-1])
        series = ((p[1:] - p[:-1]) / dt,
                  np.stack([M[:, 2, 1] - M[:, 1, 2], M[:, 0, 2] - M[:, 2, 0], M[:, 1, 0] - M[:, 0, 1]], 1) / (2 * dt))
        for col, v in zip((0, 3), series):
            out[1:, col] = np.linalg.norm(v, axis=1)
            a = (v[1:] - v[:-1]) / dt
            out[2:, col + 1] = np.linalg.norm(a, axis=1)
            out[3:, col + 2] = np.linalg.norm((a[1:] - a[:-1]) / dt, axis=1)
    return out[skip:]


class CartesianRates:
    """The fingertip set point's Cartesian rates over planned ticks (module docstring).

    Args:
        robot: The robot-only kinematics (:class:`~..robots.kinematics.Kinematics`).
        arm: The ``arm`` parameters.
        timestep: The physics step (s) between set points.
    """

    def __init__(self, robot: Any, arm: ArmParams, timestep: float):
        self.mj = import_mujoco()
        self.robot = robot
        f = float(arm.limit_fraction)
        self.limits = f * np.array(list(arm.max_translation) + list(arm.max_rotation), float)
        self._data = self.mj.MjData(robot.model)
        self._qpos = robot.arm_qpos
        self._site = robot.model.site(robot.ee_site).id
        self.dt = float(timestep)
        self._p, self._R = np.zeros((0, 3)), np.zeros((0, 3, 3))
        self._trial: tuple[np.ndarray, np.ndarray] | None = None

    def reset(self, q: Sequence[float]) -> None:
        """Start again at rest at joints ``q`` (no earlier samples)."""
        p, R = self.pose(q)
        self._p, self._R = p[None], R[None]
        self._trial = None

    def pose(self, q: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
        """Fingertip position and rotation matrix at arm joints ``q``."""
        d = self._data
        d.qpos[self._qpos] = q
        self.mj.mj_kinematics(self.robot.model, d)
        return d.site_xpos[self._site].copy(), d.site_xmat[self._site].reshape(3, 3).copy()

    def ratio(self, setpoints: Sequence[Any], tick: int | None = None) -> float:
        """The largest of a plan's Cartesian rates over ``limit_fraction`` of its limit (<= 1: within).

        Args:
            setpoints: The plan's set points, one per physics step from the tick's start.
            tick: How many of them the tick runs (the rest is the plan's look ahead); default all.
        """
        poses = [self.pose(sp.q) for sp in setpoints]
        p = np.concatenate([self._p, np.array([x[0] for x in poses])])
        R = np.concatenate([self._R, np.array([x[1] for x in poses])])
        end = len(self._p) + (len(poses) if tick is None else min(tick, len(poses)))
        self._trial = (p[:end][-3:], R[:end][-3:])
        peak = rates(p, R, self.dt, len(self._p)).max(axis=0)
        return float(np.max(peak / self.limits))

    def commit(self) -> None:
        """The last checked tick is the one the arm runs: its last three poses are the next tick's history."""
        if self._trial is not None:
            (self._p, self._R), self._trial = self._trial, None
