"""A task in plain language, from its assembly graph: what to build, brick by brick, and where each rests."""

from __future__ import annotations

from ..model.graph import assembly_graph
from ..model.profile import WorkspaceProfile
from ..model.task import Task


def _kind(type_name: str, profile: WorkspaceProfile) -> str:
    nx, ny = profile.brick_types[type_name].studs
    return f"{nx}x{ny}"


def _long_side(type_name: str, yaw: float, profile: WorkspaceProfile) -> str:
    """Which axis a brick's long side lies along (empty for a square brick)."""
    nx, ny = profile.brick_types[type_name].studs
    if nx == ny:
        return ""
    along_x = (nx > ny) == (round(yaw / 90.0) % 2 == 0)
    return f", long side along {'x' if along_x else 'y'}"


def instruction(task: Task, profile: WorkspaceProfile) -> str:
    """The task's target as numbered steps, bottom layer first (the assembly graph's layers).

    Each step names the brick (colour, size, name), where its footprint centre goes on the assembly
    plate (mm, world frame), its heading, and what it rests on: the plate, or the bricks below it with
    the studs it shares with each. Example line::

        2. the blue 2x2 brick 2x2_brick_2: layer 1, centred at x 0 mm, y 148 mm, on the red 4x2 brick
           4x2_brick_1 (4 studs).
    """
    g = assembly_graph(task, profile)
    order = sorted(g.nodes, key=lambda n: (g.nodes[n]["layer"], g.nodes[n]["index"]))

    def label(n: str) -> str:
        d = g.nodes[n]
        return f"the {d['color']} {_kind(d['type'], profile)} brick {n}"

    layers = 1 + max(g.nodes[n]["layer"] for n in order)
    lines = [f"Build this structure of {len(order)} Duplo bricks in {layers} layer{'s' if layers > 1 else ''} "
             "on the assembly plate, taking the bricks from the pick area, bottom layer first:"]
    for k, n in enumerate(order, 1):
        d = g.nodes[n]
        x, y, _ = d["pos"]
        under = sorted(g.predecessors(n), key=lambda u: g.nodes[u]["index"])
        studs = {u: g.edges[u, n]["shared_studs"] for u in under}
        rests = ("on the plate" if not under else "on " + ", ".join(
            f"{label(u)} ({studs[u]} stud{'s' if studs[u] > 1 else ''})" for u in under))
        lines.append(f"{k}. {label(n)}: layer {d['layer']}, centred at x {x * 1000:.0f} mm, y {y * 1000:.0f} mm"
                     f"{_long_side(d['type'], d['rotation'][2], profile)}, {rests}.")
    return "\n".join(lines)
