"""Differential inverse kinematics of the Panda's fingertip site: mink's QP, stepped without mink's per-call overhead.

:class:`IK` solves the joint positions of a fingertip pose on a robot-only model: a frame task on the fingertip
site, a light posture task (it settles the redundant 7th joint) and the joint limits as constraints, one
``mink.solve_ik`` step after another until the pose is within tolerance. The arm's 20 Hz controller solves once
per action, up to 21 steps each (a random action is often out of reach), so the step is the env's largest cost.

:class:`QPStep` is that step with exactly mink's arithmetic (the same native Lie-group operations, the same numpy
expressions in the same order, the same DAQP call as qpsolvers makes), without mink's per-call overhead: the
constant parts (the posture task's weighted Jacobian, the limit's constraint matrix, the solver's sense and
lower-bound arrays) are built once, and what cannot change a bit is skipped: mink's limit check before each step
(it only logs), qpsolvers' problem object and dispatch, and the products and sums by the IK's unit gains and
costs and zero Levenberg-Marquardt terms (a product by 1.0, a sum with 0.0 and a negation are exact). A step takes
about a third of ``mink.solve_ik``'s time, and ``tests/sim/test_controller.py`` checks it against ``mink.solve_ik``
to the last bit. Where mink would compute differently (no native Lie operations, a free joint in the posture
task, ball-joint limits, gains or costs other than the IK's), :meth:`QPStep.make` returns None and the solver
calls ``mink.solve_ik`` itself.
"""

from __future__ import annotations

import math
from ctypes import c_int
from typing import Any, Sequence

import numpy as np

from ...model.rotation import rotation_angle
from ..robots.kinematics import Kinematics
from ..world.params import SimParams

#: What qpsolvers passes DAQP as the lower bound of a one-sided inequality.
_NO_LOWER_BOUND = -1e30


class QPStep:
    """One ``mink.solve_ik(configuration, [frame, posture], 1.0, "daqp", damping=..., limits=[limit])`` (see the
    module docstring); calling it returns the velocity, or raises ``mink.NoSolutionFound`` as mink does.

    Made by :meth:`make`, which checks that the problem is one this step computes exactly as mink does; the tasks'
    costs and gains and the limit's gain are taken as they are then (the IK never changes them).
    """

    def __init__(self, configuration: Any, frame: Any, posture: Any, limit: Any, damping: float):
        import daqp
        import mujoco
        from mink.configuration import _native

        self._solve, self._native, self._mj = daqp.solve, _native, mujoco
        self.configuration, self.frame, self.posture, self.limit = configuration, frame, posture, limit
        self.damping = float(damping)
        m = configuration.model
        self.nv = int(m.nv)
        self._site = configuration._resolve_frame_id(frame.frame_name, "site")
        # the parts mink rebuilds every step from constants: the posture task's Jacobian is the identity
        # (weighted by its cost), the limit's constraints are +-(its projection)
        self._posture_jac = posture.cost[:, None] * np.eye(self.nv)
        # mink weights the posture error by cost * (-gain * e); with gain 1 that is (-cost) * e, to the bit
        self._posture_weight = -posture.cost
        self._G = np.vstack([limit.projection_matrix, -limit.projection_matrix])
        rows = self._G.shape[0]
        self._lower, self._sense = np.full(rows, _NO_LOWER_BOUND), np.zeros(rows, dtype=c_int)

    @classmethod
    def make(cls, configuration: Any, frame: Any, posture: Any, limit: Any, damping: float) -> "QPStep | None":
        """The step for these tasks, or None where it would not be mink's arithmetic exactly."""
        import mink
        from mink.configuration import _native

        if (_native is None or not isinstance(frame, mink.FrameTask) or frame.frame_type != "site"
                or not isinstance(posture, mink.PostureTask) or posture._v_ids is not None
                or not isinstance(limit, mink.ConfigurationLimit) or limit.projection_matrix is None
                or len(limit._ball_qposadr) or configuration.model.neq):
            return None
        nv = configuration.model.nv
        # the unit gains and costs and zero Levenberg-Marquardt terms whose products and sums the step skips
        if not (frame.gain == 1.0 and np.all(frame.cost == 1.0) and frame.lm_damping == 0.0 and posture.gain == 1.0
                and posture.lm_damping == 0.0 and np.array_equal(limit.indices, np.arange(nv))):
            return None
        return cls(configuration, frame, posture, limit, damping)

    def __call__(self) -> np.ndarray:
        """The step's velocity (``mink.solve_ik``'s, with dt 1)."""
        import mink

        nat, mj, nv = self._native, self._mj, self.nv
        cfg, lim = self.configuration, self.limit
        m, d, sid = cfg.model, cfg.data, self._site
        # frame task (FrameTask._error_and_jacobian; its weighting by cost 1 and gain 1 is a negation)
        xmat = d.site_xmat[sid]
        frame = nat.xmat_xpos_to_wxyz_xyz(xmat, d.site_xpos[sid])
        jac = np.empty((6, nv))
        mj.mj_jacSite(m, d, jac[:3], jac[3:], sid)
        jac = nat.se3_rotation_adjoint_from_xmat(xmat) @ jac
        target = self.frame.transform_target_to_world.wxyz_xyz
        e1 = -nat.se3_rminus(target, frame)
        w1 = -nat.se3_jlog(nat.se3_inverse_multiply(target, frame)) @ jac
        # posture task (PostureTask.compute_error; its Jacobian is constant)
        q = d.qpos.copy()
        e2 = np.empty(nv)
        mj.mj_differentiatePos(m, e2, 1.0, self.posture.target_q, q)
        e2 = self._posture_weight * e2
        # the objective (solve_ik._compute_qp_objective; both tasks' Levenberg-Marquardt terms are 0)
        W = np.concatenate([w1, self._posture_jac])  # np.vstack of two 2-D arrays
        H = W.T @ W
        c = -(np.concatenate([e1, e2]) @ W)
        H.ravel()[:: nv + 1] += self.damping  # H.flat[::nv + 1] += damping + 0.0
        # the limits (ConfigurationLimit.compute_qp_inequalities; every dof is limited, so no index is needed)
        up, down = np.empty(nv), np.empty(nv)
        mj.mj_differentiatePos(m, up, 1.0, q, lim.upper)
        mj.mj_differentiatePos(m, down, 1.0, lim.lower, q)
        h = np.concatenate([lim.gain * up, lim.gain * down])  # np.hstack of 1-D arrays
        # qpsolvers' DAQP call for inequalities only (fresh bound and sense arrays each call, as qpsolvers makes them:
        # DAQP may write its active set into the sense array)
        x, _, exitflag, _ = self._solve(H, c, self._G, h, self._lower.copy(), self._sense.copy(), primal_start=None)
        if exitflag <= 0:
            raise mink.NoSolutionFound("daqp")
        return x  # mink's x / dt with dt 1


class IK:
    """Differential inverse kinematics of the fingertip site on a robot-only model (mink, joint limits as constraints).

    Args:
        robot: Robot-only kinematics.
        c: The ``controller`` parameters (iterations, tolerances, damping, posture cost, limit margin).
    """

    def __init__(self, robot: Kinematics, c: Any):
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
        self.damping = float(c["ik_damping"])
        self.iterations = int(c["ik_iterations"])
        self.pos_tol, self.rot_tol = float(c["ik_pos_tol"]), float(c["ik_rot_tol"])
        self._step = QPStep.make(self.config, self.task, self.posture, limit, self.damping)

    def set_arm(self, q_arm: Sequence[float]) -> None:
        """Start the next solve from arm joints ``q_arm`` (the rest of the robot at home)."""
        q = self.robot.home.copy()
        q[self.q_index] = q_arm
        self.config.update(q)

    def qp_step(self) -> np.ndarray:
        """One IK step's velocity from the configuration now (``mink.solve_ik``'s).

        Raises:
            mink.NoSolutionFound: the QP has no solution.
        """
        if self._step is not None:
            return self._step()
        return self.mink.solve_ik(self.config, [self.task, self.posture], 1.0, "daqp", damping=self.damping,
                                  limits=self.limits)

    def solve(self, pos: np.ndarray, rot: np.ndarray) -> tuple[np.ndarray, float, float]:
        """Joint positions for the site pose from the configuration now; returns (arm q, position error, rotation
        error) and leaves the configuration at the solution."""
        mink, cfg = self.mink, self.config
        self.task.set_target(mink.SE3.from_rotation_and_translation(mink.SO3.from_matrix(rot), pos))
        ptol, rtol = self.pos_tol, self.rot_tol
        sid = self.site
        d = cfg.data
        perr = rerr = math.inf
        for _ in range(self.iterations + 1):
            off = d.site_xpos[sid] - pos
            perr = math.sqrt(off.dot(off))  # np.linalg.norm of a vector, as it computes it
            rerr = rotation_angle(d.site_xmat[sid].reshape(3, 3), rot)
            if perr < ptol and rerr < rtol:
                break
            try:
                v = self.qp_step()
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

    def __init__(self, robot: Kinematics, params: SimParams):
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
