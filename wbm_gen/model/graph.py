"""The paper's assembly graph G = (V, E): edge (u, v) when v rests on u."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from typing import TYPE_CHECKING

if TYPE_CHECKING:  # networkx costs ~0.2 s to import; only graph users pay it
    import networkx as nx

from .geometry import GridLayout
from .profile import WorkspaceProfile
from .rotation import rotate_xy
from .task import Task


@dataclass(frozen=True)
class RelativePose:
    """Pose of v in u's frame: translation (m) after undoing u's yaw, and yaw (deg, 0..360)."""

    dx: float
    dy: float
    dz: float
    yaw: float

    def to_dict(self) -> dict[str, Any]:
        return {"translation": [self.dx, self.dy, self.dz], "yaw": self.yaw}


def relative_pose(u_pos, u_yaw: float, v_pos, v_yaw: float) -> RelativePose:
    """T_uv for bricks at ``u_pos``/``u_yaw`` and ``v_pos``/``v_yaw`` (degrees)."""
    ddx, ddy, ddz = (v_pos[k] - u_pos[k] for k in range(3))
    dx, dy = rotate_xy(ddx, ddy, -u_yaw)  # into u's frame
    # rounding to 0.1 um keeps cos/sin noise out of the reported numbers
    return RelativePose(round(dx, 7) + 0.0, round(dy, 7) + 0.0, round(ddz, 7) + 0.0,
                        float((v_yaw - u_yaw) % 360))


def assembly_graph(task: Task, profile: WorkspaceProfile) -> "nx.DiGraph":
    """Derive G = (V, E) from a task's target.

    Nodes are brick names with attributes ``type``, ``color``, ``pos``,
    ``rotation``, ``layer``. An edge (u, v) means v rests on u (they share stud
    cells and v is one layer up), with attributes ``shared_studs`` (int) and
    ``pose`` (:class:`RelativePose` of v in u's frame).

    Args:
        task: The task; only ``blocks`` is used.
        profile: The workspace profile (stud grid).
    """
    import networkx as nx

    bricks = task.blocks
    layout = GridLayout.of(bricks, profile)
    g = nx.DiGraph()
    for idx, b in enumerate(bricks):
        g.add_node(b.name, index=idx, type=b.type, color=b.color, pos=tuple(b.pos),
                   rotation=tuple(b.rotation), layer=layout.layers[idx])
    for v, bv in enumerate(bricks):
        for u, shared in sorted(layout.supporters(v).items()):
            bu = bricks[u]
            g.add_edge(bu.name, bv.name, shared_studs=shared,
                       pose=relative_pose(bu.pos, bu.yaw, bv.pos, bv.yaw))
    return g


def graph_to_dict(g: "nx.DiGraph") -> dict[str, Any]:
    """JSON-ready form: ``{"nodes": [...], "edges": [...]}``."""
    nodes = [{"name": n, "type": d["type"], "color": d["color"], "layer": d["layer"],
              "pos": list(d["pos"]), "rotation": list(d["rotation"])} for n, d in g.nodes(data=True)]
    edges = [{"u": u, "v": v, "shared_studs": d["shared_studs"], **d["pose"].to_dict()}
             for u, v, d in g.edges(data=True)]
    return {"nodes": nodes, "edges": edges}


def graph_to_dot(g: "nx.DiGraph", title: str = "task") -> str:
    """Graphviz DOT text: one node per brick (coloured), one edge per rests-on relation."""
    esc = lambda s: str(s).replace("\\", "\\\\").replace('"', '\\"')  # noqa: E731
    lines = [f'digraph "{esc(title)}" {{', "  rankdir=BT;",
             '  node [shape=box, style="rounded,filled", fontname="Helvetica"];']
    for n, d in g.nodes(data=True):
        lines.append(f'  "{esc(n)}" [label="{esc(n)}\\n{esc(d["type"])} L{d["layer"]}", fillcolor="{esc(d["color"])}"];')
    for u, v, d in g.edges(data=True):
        p = d["pose"]
        lines.append(f'  "{esc(u)}" -> "{esc(v)}" [label="{d["shared_studs"]} studs\\n'
                     f'({p.dx * 1000:.0f},{p.dy * 1000:.0f}) mm {p.yaw:.0f} deg"];')
    lines.append("}")
    return "\n".join(lines) + "\n"
