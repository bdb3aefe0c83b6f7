"""Realised stud engagement of observed bricks and the main structure it defines.

Engagement is judged from the observed poses alone, pair by pair, in the
lower brick's own frame, so a product that was built correctly but sits
shifted, turned, or not pressed onto the base plate is still one structure.
Brick b *engages* brick a when both are level (tilt within ``tilt``), b's yaw
relative to a is within ``yaw`` of a multiple of 90 deg, b's bottom face is one
layer height above a's (within ``seat_z``: a brick on stud tops is 4.5 mm too
high), b's stud rectangle is on a's stud lattice (within ``planar``) and the two
rectangles share at least one full stud cell. A brick that is tilted, on stud
tops or off the lattice engages nothing: it rests, it is not attached.

A brick is *seated on the plate* when it is level, within ``seat_z`` of the
plate height, on the plate's lattice (yaw within ``yaw`` of a multiple of 90 deg,
stud rectangle within ``planar`` of a lattice position) and entirely on the plate.

The base plate is deliberately not a node: every brick seated on the plate
would otherwise be connected to every other, and a loose brick pressed onto
the plate away from the product would count as part of it. The *main
structure* is the connected component of the engagement graph (among
components with a brick in the assembly area) that holds the most bricks at
their target pose, then the most target-matched bricks, then the most bricks
seated on the plate, then the most bricks; remaining ties go to the component
with the lowest brick in canonical order, so the choice never depends on
names or list order.
"""

from __future__ import annotations

from typing import Sequence

import networkx as nx

from ..model.geometry import cells, lattice_offsets
from ..model.profile import Rect, WorkspaceProfile
from ..model.rotation import rotate_xy
from ..model.task import Brick
from .pose import Observed, wrap
from .tolerances import ScoringTolerances


def in_rect(xy, r: Rect) -> bool:
    return r.xmin <= xy[0] <= r.xmax and r.ymin <= xy[1] <= r.ymax


def _on_grid(offset: float, pitch: float, tol: float) -> bool:
    f = offset / pitch
    return abs(f - round(f)) * pitch <= tol


def engages(a: Observed, b: Observed, profile: WorkspaceProfile, tol: ScoringTolerances) -> bool:
    """Whether b sits on a with its studs in a's lattice (see the module docstring)."""
    if a.tilt > tol.tilt or b.tilt > tol.tilt:
        return False
    if abs(b.pos[2] - a.pos[2] - profile.layer_height) > tol.seat_z:
        return False
    rel = b.yaw - a.yaw
    if abs(wrap(rel, 90.0)) > tol.yaw:
        return False
    rx, ry = rotate_xy(b.pos[0] - a.pos[0], b.pos[1] - a.pos[1], -a.yaw)  # b's centre in a's frame
    p = profile.stud_pitch
    ax, ay = profile.brick_types[a.brick.type].studs
    bx, by = profile.brick_types[b.brick.type].studs
    if int(round(rel / 90.0)) % 2:
        bx, by = by, bx
    a_min = (-ax * p / 2, -ay * p / 2)
    b_min = (rx - bx * p / 2, ry - by * p / 2)
    if not (_on_grid(b_min[0] - a_min[0], p, tol.planar) and _on_grid(b_min[1] - a_min[1], p, tol.planar)):
        return False
    # at least one full stud cell in common (a corner touch is no connection)
    over_x = min(ax * p / 2, rx + bx * p / 2) - max(a_min[0], b_min[0])
    over_y = min(ay * p / 2, ry + by * p / 2) - max(a_min[1], b_min[1])
    return over_x >= p - tol.planar and over_y >= p - tol.planar


def engagement_graph(obs: Sequence[Observed], profile: WorkspaceProfile, tol: ScoringTolerances) -> nx.Graph:
    """Undirected graph over observed indices: an edge where one brick's studs engage the other's tubes."""
    g = nx.Graph()
    g.add_nodes_from(range(len(obs)))
    for i, a in enumerate(obs):
        for j, b in enumerate(obs):
            if i != j and engages(a, b, profile, tol):
                g.add_edge(i, j)
    return g


def on_plate(o: Observed, profile: WorkspaceProfile, tol: ScoringTolerances) -> bool:
    """Whether a brick is seated on the assembly plate's studs (see the module docstring)."""
    if o.tilt > tol.tilt or abs(wrap(o.yaw, 90.0)) > tol.yaw or abs(o.pos[2] - profile.assembly_z) > tol.seat_z:
        return False
    b = Brick(o.brick.name, o.brick.type, o.brick.color, o.brick.pos, (0, 0, round(o.yaw / 90.0) * 90))
    ex, ey = lattice_offsets(b, profile)
    if max(ex, ey) > tol.planar:
        return False
    p, (ox, oy), r = profile.stud_pitch, profile.lattice_origin, profile.assembly_plate
    return all(in_rect((ox + (i + 0.5) * p, oy + (j + 0.5) * p), r) for i, j in cells(b, profile))


def main_structure(g: nx.Graph, in_area: Sequence[bool], pose_ok: Sequence[bool], matched: Sequence[bool],
                   plate: Sequence[bool]) -> frozenset[int]:
    """The main structure (see the module docstring) as a set of observed indices; empty if none."""
    best, best_key = frozenset(), None
    for comp in nx.connected_components(g):
        if not any(in_area[i] for i in comp):
            continue
        key = (sum(pose_ok[i] for i in comp), sum(matched[i] for i in comp), sum(plate[i] for i in comp),
               len(comp), -min(comp))
        if best_key is None or key > best_key:
            best, best_key = frozenset(comp), key
    return best
