"""Reachability of a task's pick and place poses by the Panda, hand pointing down (mink IK within joint limits).

For every plan step the hand must reach, with the fingertip site of :mod:`.kinematics`:

- ``pick``: the brick's initial pose (``initial_blocks``), fingertips ``gripper.grip_depth`` below
  its top face, closing across the brick-local axis the plan's grasp closes on at the target
  (the executor's rule, :mod:`..executor.process`);
- ``place``: the brick's target pose at the same height, closing along the plan's grasp axis;
- each one's pre-grasp, ``executor.pregrasp_z`` above the brick's top face at the same yaw
  (the hand comes straight down from there).

A parallel hand is symmetric under a half turn about its approach axis, and a 2x2 brick under
a quarter turn, so each pose may be taken at any of its equivalent yaws (``pick``: the grasp
yaw plus multiples of the brick's symmetry, at least 180 deg; ``place``: plus 180 deg): these
are different arm configurations (the wrist's range is not symmetric), and any of them builds
the same structure. Each (yaw, seed) pair runs damped differential IK (mink, QP with the joint
limits as constraints) from a deterministic seed list; a pose is reached when the fingertip
site is within ``pos_tol`` and ``rot_tol`` of it with every arm joint ``min_margin`` inside
its datasheet limits.
"""

from __future__ import annotations

import math
import time
from typing import Sequence

import numpy as np

from ...model.errors import TaskError
from ...model.grasp import closing_axis_local, hand_yaw
from ...model.plan import CERTIFIED, Plan
from ...model.profile import WorkspaceProfile, load_profile
from ...model.rotation import rotation_angle
from ...model.task import Brick, Task
from ...scoring.pose import wrap
from ..world.params import SimParams, load_sim_params
from .kinematics import Kinematics, build_robot, hand_down_quat
from ..world.scene import import_mujoco

from .reach_report import (GRASP, MIN_MARGIN, PICK, PLACE, POS_TOL, PREGRASP, ROT_TOL,  # noqa: F401
                           PoseResult, PoseTarget, ReachBatch, ReachReport)

#: IK steps over which an attempt must improve, else it is abandoned.
STALL = 15


class ReachSolver:
    """Differential IK for the fingertip site, hand pointing down, within the joint limits (mink).

    Args:
        robot: The composed robot (default: :func:`.robot.build_robot` at the profile's base).
        pos_tol: Position tolerance (m).
        rot_tol: Rotation tolerance (rad).
        iterations: IK steps per (yaw, seed) attempt.
        min_margin: Distance (rad) every arm joint keeps from its limits.
        n_random: Random seeds (from ``seed``) after the deterministic ones.
        seed: Seed of the random initial guesses (numpy Generator).
    """

    def __init__(self, robot: Kinematics | None = None, pos_tol: float = POS_TOL, rot_tol: float = ROT_TOL,
                 iterations: int = 150, min_margin: float = MIN_MARGIN, n_random: int = 4, seed: int = 0):
        import mink

        self.mink = mink
        self.robot = robot or build_robot()
        self.pos_tol, self.rot_tol, self.iterations, self.min_margin = pos_tol, rot_tol, iterations, min_margin
        m = self.robot.model
        self.config = mink.Configuration(m, self.robot.home.copy())
        self.task = mink.FrameTask(self.robot.ee_site, "site", position_cost=1.0, orientation_cost=1.0, gain=1.0)
        # a light pull towards the ready pose keeps the redundant (7th) degree of freedom away from the limits
        self.posture = mink.PostureTask(m, cost=1e-3)
        self.posture.set_target(self.robot.home)
        self._arm = self.robot.arm_qpos
        limit = mink.ConfigurationLimit(m)
        # the margin applies to the arm only: the fingers (0..40 mm) do not move the fingertip site
        limit.lower[self._arm] += min_margin
        limit.upper[self._arm] -= min_margin
        self.limits = [limit]
        rng = np.random.default_rng(seed)
        lo, hi = self.robot.limits[:, 0], self.robot.limits[:, 1]
        self._random = [lo + (hi - lo) * (0.15 + 0.7 * rng.random(len(lo))) for _ in range(n_random)]
        self._sid = m.site(self.robot.ee_site).id

    def _seeds(self, pos: np.ndarray, previous: np.ndarray | None) -> list[np.ndarray]:
        """Initial arm configurations: the last solution, the ready pose turned to face the target, random ones."""
        home = self.robot.home[self._arm]
        b = self.robot.base
        # heading of the target seen from the base, in the base frame: joint 1 turns the whole arm
        bearing = math.atan2(pos[1] - b.base_pos[1], pos[0] - b.base_pos[0]) - math.radians(b.base_yaw)
        bearing = (bearing + math.pi) % (2 * math.pi) - math.pi
        facing = home.copy()
        facing[0] = float(np.clip(bearing, *self.robot.limits[0]))
        seeds = [] if previous is None else [previous]
        return seeds + [facing, home] + self._random

    def solve(self, pos: Sequence[float], yaw: float, start: np.ndarray | None = None) -> tuple[np.ndarray, float, float]:
        """IK from ``start`` (arm joints) towards the site pose; returns (arm q, position error m, rotation error rad)."""
        mink, cfg = self.mink, self.config
        q = self.robot.home.copy()
        if start is not None:
            q[self._arm] = start
        cfg.update(q)
        quat = hand_down_quat(yaw)
        target = mink.SE3.from_rotation_and_translation(mink.SO3(quat), np.asarray(pos, float))
        self.task.set_target(target)
        Rt = np.zeros(9)
        import_mujoco().mju_quat2Mat(Rt, quat)
        Rt = Rt.reshape(3, 3)
        dt = 1.0
        perr = rerr = math.inf
        history: list[float] = []
        for k in range(self.iterations):
            d = cfg.data
            perr = float(np.linalg.norm(d.site_xpos[self._sid] - np.asarray(pos)))
            rerr = rotation_angle(d.site_xmat[self._sid].reshape(3, 3), Rt)
            if perr < self.pos_tol / 4 and rerr < self.rot_tol / 4:
                break
            # a step that gained under 1 % of the error in the last STALL steps is at a limit or a local
            # minimum: further steps only cost time (the next seed or yaw is the remedy)
            history.append(perr / self.pos_tol + rerr / self.rot_tol)
            if k >= STALL and history[-1] > 0.99 * history[-1 - STALL]:
                break
            try:
                v = mink.solve_ik(cfg, [self.task, self.posture], dt, "daqp", damping=1e-3, limits=self.limits)
            except mink.NoSolutionFound:
                break
            cfg.integrate_inplace(v, dt)
        d = cfg.data
        perr = float(np.linalg.norm(d.site_xpos[self._sid] - np.asarray(pos)))
        rerr = rotation_angle(d.site_xmat[self._sid].reshape(3, 3), Rt)
        return cfg.q[self._arm].copy(), perr, rerr

    def reach(self, target: PoseTarget, previous: np.ndarray | None = None) -> PoseResult:
        """The first (yaw, seed) solution within tolerance, else the one closest to the pose."""
        best: tuple[float, PoseResult] | None = None
        pos = np.asarray(target.pos, float)
        for yaw in target.yaws:
            for seed in self._seeds(pos, previous):
                q, perr, rerr = self.solve(pos, yaw, seed)
                full = self.robot.home.copy()
                full[self._arm] = q
                margin = self.robot.joint_margin(full)
                ok = perr <= self.pos_tol and rerr <= self.rot_tol and margin >= self.min_margin - 1e-6
                res = PoseResult(target.brick, target.kind, target.stage, target.pos, ok, yaw, perr, rerr, margin,
                                 tuple(float(v) for v in q))
                if ok:
                    return res
                score = perr / self.pos_tol + rerr / self.rot_tol
                if best is None or score < best[0]:
                    best = (score, res)
        assert best is not None
        return best[1]

    def reach_pair(self, grasp: PoseTarget, pregrasp: PoseTarget,
                   previous: np.ndarray | None = None) -> tuple[PoseResult, PoseResult]:
        """A grasp and its pre-grasp at one common yaw (the hand descends without turning).

        Tries each of the grasp's yaws until both poses are reached at it; else returns the best grasp found
        and the pre-grasp at that grasp's yaw.
        """
        first: tuple[PoseResult, PoseResult] | None = None
        for yaw in grasp.yaws:
            g = self.reach(PoseTarget(grasp.brick, grasp.kind, grasp.stage, grasp.pos, (yaw,)), previous)
            p = self.reach(PoseTarget(pregrasp.brick, pregrasp.kind, pregrasp.stage, pregrasp.pos, (yaw,)),
                           np.asarray(g.qpos) if g.reached else previous)
            if g.reached and p.reached:
                return g, p
            if first is None or (g.reached and not first[0].reached) or \
                    (g.reached == first[0].reached and g.pos_error < first[0].pos_error):
                first = (g, p)
        assert first is not None
        return first


def _yaws(base: float, period: float) -> tuple[float, ...]:
    """``base`` and its equivalents every ``period`` degrees, each in [-180, 180) (one rotation either way)."""
    n = int(round(360.0 / period))
    return tuple(wrap(base + k * period, 360.0) for k in range(n))


def task_targets(task: Task, plan: Plan, profile: WorkspaceProfile | None = None,
                 params: SimParams | None = None) -> list[tuple[PoseTarget, PoseTarget]]:
    """The (grasp, pre-grasp) pose pairs of a certified plan, pick then place per step, in plan order.

    Pick pairs need the task's ``initial_blocks``; without them only place pairs are returned.

    Raises:
        TaskError: a step names a brick the initial layout lacks.
    """
    prof = profile or load_profile()
    prm = params or load_sim_params()
    H = prof.layer_height
    grip_z = H - prof.gripper.grip_depth
    pre_z = H + float(prm.executor["pregrasp_z"])
    initial = {b.name: b for b in task.initial_blocks} if task.initial_blocks is not None else None
    out: list[tuple[PoseTarget, PoseTarget]] = []
    for step in plan.steps:
        sym = 90.0 if prof.brick_types[step.type].studs[0] == prof.brick_types[step.type].studs[1] else 180.0
        axis_yaw = hand_yaw(step.grasp.axis)
        # the brick-local axis the fingers close on at the target (the executor's rule)
        local_x = closing_axis_local(step.grasp.axis, step.rotation[2]) == "x"
        if initial is not None:
            b: Brick | None = initial.get(step.name)
            if b is None:
                raise TaskError(f"plan step {step.step} picks {step.name!r}, which is not in initial_blocks",
                                file=task.path, path="$.initial_blocks")
            yaw = b.rotation[2] + (0.0 if local_x else 90.0)
            yaws = _yaws(yaw, sym)
            x, y, z = b.pos
            out.append((PoseTarget(step.name, PICK, GRASP, (x, y, z + grip_z), yaws),
                        PoseTarget(step.name, PICK, PREGRASP, (x, y, z + pre_z), yaws)))
        x, y, z = step.pos
        yaws = _yaws(axis_yaw, 180.0)
        out.append((PoseTarget(step.name, PLACE, GRASP, (x, y, z + grip_z), yaws),
                    PoseTarget(step.name, PLACE, PREGRASP, (x, y, z + pre_z), yaws)))
    return out


def check_reach(task: Task, plan: Plan, solver: ReachSolver | None = None, profile: WorkspaceProfile | None = None,
                params: SimParams | None = None, key: str | None = None) -> ReachReport:
    """Check that the Panda reaches every pick and place pose of a certified plan, and each one's pre-grasp.

    Args:
        task: The task; its ``initial_blocks`` give the pick poses (a target-only task: places only, noted).
        plan: A certified plan of the task.
        solver: The IK solver (default: a :class:`ReachSolver` at the profile's base).
        profile: Workspace profile (grid, gripper, robot base).
        params: Simulation parameters (``executor.pregrasp_z``).
        key: Name of the task in the report (default: its path).

    Raises:
        TaskError: the plan is not certified, or names a brick the task lacks.
    """
    t0 = time.perf_counter()
    if plan.status != CERTIFIED:
        raise TaskError(f"reachability needs a certified plan; this one is {plan.status}", file=task.path)
    prof = profile or load_profile()
    solver = solver or ReachSolver(build_robot(prof))
    report = ReachReport(key or str(task.path))
    if task.initial_blocks is None:
        report.note = "no initial_blocks (a target-only file): pick poses not checked"
    previous = None
    for grasp, pre in task_targets(task, plan, prof, params):
        g, p = solver.reach_pair(grasp, pre, previous)
        report.poses += [p, g]
        if g.reached:
            previous = np.asarray(g.qpos)
    report.seconds = time.perf_counter() - t0
    return report


def check_reach_batch(items: Sequence[tuple[str, int | None, Task, Plan]],
                      profile: WorkspaceProfile | None = None) -> ReachBatch:
    """Check many (key, tier, task, plan) items with one robot; uncertified plans are skipped.

    Raises:
        SimError: the robot model cannot be built. ProfileError: the profile has no robot base.
    """
    t0 = time.perf_counter()
    prof = profile or load_profile()
    solver = ReachSolver(build_robot(prof))
    batch = ReachBatch(solver.robot.base)
    for key, tier, task, plan in items:
        if plan.status == CERTIFIED:
            batch.reports.append((tier, check_reach(task, plan, solver, prof, key=key)))
    batch.seconds = time.perf_counter() - t0
    return batch
