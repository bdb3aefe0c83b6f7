"""Stud-grid geometry shared by every layer: footprints, lattice cells, layers.

Target bricks are axis-aligned boxes (yaw a multiple of 90 degrees). A brick's
stud rectangle is n*pitch wide; its body is ``body_gap`` smaller so that
neighbours on adjacent cells do not touch. Lattice cell (i, j) spans
``x in [ox + i*p, ox + (i+1)*p]``, ``y in [oy + j*p, oy + (j+1)*p]``.
Initial bricks may lie at any yaw: :func:`body_corners` and
:func:`body_separation` take the exact yaw.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

from .profile import Rect, WorkspaceProfile
from .rotation import rotate_xy
from .task import Brick

Cell = tuple[int, int]


def quarter_turns(yaw: float) -> int:
    """Yaw in degrees -> nearest number of quarter turns, 0..3."""
    return int(round(yaw / 90.0)) % 4


def quarter_turn_offset(yaw: float) -> float:
    """How far (deg) ``yaw`` lies from the nearest multiple of 90, in [0, 45]."""
    off = yaw % 90.0
    return min(off, 90.0 - off)


def is_quarter_turn(yaw: float, profile: WorkspaceProfile) -> bool:
    """True if ``yaw`` (degrees) is a multiple of 90 within ``tolerances.angle``."""
    return quarter_turn_offset(yaw) <= profile.tolerances.angle


def studs_world(brick: Brick, profile: WorkspaceProfile) -> tuple[int, int]:
    """Stud counts (nx, ny) along world x and y, after the brick's yaw."""
    nx, ny = profile.brick_types[brick.type].studs
    return (ny, nx) if quarter_turns(brick.yaw) % 2 else (nx, ny)


def stud_rect(brick: Brick, profile: WorkspaceProfile) -> Rect:
    """The n*pitch rectangle the brick's studs occupy (no body gap)."""
    nx, ny = studs_world(brick, profile)
    hx, hy = nx * profile.stud_pitch / 2, ny * profile.stud_pitch / 2
    x, y = brick.pos[0], brick.pos[1]
    return Rect(x - hx, y - hy, x + hx, y + hy)


def footprint(brick: Brick, profile: WorkspaceProfile) -> Rect:
    """The brick body's footprint (stud rectangle shrunk by half the body gap per side)."""
    r = stud_rect(brick, profile)
    g = profile.body_gap / 2
    return Rect(r.xmin + g, r.ymin + g, r.xmax - g, r.ymax - g)


def body_box(brick: Brick, profile: WorkspaceProfile) -> tuple[float, float, float, float, float, float]:
    """Body box (xmin, ymin, zmin, xmax, ymax, zmax); height is one layer, studs excluded."""
    f = footprint(brick, profile)
    z = brick.pos[2]
    return (f.xmin, f.ymin, z, f.xmax, f.ymax, z + profile.layer_height)


def layer_of(z: float, profile: WorkspaceProfile) -> int:
    """Nearest layer index of a bottom-face height z."""
    return int(round((z - profile.assembly_z) / profile.layer_height))


def layer_offset(z: float, profile: WorkspaceProfile) -> float:
    """Distance (m) of z from its nearest layer height."""
    return abs((z - profile.assembly_z) - layer_of(z, profile) * profile.layer_height)


def lattice_offsets(brick: Brick, profile: WorkspaceProfile) -> tuple[float, float]:
    """How far (m) the stud rectangle's lower-left corner is off the lattice, in x and y."""
    r = stud_rect(brick, profile)
    p = profile.stud_pitch
    ox, oy = profile.lattice_origin
    fx = (r.xmin - ox) / p
    fy = (r.ymin - oy) / p
    return abs(fx - round(fx)) * p, abs(fy - round(fy)) * p


def cells(brick: Brick, profile: WorkspaceProfile) -> list[Cell]:
    """Lattice cells (i, j) under the brick's studs, snapped to the nearest lattice position."""
    r = stud_rect(brick, profile)
    nx, ny = studs_world(brick, profile)
    p = profile.stud_pitch
    ox, oy = profile.lattice_origin
    i0 = int(round((r.xmin - ox) / p))
    j0 = int(round((r.ymin - oy) / p))
    return [(i0 + a, j0 + b) for a in range(nx) for b in range(ny)]


def cell_center(cell: Cell, profile: WorkspaceProfile) -> tuple[float, float]:
    """World (x, y) of a lattice cell's centre."""
    p = profile.stud_pitch
    ox, oy = profile.lattice_origin
    return ox + (cell[0] + 0.5) * p, oy + (cell[1] + 0.5) * p


def grid_error(brick: Brick, profile: WorkspaceProfile) -> str | None:
    """Why a target brick is not on the stud grid (upright, yaw k*90, on a layer, on the lattice), or None.

    The ``bounds`` validator reports the same conditions as located findings; the
    solver refuses such bricks instead of snapping them.
    """
    tol = profile.tolerances
    roll, pitch, yaw = brick.rotation
    if abs(roll) > tol.angle or abs(pitch) > tol.angle:
        return f"is tilted (roll {roll:g}, pitch {pitch:g} deg)"
    if not is_quarter_turn(yaw, profile):
        return f"has yaw {yaw:g} deg, not a multiple of 90"
    dz = layer_offset(brick.pos[2], profile)
    if dz > tol.layer:
        return f"is {dz * 1000:.1f} mm off its layer"
    ex, ey = lattice_offsets(brick, profile)
    if max(ex, ey) > tol.lattice:
        return f"is off the stud lattice by {ex * 1000:.1f} mm in x, {ey * 1000:.1f} mm in y"
    return None


def overlap_1d(a0: float, a1: float, b0: float, b1: float) -> float:
    """Length of the overlap of [a0, a1] and [b0, b1] (negative: the gap between them)."""
    return min(a1, b1) - max(a0, b0)


def rect_gap(a: Rect, b: Rect) -> float:
    """Euclidean edge-to-edge distance of two rectangles (0 when they touch or overlap)."""
    dx = max(0.0, max(a.xmin, b.xmin) - min(a.xmax, b.xmax))
    dy = max(0.0, max(a.ymin, b.ymin) - min(a.ymax, b.ymax))
    return math.hypot(dx, dy)


def body_half_extents(brick: Brick, profile: WorkspaceProfile) -> tuple[float, float]:
    """Half the body's length and width along the brick's own x and y (yaw 0)."""
    nx, ny = profile.brick_types[brick.type].studs
    p, g = profile.stud_pitch, profile.body_gap
    return (nx * p - g) / 2, (ny * p - g) / 2


def body_corners(brick: Brick, profile: WorkspaceProfile) -> list[tuple[float, float]]:
    """The four corners (x, y) of the body footprint at the brick's exact yaw, counter-clockwise."""
    hx, hy = body_half_extents(brick, profile)
    x, y = brick.pos[0], brick.pos[1]
    out = []
    for u, v in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)):
        du, dv = rotate_xy(u, v, brick.yaw)
        out.append((x + du, y + dv))
    return out


def _push(a0: float, a1: float, b0: float, b1: float) -> float:
    """Shortest shift of [b0, b1] that clears [a0, a1] (<= 0: they are apart by that much)."""
    return min(a1 - b0, b1 - a0)


def _point_segment(p: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    ex, ey = b[0] - a[0], b[1] - a[1]
    t = ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / (ex * ex + ey * ey)
    t = min(1.0, max(0.0, t))
    return math.hypot(p[0] - a[0] - t * ex, p[1] - a[1] - t * ey)


def _convex_separation(pa: list[tuple[float, float]], pb: list[tuple[float, float]]) -> float:
    """Signed distance of two convex polygons (see :func:`body_separation`)."""
    depth = math.inf
    for poly in (pa, pb):
        for k in range(len(poly)):
            (x0, y0), (x1, y1) = poly[k], poly[(k + 1) % len(poly)]
            n = math.hypot(x1 - x0, y1 - y0)
            ax, ay = (y1 - y0) / n, (x0 - x1) / n
            sa = [ax * x + ay * y for x, y in pa]
            sb = [ax * x + ay * y for x, y in pb]
            depth = min(depth, _push(min(sa), max(sa), min(sb), max(sb)))
    if depth > 0.0:
        # no separating axis among the edge normals: for convex polygons the shortest
        # push along them is the penetration depth (they are the normals of the Minkowski difference)
        return -depth
    # apart (or touching): the closest points are a vertex of one and an edge of the other
    best = math.inf
    for p_, q_ in ((pa, pb), (pb, pa)):
        for v in p_:
            for k in range(len(q_)):
                best = min(best, _point_segment(v, q_[k], q_[(k + 1) % len(q_)]))
    return best


def _body_shape(brick: Brick, profile: WorkspaceProfile) -> Rect | list[tuple[float, float]]:
    # a quarter-turn brick keeps exact rectangle arithmetic (the release); any other yaw its rotated corners
    return footprint(brick, profile) if is_quarter_turn(brick.yaw, profile) else body_corners(brick, profile)


def _separation(a: Rect | list[tuple[float, float]], b: Rect | list[tuple[float, float]]) -> float:
    if isinstance(a, Rect) and isinstance(b, Rect):
        px, py = _push(a.xmin, a.xmax, b.xmin, b.xmax), _push(a.ymin, a.ymax, b.ymin, b.ymax)
        return -min(px, py) if px > 0.0 and py > 0.0 else rect_gap(a, b)
    corners = lambda r: r if not isinstance(r, Rect) else [  # noqa: E731
        (r.xmin, r.ymin), (r.xmax, r.ymin), (r.xmax, r.ymax), (r.xmin, r.ymax)]
    return _convex_separation(corners(a), corners(b))


def body_separation(a: Brick, b: Brick, profile: WorkspaceProfile) -> float:
    """Signed edge-to-edge distance (m) of two bricks' body footprints, at their exact yaws.

    The one definition of "the gap between two bricks" (the ``pick_clearance``
    check, the task statistics' minimum pick clearance).

    Returns:
        The Euclidean gap when they are apart, 0 when they touch, and minus the
        penetration depth (the shortest planar push that separates them) when
        they overlap.
    """
    return _separation(_body_shape(a, profile), _body_shape(b, profile))


def body_separations(bricks: Sequence[Brick], profile: WorkspaceProfile) -> list[tuple[int, int, float]]:
    """:func:`body_separation` of every pair ``i < j`` of ``bricks``, as ``(i, j, separation)``.

    Each footprint is built once, so a layout of n bricks costs n footprints, not n^2.
    """
    shapes = [_body_shape(b, profile) for b in bricks]
    return [(i, j, _separation(shapes[i], shapes[j])) for i in range(len(shapes)) for j in range(i + 1, len(shapes))]


def penetration(a: Sequence[float], b: Sequence[float]) -> float:
    """Smallest per-axis overlap of two boxes (xmin, ymin, zmin, xmax, ymax, zmax); <= 0 means apart or touching."""
    return min(overlap_1d(a[k], a[k + 3], b[k], b[k + 3]) for k in range(3))


@dataclass(frozen=True)
class GridLayout:
    """The target on the stud grid: per brick its layer and cells, and a cell map.

    Attributes:
        layers: Layer index per brick, shape (n,).
        cells: Lattice cells per brick.
        occupancy: (i, j, layer) -> brick index (the first brick, if several overlap).
    """

    layers: tuple[int, ...]
    cells: tuple[tuple[Cell, ...], ...]
    occupancy: dict[tuple[int, int, int], int]

    @classmethod
    def of(cls, bricks: Sequence[Brick], profile: WorkspaceProfile) -> "GridLayout":
        layers = tuple(layer_of(b.pos[2], profile) for b in bricks)
        cs = tuple(tuple(cells(b, profile)) for b in bricks)
        occ: dict[tuple[int, int, int], int] = {}
        for idx, (k, cc) in enumerate(zip(layers, cs)):
            for (i, j) in cc:
                occ.setdefault((i, j, k), idx)
        return cls(layers, cs, occ)

    def supporters(self, idx: int) -> dict[int, int]:
        """Bricks directly under brick ``idx``: supporter index -> number of shared studs."""
        k = self.layers[idx]
        out: dict[int, int] = {}
        for (i, j) in self.cells[idx]:
            u = self.occupancy.get((i, j, k - 1))
            if u is not None and u != idx:
                out[u] = out.get(u, 0) + 1
        return out

    def supported_fraction(self, idx: int) -> float:
        """Fraction of brick ``idx``'s studs with a brick directly below (1.0 on layer 0)."""
        if self.layers[idx] <= 0:
            return 1.0
        k = self.layers[idx]
        n = sum(1 for (i, j) in self.cells[idx] if (i, j, k - 1) in self.occupancy)
        return n / len(self.cells[idx])
