"""What the reachability check reports: the poses asked for, how each was met, per task and per batch."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ...model.profile import RobotMount

PICK, PLACE = "pick", "place"
GRASP, PREGRASP = "grasp", "pregrasp"
#: A pose counts as reached within these (m, rad).
POS_TOL = 1e-3
ROT_TOL = 0.01
#: A reached pose keeps every arm joint this far (rad, ~3 deg) inside its datasheet limits: a joint
#: parked on a limit leaves the controller no room to correct, and half the solutions found without
#: it sat exactly on one (mostly joint 6, the wrist, at poses near the base).
MIN_MARGIN = 0.05

@dataclass(frozen=True)
class PoseTarget:
    """A fingertip pose to reach: the hand pointing down at one of ``yaws`` (deg).

    Attributes:
        brick: The brick's name.
        kind: ``pick`` | ``place``.
        stage: ``grasp`` (fingertips at the grip height) | ``pregrasp`` (above the brick's top face).
        pos: Fingertip site position (m).
        yaws: Equivalent closing-axis headings (deg), tried in this order.
    """

    brick: str
    kind: str
    stage: str
    pos: tuple[float, float, float]
    yaws: tuple[float, ...]


@dataclass(frozen=True)
class PoseResult:
    """How well the arm reached one :class:`PoseTarget`.

    Attributes:
        brick, kind, stage, pos: As in the target.
        reached: Within the tolerances, every arm joint at least ``min_margin`` inside its limits.
        yaw: The heading (deg) of the best solution.
        pos_error: Fingertip position error (m) of the best solution.
        rot_error: Rotation error (rad) of the best solution.
        joint_margin: Smallest distance (rad) of an arm joint from a limit, at the best solution.
        qpos: The best solution's arm joint positions (rad).
    """

    brick: str
    kind: str
    stage: str
    pos: tuple[float, float, float]
    reached: bool
    yaw: float
    pos_error: float
    rot_error: float
    joint_margin: float
    qpos: tuple[float, ...] = field(repr=False, default=())

    def to_dict(self) -> dict[str, Any]:
        return {"brick": self.brick, "kind": self.kind, "stage": self.stage,
                "pos": [round(v, 6) for v in self.pos], "reached": self.reached, "yaw": round(self.yaw, 3),
                "pos_error": round(self.pos_error, 7), "rot_error": round(self.rot_error, 7),
                "joint_margin": round(self.joint_margin, 4)}


@dataclass
class ReachReport:
    """The reachability of one task's poses.

    Attributes:
        task: The task's key or path.
        poses: One result per pose, in plan order (pick pre-grasp, pick, place pre-grasp, place).
        note: What was not checked and why (e.g. a target-only file has no pick poses).
        seconds: Wall time of the check.
    """

    task: str
    poses: list[PoseResult] = field(default_factory=list)
    note: str | None = None
    seconds: float = 0.0

    @property
    def reached(self) -> bool:
        return all(p.reached for p in self.poses)

    @property
    def unreached(self) -> list[PoseResult]:
        return [p for p in self.poses if not p.reached]

    def to_dict(self) -> dict[str, Any]:
        return {"task": self.task, "reached": self.reached, "poses_reached": len(self.poses) - len(self.unreached),
                "poses": len(self.poses), "note": self.note, "seconds": round(self.seconds, 3),
                "unreached": [p.to_dict() for p in self.unreached]}


@dataclass
class ReachBatch:
    """Reachability reports of many tasks, with the robot's base.

    Attributes:
        base: The robot mount used.
        reports: One per checked task, with its tier (None when untiered).
        seconds: Wall time, robot composition included.
    """

    base: RobotMount
    reports: list[tuple[int | None, ReachReport]] = field(default_factory=list)
    seconds: float = 0.0

    @property
    def all_reached(self) -> bool:
        return all(r.reached for _, r in self.reports)

    def summary(self) -> list[dict[str, Any]]:
        """Per tier and a ``total`` row: tasks checked, tasks with every pose reached, poses reached / checked."""
        groups: dict[Any, list[ReachReport]] = {}
        for tier, r in self.reports:
            groups.setdefault(tier, []).append(r)
        keys = sorted(k for k in groups if k is not None) + ([None] if None in groups else [])
        rows = [(k, groups[k]) for k in keys] + [("total", [r for _, r in self.reports])]
        return [{"tier": k, "tasks": len(rs), "reached": sum(r.reached for r in rs),
                 "poses": sum(len(r.poses) for r in rs),
                 "poses_reached": sum(len(r.poses) - len(r.unreached) for r in rs),
                 "seconds": round(sum(r.seconds for r in rs), 3)} for k, rs in rows]

    def to_dict(self) -> dict[str, Any]:
        b = self.base
        return {"robot": b.name, "base_pos": list(b.base_pos), "base_yaw": b.base_yaw,
                "pos_tol": POS_TOL, "rot_tol": ROT_TOL, "seconds": round(self.seconds, 3),
                "tasks": [r.to_dict() for _, r in self.reports], "tiers": self.summary()}

    def render_text(self) -> str:
        """One line per task that misses a pose (each missed pose below it), then per-tier counts."""
        b = self.base
        lines = [f"reachability: {b.name} at ({b.base_pos[0]:.3f}, {b.base_pos[1]:.3f}, {b.base_pos[2]:.3f}) m, "
                 f"yaw {b.base_yaw:g} deg; hand down, {POS_TOL * 1000:g} mm / {ROT_TOL:g} rad"]
        for _, r in self.reports:
            if r.note:
                lines.append(f"{r.task}  reach note: {r.note}")
            if r.reached:
                continue
            lines.append(f"{r.task}  unreachable  {len(r.poses) - len(r.unreached)}/{len(r.poses)} poses reached")
            for p in r.unreached:
                lines.append(f"    {p.brick} {p.kind} {p.stage} at ({p.pos[0]:.3f}, {p.pos[1]:.3f}, {p.pos[2]:.3f}): "
                             f"best {p.pos_error * 1000:.1f} mm / {p.rot_error:.3f} rad off, yaw {p.yaw:g}, "
                             f"joint margin {p.joint_margin:.3f} rad")
        lines.append(f"{'tier':>6} {'tasks':>6} {'reached':>8} {'poses':>12} {'seconds':>8}")
        for row in self.summary():
            tier = "-" if row["tier"] is None else str(row["tier"])
            lines.append(f"{tier:>6} {row['tasks']:>6} {row['reached']:>8} "
                         f"{str(row['poses_reached']) + '/' + str(row['poses']):>12} {row['seconds']:>8.1f}")
        return "\n".join(lines)
