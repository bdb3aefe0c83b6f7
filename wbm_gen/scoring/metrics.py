"""The paper's task-level metrics (its Table 1) for one final state against its ground truth.

Definitions (tolerances from :class:`ScoringTolerances`):

- A target brick is *at its target pose* when its matched observation is within
  ``planar`` of the target centre, within ``yaw`` modulo the brick's symmetry,
  seated (bottom face within ``seat_z`` of the target z and tilt within
  ``tilt``) and its centre lies on the assembly plate.
- *Assembly success*: every target brick is at its target pose and in the main
  structure (:mod:`wbm_gen.scoring.structure`), no unmatched (extra) brick is
  attached to the main structure (the product is exactly the target), and the
  robot does not touch the product (``robot_contact`` not true; unreported
  means no contact).
- *Execution accuracy*: fraction of target connections realised: every edge
  (u, v) of the assembly graph, compared as the relative pose of the matched
  observations (v's planar offset in u's frame within ``planar``, press-in depth
  dz within ``seat_z``, relative yaw within ``yaw`` modulo v's symmetry, both
  bricks level), plus each layer-0 brick's connection to the plate (that brick at
  its target pose). A missing brick fails all its connections.
- *Stability violation rate*: observed bricks whose centre lies on the assembly
  plate (any height) and that are not in the main structure, over all observed
  bricks on the plate (0 when there are none).
- *Planning / wall time*: passed through from ``timing``.
- *Perception*: perceived initial bricks matched to the ground truth's
  ``initial_blocks`` (Hungarian within type and colour, planar distance, at most
  ``perception_match`` apart): matches, misses, false positives, mean errors.
"""

from __future__ import annotations

import math
from typing import Sequence

from ..model.final_state import SCORED, FinalState, FinalStateError, PerceptionScore, TaskScore
from ..model.graph import assembly_graph, relative_pose
from ..model.profile import WorkspaceProfile
from ..model.task import Brick, Task
from .match import match_bricks
from .pose import Observed, planar_distance, yaw_residual
from .structure import engagement_graph, in_rect, main_structure, on_plate
from .tolerances import ScoringTolerances, load_tolerances

#: Added to the cost of a pair that fails the pose test, so the matching first
#: maximises the number of bricks at their target pose and only then minimises error.
_FAIL_COST = 1000.0
#: Cap of the continuous part of a cost (m-equivalent), keeping it below _FAIL_COST / bricks.
_COST_CAP = 10.0
#: Weight (m per radian) of yaw and tilt in the continuous cost: 5 deg ~ 0.9 mm, a tie-breaker only.
_ANGLE_WEIGHT = 0.01


def check_vocabulary(final: FinalState, profile: WorkspaceProfile) -> None:
    """Refuse bricks whose type or colour the profile's catalog does not know.

    Raises:
        FinalStateError: naming the file and the field (``$.blocks[i].type``).
    """
    for section, bricks in (("blocks", final.blocks), ("perceived_initial", final.perceived_initial or ())):
        for i, b in enumerate(bricks):
            for key, value, known in (("type", b.type, tuple(profile.brick_types)), ("color", b.color, profile.colors)):
                if value not in known:
                    raise FinalStateError(f"unknown {key} {value!r}", file=final.path,
                                          path=f"$.{section}[{i}].{key}", hint=f"one of {list(known)}")


def _canonical(bricks: Sequence[Brick]) -> list[Brick]:
    # scoring must not depend on names or list order: sort by everything but the name
    return sorted(bricks, key=lambda b: (b.type, b.color, tuple(round(float(c), 9) for c in b.pos),
                                         tuple(round(float(c), 9) for c in b.rotation)))


class _Pose:
    """Errors of one observation against one target brick."""

    __slots__ = ("planar", "dz", "yaw", "tilt", "in_area", "ok")

    def __init__(self, t: Brick, o: Observed, profile: WorkspaceProfile, tol: ScoringTolerances):
        self.planar = planar_distance(o.pos, t.pos)
        self.dz = o.pos[2] - t.pos[2]
        self.yaw = abs(yaw_residual(o.yaw, t.yaw, o.sym))
        self.tilt = o.tilt
        self.in_area = in_rect(o.pos, profile.assembly_plate)
        self.ok = (self.planar <= tol.planar and abs(self.dz) <= tol.seat_z and self.yaw <= tol.yaw
                   and self.tilt <= tol.tilt and self.in_area)

    def cost(self) -> float:
        cont = math.hypot(self.planar, self.dz) + _ANGLE_WEIGHT * math.radians(self.yaw + self.tilt)
        return (0.0 if self.ok else _FAIL_COST) + min(cont, _COST_CAP)

    def reason(self, tol: ScoringTolerances) -> str:
        parts = []
        if not self.in_area:
            parts.append("not in the assembly area")
        if self.planar > tol.planar:
            parts.append(f"{self.planar * 1000:.1f} mm off its target centre (limit {tol.planar * 1000:g} mm)")
        if abs(self.dz) > tol.seat_z:
            parts.append(f"not seated: {self.dz * 1000:+.1f} mm from its target height (limit {tol.seat_z * 1000:g} mm)")
        if self.yaw > tol.yaw:
            parts.append(f"yaw off by {self.yaw:.1f} deg (limit {tol.yaw:g})")
        if self.tilt > tol.tilt:
            parts.append(f"tilted {self.tilt:.1f} deg (limit {tol.tilt:g})")
        return "; ".join(parts)


def _connection_ok(tu: Brick, tv: Brick, ou: Observed, ov: Observed, target_pose,
                   tol: ScoringTolerances) -> bool:
    if ou.tilt > tol.tilt or ov.tilt > tol.tilt:
        return False
    # express v in the frame of the symmetric copy of u closest to u's target yaw, so that a
    # square brick turned by 90 deg (indistinguishable) does not rotate its neighbours' offsets
    yu = tu.yaw + yaw_residual(ou.yaw, tu.yaw, ou.sym)
    yv = tv.yaw + yaw_residual(ov.yaw, tv.yaw, ov.sym)
    real = relative_pose(ou.pos, yu, ov.pos, yv)
    return (math.hypot(real.dx - target_pose.dx, real.dy - target_pose.dy) <= tol.planar
            and abs(real.dz - target_pose.dz) <= tol.seat_z
            and abs(yaw_residual(real.yaw, target_pose.yaw, ov.sym)) <= tol.yaw)


def score_perception(truth: Sequence[Brick], perceived: Sequence[Brick], profile: WorkspaceProfile,
                     tol: ScoringTolerances) -> PerceptionScore:
    """Match perceived to true initial bricks and measure the errors (see the module docstring)."""
    obs = [Observed.of(b, profile) for b in _canonical(perceived)]
    truth = list(truth)
    dist = lambda i, j: planar_distance(obs[j].pos, truth[i].pos)  # noqa: E731
    pairs = {i: j for i, j in match_bricks(truth, [o.brick for o in obs], dist).items()
             if dist(i, j) <= tol.perception_match}
    pos_err = [dist(i, j) for i, j in pairs.items()]
    yaw_err = [abs(yaw_residual(obs[j].yaw, truth[i].yaw, obs[j].sym)) for i, j in pairs.items()]
    n = len(pairs)
    return PerceptionScore(matched=n, missed=len(truth) - n, false_positives=len(obs) - n,
                           position_error_m=sum(pos_err) / n if n else None,
                           yaw_error_deg=sum(yaw_err) / n if n else None)


def score_task(ground_truth: Task, final: FinalState, profile: WorkspaceProfile,
               tolerances: ScoringTolerances | None = None, *, task: str | None = None,
               tier: int | None = None) -> TaskScore:
    """Score one final state against its ground truth with the paper's metrics.

    Args:
        ground_truth: The task (``blocks`` is the target; ``initial_blocks`` is used for perception).
        final: What the system built.
        profile: Workspace profile (stud grid, plates, catalog).
        tolerances: Scoring tolerances; None for the shipped defaults.
        task: Task key for the report (default: ``final.task``).
        tier: Tier number for the report.

    Raises:
        FinalStateError: a brick's type or colour is not in the profile's catalog.
    """
    tol = tolerances or load_tolerances()
    check_vocabulary(final, profile)
    targets = list(ground_truth.blocks)
    obs = [Observed.of(b, profile) for b in _canonical(final.blocks)]
    poses: dict[tuple[int, int], _Pose] = {}

    def pose(i: int, j: int) -> _Pose:
        if (i, j) not in poses:
            poses[(i, j)] = _Pose(targets[i], obs[j], profile, tol)
        return poses[(i, j)]

    match = match_bricks(targets, [o.brick for o in obs], lambda i, j: pose(i, j).cost())
    matched_obs = {j: i for i, j in match.items()}
    n_obs = len(obs)
    g = engagement_graph(obs, profile, tol)
    in_area = [in_rect(o.pos, profile.assembly_plate) for o in obs]
    pose_ok = [j in matched_obs and pose(matched_obs[j], j).ok for j in range(n_obs)]
    main = main_structure(g, in_area, pose_ok, [j in matched_obs for j in range(n_obs)],
                          [on_plate(o, profile, tol) for o in obs])

    failures: list[str] = []
    bricks_ok = 0
    for i, t in enumerate(targets):
        j = match.get(i)
        if j is None:
            failures.append(f"{t.name}: missing (no unmatched observed {t.type} {t.color})")
            continue
        p = pose(i, j)
        if p.ok:
            bricks_ok += 1
        else:
            failures.append(f"{t.name}: {p.reason(tol)}")
        if j not in main:
            failures.append(f"{t.name}: not attached to the main structure")
    extras_attached = sorted(obs[j].brick.name for j in main if j not in matched_obs)
    for name in extras_attached:
        failures.append(f"extra brick {name} is attached to the product")
    if final.robot_contact:
        failures.append("the robot still touches the product")

    graph = assembly_graph(ground_truth, profile)
    index = {b.name: k for k, b in enumerate(targets)}
    total = ok = 0
    for u, v, data in graph.edges(data=True):
        total += 1
        iu, iv = index[u], index[v]
        if iu in match and iv in match and _connection_ok(targets[iu], targets[iv], obs[match[iu]],
                                                          obs[match[iv]], data["pose"], tol):
            ok += 1
        else:
            failures.append(f"connection {u} -> {v}: relative pose not realised")
    for name, data in graph.nodes(data=True):
        if data["layer"] == 0:
            total += 1
            i = index[name]
            if i in match and pose(i, match[i]).ok:
                ok += 1
            else:
                failures.append(f"connection plate -> {name}: not at its target pose on the plate")
    accuracy = ok / total if total else 1.0

    area = [j for j in range(n_obs) if in_area[j]]
    detached = [j for j in area if j not in main]
    for j in detached:
        if j not in matched_obs:
            failures.append(f"extra brick {obs[j].brick.name} lies in the assembly area, detached")
    violation = len(detached) / len(area) if area else 0.0
    success = (bricks_ok == len(targets) and all(match[i] in main for i in range(len(targets)))
               and not extras_attached and not final.robot_contact)

    perception = None
    if final.perceived_initial is not None and ground_truth.initial_blocks is not None:
        perception = score_perception(ground_truth.initial_blocks, final.perceived_initial, profile, tol)
    timing = final.timing
    return TaskScore(task=task or final.task, tier=tier, status=SCORED, success=success, accuracy=accuracy,
                     stability_violation_rate=violation, connections=total, connections_ok=ok,
                     bricks=len(targets), bricks_ok=bricks_ok, bricks_in_area=len(area),
                     bricks_detached=len(detached), extra_bricks=n_obs - len(matched_obs),
                     planning_s=timing.planning_s if timing else None, wall_s=timing.wall_s if timing else None,
                     robot_contact=final.robot_contact, perception=perception, failures=tuple(failures),
                     ground_truth=ground_truth.path, final_state=final.path)
