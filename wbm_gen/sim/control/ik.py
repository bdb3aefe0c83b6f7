"""The Panda's differential inverse kinematics (mink), for its controller and for the driver's wrist planner."""

from __future__ import annotations

import math
from typing import Any, Sequence

import numpy as np

from ...model.rotation import rotation_angle
from ..robots.kinematics import Robot
from ..world.params import SimParams


class IK:
    """Differential inverse kinematics of the fingertip site on a robot-only model (mink, joint limits as constraints).

    Args:
        robot: Robot-only kinematics.
        c: The ``controller`` parameters (iterations, tolerances, damping, posture cost, limit margin).
    """

    def __init__(self, robot: Robot, c: Any):
        import mink

        self.mink, self.robot, self.c = mink, robot, c
        m = robot.model
        self.q_index = robot.arm_qpos
        self.site = m.site(robot.ee_site).id
        self.config = mink.Configuration(m, robot.home.copy())
        self.task = mink.FrameTask(robot.ee_site, "site", position_cost=1.0, orientation_cost=1.0, gain=1.0)
        # a light pull towards the ready pose settles the 7th (redundant) degree of freedom
        self.posture = mink.PostureTask(m, cost=float(c["posture_cost"]))
        self.posture.set_target(robot.home)
        margin = float(c["limit_margin"])
        limit = mink.ConfigurationLimit(m)
        limit.lower[self.q_index] = robot.limits[:, 0] + margin
        limit.upper[self.q_index] = robot.limits[:, 1] - margin
        self.lo, self.hi = limit.lower[self.q_index].copy(), limit.upper[self.q_index].copy()
        self.limits = [limit]

    def set_arm(self, q_arm: Sequence[float]) -> None:
        """Start the next solve from arm joints ``q_arm`` (the rest of the robot at home)."""
        q = self.robot.home.copy()
        q[self.q_index] = q_arm
        self.config.update(q)

    def solve(self, pos: np.ndarray, rot: np.ndarray) -> tuple[np.ndarray, float, float]:
        """Joint positions for the site pose from the configuration now; returns (arm q, position error, rotation
        error) and leaves the configuration at the solution."""
        mink, cfg, c = self.mink, self.config, self.c
        self.task.set_target(mink.SE3.from_rotation_and_translation(mink.SO3.from_matrix(rot), pos))
        ptol, rtol = float(c["ik_pos_tol"]), float(c["ik_rot_tol"])
        sid = self.site
        perr = rerr = math.inf
        for _ in range(int(c["ik_iterations"]) + 1):
            d = cfg.data
            perr = float(np.linalg.norm(d.site_xpos[sid] - pos))
            rerr = rotation_angle(d.site_xmat[sid].reshape(3, 3), rot)
            if perr < ptol and rerr < rtol:
                break
            try:
                v = mink.solve_ik(cfg, [self.task, self.posture], 1.0, "daqp", damping=float(c["ik_damping"]),
                                  limits=self.limits)
            except mink.NoSolutionFound:
                break
            cfg.integrate_inplace(v, 1.0)
        q = cfg.q[self.q_index].copy()
        # integration may overshoot a bound by rounding: the servos never get a target past the clamp
        return np.clip(q, self.lo, self.hi), perr, rerr

    def reached(self, perr: float, rerr: float) -> bool:
        """Whether a solve's errors are within ``reach_tol`` / ``reach_rot_tol``."""
        return perr <= float(self.c["reach_tol"]) and rerr <= float(self.c["reach_rot_tol"])


class WristPlanner:
    """The Panda's heading planner for the motion driver: how much room joint 7 keeps along a path (its own IK).

    Args:
        robot: Robot-only kinematics at the arm's base.
        params: Simulation parameters (``controller``).
    """

    def __init__(self, robot: Robot, params: SimParams):
        self.ik = IK(robot, params.controller)
        self.q7_range = tuple(float(v) for v in robot.model.joint(robot.arm_joints[-1]).range)

    def wrist_room(self, q_start: np.ndarray, poses: Sequence[tuple[np.ndarray, np.ndarray]]) -> float:
        """Joint 7's least distance (rad) to a limit as the arm follows ``poses`` from joints ``q_start`` (each IK
        from the last); -inf if it misses one (another joint on its limit, say).

        At the end alone is not enough: a move across the table from the plate to a far pick slot met joint 7's
        limit halfway (tier4/task_041: the arm then folded, joint 2 on its limit too).
        """
        self.ik.set_arm(q_start)
        lo, hi = self.q7_range
        room = math.inf
        for pos, rot in poses:
            q, perr, rerr = self.ik.solve(np.asarray(pos, float), np.asarray(rot, float))
            if not self.ik.reached(perr, rerr):
                return -math.inf
            room = min(room, float(q[-1]) - lo, hi - float(q[-1]))
        return room
