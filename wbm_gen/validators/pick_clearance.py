"""Check ``pick_clearance``: initial bricks lie flat, apart, with an edge-to-edge gap of at least the limit."""

from __future__ import annotations

from ..model.profile import Limits, WorkspaceProfile
from ..model.task import INITIAL, Task
from .base import Finding, error, mm, where
from ..model.geometry import body_separations

CHECK = "pick_clearance"


def check_pick_clearance(task: Task, profile: WorkspaceProfile, limits: Limits | None = None) -> list[Finding]:
    """Initial bricks: roll = pitch = 0 at the pick-area height; pairwise gap >= ``limits.min_pick_gap``.

    The gap is :func:`wbm_gen.model.geometry.body_separation`: the exact edge-to-edge
    distance of the (possibly yawed) body footprints; two bricks overlap when it is
    below ``-tolerances.contact`` (they interpenetrate by more than that).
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
    for i, j, sep in body_separations(bricks, profile):
        gap = max(0.0, sep)
        if gap < limits.min_pick_gap - 1e-12:
            a, b = bricks[i], bricks[j]
            what = ("overlap" if -sep > tol.contact else
                    "touch" if gap <= tol.contact else f"are {mm(gap)} apart")
            out.append(error(CHECK, f"{a.name} and {b.name} {what}; initial bricks need an edge-to-edge gap of "
                                    f"at least {mm(limits.min_pick_gap)}", bricks=[a.name, b.name],
                             value=gap, limit=limits.min_pick_gap, location=where(task, j, INITIAL, "pos")))
    return out
