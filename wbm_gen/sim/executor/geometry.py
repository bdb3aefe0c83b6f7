"""The executor's geometry: pure functions of target bricks and observations, no robot and no simulator."""

from __future__ import annotations

import math
from typing import Iterable, Mapping, Sequence

import numpy as np

from ...model.geometry import cell_center, cells, footprint
from ...model.plan import PlanStep
from ...model.profile import WorkspaceProfile
from ...model.task import Brick
from ...scoring.pose import planar_distance, symmetry, yaw_residual
from ..sensors.perception import Observed

#: Side by side closer than this (m) is "beside" (one body gap, 0.2 mm, with room for a sag).
BESIDE = 0.001


def pose_errors(target: Brick | PlanStep, pos, yaw: float, tilt: float,
                profile: WorkspaceProfile) -> tuple[float, float, float, float]:
    """(planar m, height m, |yaw| deg modulo symmetry, tilt deg) of a brick at ``pos``/``yaw`` against ``target``
    (a target brick or a plan step: both have ``pos``, ``rotation`` and ``type``)."""
    eyaw = abs(yaw_residual(yaw, target.rotation[2], symmetry(target.type, profile)))
    return planar_distance(pos, target.pos), float(pos[2] - target.pos[2]), eyaw, float(tilt)


def half_diagonal(profile: WorkspaceProfile) -> float:
    """Half the diagonal (m) of the catalog's largest brick: a tilted brick's top corner rises by this * sin(tilt)."""
    bt = max(profile.brick_types.values(), key=lambda b: b.studs[0] * b.studs[1])
    return math.hypot(*bt.studs) * profile.stud_pitch / 2


def top_of_structure(seen: Iterable[Observed], profile: WorkspaceProfile) -> float:
    """Highest top (m) of the observed bricks, a tilted brick's raised corner included (the plate's first layer top
    when nothing is seen)."""
    H, half = profile.layer_height, half_diagonal(profile)
    return max((float(o.pos[2]) + H * math.cos(math.radians(min(o.tilt, 90.0)))
                + half * math.sin(math.radians(min(o.tilt, 90.0))) for o in seen),
               default=profile.assembly_z + H)


def neighbours(target: Brick, placed: Iterable[Brick], profile: WorkspaceProfile) -> tuple[list[float], bool]:
    """Placed bricks beside ``target`` on its layer (closer than :data:`BESIDE`, overlapping along the side).

    Returns:
        (the push away from them per axis: +1 for each on the low side, -1 for each on the high side;
        whether some axis has neighbours on both sides).
    """
    push, sides = _beside(target, placed, profile)
    return push, any(len(sd) == 2 for sd in sides)


def between_axes(target: Brick, placed: Iterable[Brick], profile: WorkspaceProfile) -> tuple[bool, bool]:
    """Per grid axis, whether ``target`` goes between placed neighbours on its layer (one on each side)."""
    _, sides = _beside(target, placed, profile)
    return len(sides[0]) == 2, len(sides[1]) == 2


def _beside(target: Brick, placed: Iterable[Brick], profile: WorkspaceProfile) -> tuple[list[float], list[set]]:
    H = profile.layer_height
    me = footprint(target, profile)
    push, sides = [0.0, 0.0], [set(), set()]
    for other in placed:
        if abs(other.pos[2] - target.pos[2]) > H / 2:
            continue
        r = footprint(other, profile)
        overlap_x = min(me.xmax, r.xmax) - max(me.xmin, r.xmin)
        overlap_y = min(me.ymax, r.ymax) - max(me.ymin, r.ymin)
        for axis, overlap, gap, low in ((0, overlap_y, max(r.xmin - me.xmax, me.xmin - r.xmax), r.xmax <= me.xmin + BESIDE),
                                        (1, overlap_x, max(r.ymin - me.ymax, me.ymin - r.ymax), r.ymax <= me.ymin + BESIDE)):
            if overlap > 0 and -BESIDE < gap < BESIDE:
                push[axis] += 1.0 if low else -1.0
                sides[axis].add(low)
    return push, sides


def search_tries(push: Sequence[float], between: Sequence[bool], step: float, fine: float, count: int
                 ) -> list[tuple[float, float]]:
    """The seat search's offsets (m), in order: along each grid axis, then diagonally, at most ``count``.

    Along an axis with a placed neighbour on one side the search only moves away from it (``push``'s sign), one
    ``step``; along an axis between two neighbours (``between``: the body gap leaves 0.1 mm a side) it moves by
    ``fine`` and twice that each way: a step towards a neighbour lands on its top edge. Diagonals combine the
    coarse moves of two axes.

    Args:
        push: Per axis, the push away from placed neighbours on the brick's layer (:func:`neighbours`).
        between: Per axis, whether there are neighbours on both sides.
        step, fine: The coarse and the fine search step (m).
        count: At most this many offsets.
    """
    moves: list[list[float]] = []
    for axis in (0, 1):
        if between[axis]:
            moves.append([fine, -fine, 2 * fine, -2 * fine])
        elif push[axis] != 0.0:
            moves.append([math.copysign(step, push[axis])])
        else:
            moves.append([step, -step])
    out = [(m, 0.0) for m in moves[0]] + [(0.0, m) for m in moves[1]]
    coarse = [[m for m in ms if abs(m) >= step] for ms in moves]
    out += [(mx, my) for my in coarse[1] for mx in coarse[0]]
    return out[: max(0, int(count))]


def support_point(brick: Brick, supporters: Sequence[Brick], above: Iterable[Brick], on_plate: bool,
                  profile: WorkspaceProfile) -> tuple[float, float, float]:
    """Where to press a tilted brick down: over the studs of its rested part farthest from its centre (its centre
    when it rests fully), at the top face of the highest of ``above`` over that point (its own top if none).

    Args:
        brick: The brick's target.
        supporters: Placed bricks it rests on (ignored when ``on_plate``).
        above: Placed bricks (any layer) that may lie over the point.
        on_plate: It rests on the plate (layer 0).
    """
    mine = set(cells(brick, profile))
    below = mine if on_plate else {c for u in supporters for c in cells(u, profile)} & mine
    pts = np.array([cell_center(c, profile) for c in sorted(below or mine)])
    if len(below) < len(mine):
        # the rested part's studs farthest from the overhang: the longest lever against the tip
        d = np.round(np.linalg.norm(pts - np.asarray(brick.pos[:2]), axis=1), 6)
        pts = pts[d == d.max()]
    x, y = (float(v) for v in pts.mean(axis=0))
    top = brick.pos[2] + profile.layer_height
    for o in above:
        r = footprint(o, profile)
        if o.pos[2] > brick.pos[2] and r.xmin <= x <= r.xmax and r.ymin <= y <= r.ymax:
            top = max(top, o.pos[2] + profile.layer_height)
    return x, y, top


def held_sigma(noise, creep: float, looks: int) -> float:
    """Standard deviation (m, per axis) of a held brick's place estimated from ``looks`` averaged observations
    with the assumed ``noise`` (an :class:`~wbm_gen.sim.sensors.perception.AssumedNoise`) and the grasp's
    estimate, off by up to ``creep`` (the inverse-variance combination)."""
    s = noise.of_mean(looks)
    if s == 0.0 or creep == 0.0:
        return min(s, creep) if creep > 0 else s
    return creep * s / math.hypot(creep, s)


def look_weight(noise, creep: float, looks: int) -> float:
    """The weight of the averaged looks against the grasp's estimate (inverse variances; 1 with exact looks)."""
    s = noise.of_mean(looks)
    return creep ** 2 / (creep ** 2 + s ** 2) if creep > 0 else 0.0


def useful_looks(noise, cap: int) -> int:
    """How many looks at a still brick are worth taking: one with exact looks; else until the jitter's share of
    the mean's error is within 5 % of the bias (``cap`` with no bias: then every look helps)."""
    if noise.exact or noise.jitter == 0.0:
        return 1
    if noise.bias == 0.0:
        return max(1, int(cap))
    # hypot(b, j / sqrt(k)) <= 1.05 b  <=>  k >= j^2 / ((1.05^2 - 1) b^2)
    return max(1, min(int(cap), math.ceil(noise.jitter ** 2 / ((1.05 ** 2 - 1.0) * noise.bias ** 2))))


def moved_limit(noise, moved_tol: float) -> float:
    """How far (m) a still brick may seem to move between two observations: 3 sigma of a difference of two
    looks (the jitter's, sqrt(2) per axis: a still brick keeps its bias), at least ``moved_tol``."""
    return max(float(moved_tol), 3 * math.sqrt(2) * noise.jitter)


def within(errors: Sequence[float], tol) -> bool:
    """Whether (planar, height, yaw, tilt) errors are inside the scoring tolerances ``tol``."""
    exy, ez, eyaw, tilt = errors
    return exy <= tol.planar and abs(ez) <= tol.seat_z and eyaw <= tol.yaw and tilt <= tol.tilt


def tracked_update(tracked: Mapping[str, tuple[np.ndarray, int]], name: str, pos_xy: np.ndarray,
                   limit: float) -> tuple[np.ndarray, int]:
    """A placed brick's running mean planar position after one more observation: the mean grows while the brick
    stays within ``limit`` of it, and starts again from this observation when it moved."""
    mean, k = tracked.get(name, (None, 0))
    if mean is not None and float(np.linalg.norm(pos_xy - mean)) <= limit:
        return (mean * k + pos_xy) / (k + 1), k + 1
    return np.array(pos_xy, float), 1
