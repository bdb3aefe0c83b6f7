"""Check ``overlap``: no two target bricks share volume (touching faces are fine)."""

from __future__ import annotations

from typing import Sequence

from ..model.geometry import body_box, penetration
from ..model.profile import Limits, WorkspaceProfile
from ..model.task import Brick, Task
from .base import Finding, error, mm, where

CHECK = "overlap"


def overlapping_pairs(bricks: Sequence[Brick], profile: WorkspaceProfile) -> list[tuple[int, int, float]]:
    """Pairs (i, j, depth) of bricks whose bodies interpenetrate by more than the contact tolerance.

    Bodies are the brick boxes without studs (studs sit inside the hollow
    underside of the brick above). Depth is the smallest per-axis overlap (m).
    """
    boxes = [body_box(b, profile) for b in bricks]
    tol = profile.tolerances.contact
    out = []
    for i in range(len(boxes)):
        bi = boxes[i]
        for j in range(i + 1, len(boxes)):
            d = penetration(bi, boxes[j])
            if d > tol:
                out.append((i, j, d))
    return out


def check_overlap(task: Task, profile: WorkspaceProfile, limits: Limits | None = None) -> list[Finding]:
    """One error per pair of target bricks that share volume, with the penetration depth."""
    b = task.blocks
    return [error(CHECK, f"{b[i].name} and {b[j].name} share volume ({mm(d)} deep); no two bricks may overlap",
                  bricks=[b[i].name, b[j].name], value=d, limit=profile.tolerances.contact,
                  location=where(task, j, key="pos"))
            for i, j, d in overlapping_pairs(b, profile)]
