"""Check ``scene_goal``: the initial layout provides every target brick; names are unique."""

from __future__ import annotations

from collections import Counter

from ..model.profile import Limits, WorkspaceProfile
from ..model.task import INITIAL, TARGET, Task
from .base import Finding, error, where

CHECK = "scene_goal"


def duplicate_names(task: Task, section: str = TARGET) -> list[Finding]:
    """A ``scene_goal`` error for each brick of ``section`` whose name an earlier brick already has."""
    bricks = task.blocks if section == TARGET else task.initial_blocks or ()
    seen: dict[str, int] = {}
    out = []
    for i, b in enumerate(bricks):
        if b.name in seen:
            out.append(error(CHECK, f"{b.name}: name used twice in '{section}' (first at index {seen[b.name]}); "
                                    "names must be unique", bricks=[b.name], location=where(task, i, section, "name")))
        else:
            seen[b.name] = i
    return out


def check_scene_goal(task: Task, profile: WorkspaceProfile, limits: Limits | None = None) -> list[Finding]:
    """Every target brick has an initial brick of the same name, type and colour; names unique.

    Distractors (initial bricks not in the target) are allowed. Multiplicities
    per (type, colour) are checked too, so a file with renamed bricks still gets
    a precise count. A solver-input file (no ``initial_blocks``) only gets the
    name check.
    """
    out = duplicate_names(task, TARGET)
    if task.initial_blocks is None:
        return out
    out += duplicate_names(task, INITIAL)
    initial = {}
    for b in task.initial_blocks:
        initial.setdefault(b.name, b)
    for i, b in enumerate(task.blocks):
        ib = initial.get(b.name)
        if ib is None:
            out.append(error(CHECK, f"{b.name}: target brick has no initial brick of that name "
                                    f"(needs a {b.color} {b.type} in 'initial_blocks')",
                             bricks=[b.name], location=where(task, i)))
        elif (ib.type, ib.color) != (b.type, b.color):
            out.append(error(CHECK, f"{b.name}: target is a {b.color} {b.type} but the initial brick of that name "
                                    f"is a {ib.color} {ib.type}", bricks=[b.name], location=where(task, i)))
    need = Counter((b.type, b.color) for b in task.blocks)
    have = Counter((b.type, b.color) for b in task.initial_blocks)
    for (t, c), n in sorted(need.items()):
        if have[(t, c)] < n:
            out.append(error(CHECK, f"the target needs {n} {c} {t} but the initial layout has {have[(t, c)]}",
                             bricks=[b.name for b in task.blocks if (b.type, b.color) == (t, c)],
                             value=have[(t, c)], limit=n, location="$.initial_blocks"))
    return out
