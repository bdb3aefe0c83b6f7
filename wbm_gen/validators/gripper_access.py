"""Check ``gripper_access``: each layer can be placed in some order with a free grasp for every brick.

Within one layer, a brick placed later can only be blocked by bricks of the
same layer placed before it (the layers below lie under the fingertips, the
layers above are not built yet). Blocking only grows as bricks are added, so
the reverse greedy peel is exact: repeatedly take away any brick that has a
grasp free of all remaining bricks of its layer. If the peel gets stuck, the
stuck bricks cannot all be placed: whichever of them comes last has every
grasp blocked by the others, in every order.
"""

from __future__ import annotations

from collections import defaultdict

from ..model.geometry import GridLayout, body_box
from ..model.grasp import blockers, grasps
from ..model.profile import Limits, WorkspaceProfile
from ..model.task import Task
from .base import Finding, error, where

CHECK = "gripper_access"


def layer_build_order(task: Task, profile: WorkspaceProfile, layer: list[int]) -> tuple[list[int], dict[int, dict[str, list[str]]]]:
    """Peel one layer's bricks (indices) in reverse placement order.

    Returns:
        (order, stuck): a placement order of the bricks that can be placed,
        and for each brick that cannot, its grasp axes mapped to the blocking brick names
        (an empty mapping: no grasp of the gripper fits the brick at all).
    """
    bricks = task.blocks
    tol = profile.tolerances.contact
    boxes = {i: body_box(bricks[i], profile) for i in layer}
    options = {i: grasps(bricks[i], profile) for i in layer}
    # static: which same-layer bricks each grasp would hit
    hits = {i: [set(j for j in layer if j != i and blockers(g, [(j, boxes[j])], tol)) for g in options[i]]
            for i in layer}
    remaining = set(layer)
    peeled: list[int] = []
    progress = True
    while remaining and progress:
        progress = False
        for i in sorted(remaining):
            if any(not (h & remaining) for h in hits[i]):
                remaining.discard(i)
                peeled.append(i)
                progress = True
    stuck = {i: {g.axis: sorted(bricks[j].name for j in h & remaining) for g, h in zip(options[i], hits[i])}
             for i in sorted(remaining)}
    return peeled[::-1], stuck


def check_gripper_access(task: Task, profile: WorkspaceProfile, limits: Limits | None = None,
                         layout: GridLayout | None = None) -> list[Finding]:
    """One error per brick that no placement order of its layer lets the gripper grasp.

    Each message names the brick, its layer, and for each grasp axis the bricks whose
    finger volumes they occupy (with the profile's gripper dimensions).
    """
    layout = layout or GridLayout.of(task.blocks, profile)
    by_layer: dict[int, list[int]] = defaultdict(list)
    for i, k in enumerate(layout.layers):
        by_layer[k].append(i)
    g = profile.gripper
    out: list[Finding] = []
    for k in sorted(by_layer):
        _, stuck = layer_build_order(task, profile, by_layer[k])
        names = [task.blocks[i].name for i in stuck]
        for i, axes in stuck.items():
            b = task.blocks[i]
            if not axes:
                why = (f"it is wider than the gripper's {g.max_opening * 1000:.0f} mm opening "
                       f"(plus {g.clearance * 1000:.0f} mm clearance per side) along both axes")
            else:
                why = "; ".join(f"fingers closing along {ax} hit {', '.join(bl)}" for ax, bl in axes.items())
            out.append(error(CHECK, f"{b.name}: layer {k} cannot be built with the {g.name} gripper "
                                    f"({g.finger_thickness * 1000:.0f} mm thick fingers + {g.clearance * 1000:.0f} mm "
                                    f"clearance beside the gripped faces): among {', '.join(names)}, whichever is "
                                    f"placed last has no free grasp; for {b.name}: {why}",
                             bricks=[b.name], value=len(stuck), limit=0, location=where(task, i)))
    return out
