"""Check ``pick_clearance``: initial bricks lie flat, apart, with an edge-to-edge gap of at least the limit."""

from __future__ import annotations

from ..model.profile import Limits, WorkspaceProfile
from ..model.task import INITIAL, Task
from .base import Finding, error, mm, where
from ..model.geometry import footprint, overlap_1d, rect_gap
from .bounds import _angle_off, _rotated_footprint

CHECK = "pick_clearance"


def check_pick_clearance(task: Task, profile: WorkspaceProfile, limits: Limits | None = None) -> list[Finding]:
    """Initial bricks: roll = pitch = 0 at the pick-area height; pairwise gap >= ``limits.min_pick_gap``.

    The gap is the exact edge-to-edge distance of the (possibly yawed) body footprints.
    """
    if not task.initial_blocks:
        return []
    limits = limits or profile.limits
    tol = profile.tolerances
    bricks = task.initial_blocks
    out: list[Finding] = []
    for i, b in enumerate(bricks):
        if abs(b.rotation[0]) > tol.angle or abs(b.rotation[1]) > tol.angle:
            out.append(error(CHECK, f"{b.name}: initial brick is tilted (roll {b.rotation[0]:g}, pitch "
                                    f"{b.rotation[1]:g} deg); it must lie flat", bricks=[b.name],
                             location=where(task, i, INITIAL, "rotation")))
        dz = b.pos[2] - profile.pick_z
        if abs(dz) > tol.pick_z:
            out.append(error(CHECK, f"{b.name}: initial brick at z = {b.pos[2]:g} m, not on the pick area "
                                    f"(z = {profile.pick_z:g} m)", bricks=[b.name], value=b.pos[2],
                             limit=profile.pick_z, location=where(task, i, INITIAL, "pos")))
    square = all(_angle_off(b.yaw, 90.0) <= tol.angle for b in bricks)
    # axis-aligned bricks (the release) get exact rectangle arithmetic; any other yaw goes through shapely
    shapes = [footprint(b, profile) for b in bricks] if square else [_rotated_footprint(b, profile) for b in bricks]
    for i in range(len(bricks)):
        for j in range(i + 1, len(bricks)):
            if square:
                gap = rect_gap(shapes[i], shapes[j])
                overlapping = gap == 0.0 and min(
                    overlap_1d(shapes[i].xmin, shapes[i].xmax, shapes[j].xmin, shapes[j].xmax),
                    overlap_1d(shapes[i].ymin, shapes[i].ymax, shapes[j].ymin, shapes[j].ymax)) > tol.contact
            else:
                gap = shapes[i].distance(shapes[j])
                overlapping = shapes[i].intersection(shapes[j]).area > tol.contact ** 2
            if gap < limits.min_pick_gap - 1e-12:
                a, b = bricks[i], bricks[j]
                what = "overlap" if overlapping else ("touch" if gap <= tol.contact else f"are {mm(gap)} apart")
                out.append(error(CHECK, f"{a.name} and {b.name} {what}; initial bricks need an edge-to-edge gap of "
                                        f"at least {mm(limits.min_pick_gap)}", bricks=[a.name, b.name],
                                 value=gap, limit=limits.min_pick_gap, location=where(task, j, INITIAL, "pos")))
    return out
