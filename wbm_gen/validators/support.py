"""Check ``support``: every brick above layer 0 has enough of its studs on the layer below."""

from __future__ import annotations

from ..model.geometry import GridLayout
from ..model.profile import Limits, WorkspaceProfile
from ..model.task import Task
from .base import Finding, error, where

CHECK = "support"


def check_support(task: Task, profile: WorkspaceProfile, limits: Limits | None = None,
                  layout: GridLayout | None = None) -> list[Finding]:
    """Support ratio (fraction of a brick's stud cells directly above a brick) >= ``limits.min_support``.

    Floating bricks (ratio 0) are reported by ``connectivity``, not twice here.
    """
    limits = limits or profile.limits
    layout = layout or GridLayout.of(task.blocks, profile)
    out = []
    for i, b in enumerate(task.blocks):
        if layout.layers[i] <= 0:
            continue
        r = layout.supported_fraction(i)
        if 0 < r < limits.min_support - 1e-9:
            n = len(layout.cells[i])
            out.append(error(CHECK, f"{b.name}: only {r:.0%} of its {n} studs rest on bricks below "
                                    f"(needs >= {limits.min_support:.0%})", bricks=[b.name], value=r,
                             limit=limits.min_support, location=where(task, i, key="pos")))
    return out
