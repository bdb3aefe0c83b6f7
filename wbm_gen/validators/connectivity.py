"""Check ``connectivity``: the target is one structure, and no brick above layer 0 floats."""

from __future__ import annotations

from ..model.geometry import GridLayout
from ..model.profile import Limits, WorkspaceProfile
from ..model.task import Task
from .base import Finding, error, where

CHECK = "connectivity"


def check_connectivity(task: Task, profile: WorkspaceProfile, limits: Limits | None = None,
                       layout: GridLayout | None = None) -> list[Finding]:
    """Bricks connect through shared stud cells between adjacent layers into one component,
    and every brick above layer 0 rests on at least one brick.

    Args:
        layout: The task's :class:`GridLayout`, if the caller already has it.
    """
    bricks = task.blocks
    if not bricks:
        return []
    import networkx as nx  # slow to import; only when there is something to connect

    layout = layout or GridLayout.of(bricks, profile)
    out: list[Finding] = []
    g = nx.Graph()
    g.add_nodes_from(range(len(bricks)))
    for v in range(len(bricks)):
        sup = layout.supporters(v)
        g.add_edges_from((u, v) for u in sup)
        if layout.layers[v] > 0 and not sup:
            out.append(error(CHECK, f"{bricks[v].name}: floats on layer {layout.layers[v]}; no brick under any of "
                                    "its studs", bricks=[bricks[v].name], value=0, limit=1,
                             location=where(task, v, key="pos")))
    # a component with no brick on layer 0 holds a floating brick, reported above
    comps = sorted((c for c in nx.connected_components(g) if any(layout.layers[i] <= 0 for i in c)),
                   key=lambda c: (-len(c), min(c)))
    if len(comps) > 1:
        main = comps[0]
        for comp in comps[1:]:
            idx = sorted(comp)
            names = [bricks[i].name for i in idx]
            out.append(error(CHECK, f"the target is {len(comps)} separate structures; {', '.join(names)} "
                                    f"{'is' if len(names) == 1 else 'are'} not connected to the main one "
                                    f"({len(main)} bricks, containing {bricks[min(main)].name})",
                             bricks=names, value=len(comps), limit=1, location=where(task, idx[0])))
    return out
