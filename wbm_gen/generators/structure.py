"""Sample target structures on the stud grid from a tier's measured distributions and rules.

A structure grows layer by layer in grid coordinates: a brick is its type,
yaw (0 or 90), layer and lower-left stud cell. The per-layer brick counts,
the largest extent, the type per layer and the (support ratio, number of
supporters) of each upper brick are drawn from the distributions measured on
the release (``generators.yaml``); placements are then uniform among the
lattice positions that realise the draw. A sampler returns None when a draw
paints itself into a corner; the caller draws again with the same generator,
so results stay deterministic.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.profile import WorkspaceProfile
from ..model.task import Brick
from .params import GeneratorParams, TierSpec

Shape = tuple[tuple[int, ...], int | None]  # per-layer counts, largest span in studs


@dataclass(frozen=True)
class Slot:
    """A brick in grid coordinates: type, yaw (0 or 90), layer, lower-left cell and its cells."""

    type: str
    yaw: int
    layer: int
    i0: int
    j0: int
    nx: int
    ny: int
    cells: frozenset[tuple[int, int]]


class Grid:
    """The growing structure: slots, a cell occupancy map per layer, components and extent."""

    def __init__(self, profile: WorkspaceProfile, center: tuple[float, float]):
        self.profile = profile
        p = profile.stud_pitch
        ox, oy = profile.lattice_origin
        plate = profile.assembly_plate
        self.imin, self.imax = round((plate.xmin - ox) / p), round((plate.xmax - ox) / p)
        self.jmin, self.jmax = round((plate.ymin - oy) / p), round((plate.ymax - oy) / p)
        # the lattice point nearest the plate centre (brick centres are lattice points: stud counts are even)
        self.ci, self.cj = round((center[0] - ox) / p), round((center[1] - oy) / p)
        self.slots: list[Slot] = []
        self.occ: dict[int, dict[tuple[int, int], int]] = {}
        self.parent: list[int] = []  # union-find over slots: stud-connected components
        self.bbox: tuple[int, int, int, int] | None = None  # cells [i0, i1) x [j0, j1) of the structure

    def make(self, btype: str, yaw: int, layer: int, i0: int, j0: int) -> Slot:
        nx, ny = self.profile.brick_types[btype].studs
        if yaw % 180 == 90:
            nx, ny = ny, nx
        return Slot(btype, yaw, layer, i0, j0, nx, ny,
                    frozenset((i0 + a, j0 + b) for a in range(nx) for b in range(ny)))

    def centred(self, btype: str, yaw: int, layer: int, di: int = 0, dj: int = 0) -> Slot:
        nx, ny = self.profile.brick_types[btype].studs
        if yaw % 180 == 90:
            nx, ny = ny, nx
        return self.make(btype, yaw, layer, self.ci - nx // 2 + di, self.cj - ny // 2 + dj)

    def fits(self, s: Slot, max_span: int | None = None) -> bool:
        """Inside the plate, within ``max_span`` studs overall, and clear of its layer's bricks."""
        if s.i0 < self.imin or s.j0 < self.jmin or s.i0 + s.nx > self.imax or s.j0 + s.ny > self.jmax:
            return False
        if max_span is not None and self.bbox is not None:
            i0, j0, i1, j1 = self.bbox
            if max(i1, s.i0 + s.nx) - min(i0, s.i0) > max_span or max(j1, s.j0 + s.ny) - min(j0, s.j0) > max_span:
                return False
        occ = self.occ.get(s.layer, {})
        return not any(c in occ for c in s.cells)

    def supporters(self, s: Slot) -> set[int]:
        below = self.occ.get(s.layer - 1, {})
        return {below[c] for c in s.cells if c in below}

    def support(self, s: Slot) -> float:
        below = self.occ.get(s.layer - 1, {})
        return sum(1 for c in s.cells if c in below) / len(s.cells)

    def root(self, i: int) -> int:
        while self.parent[i] != i:
            self.parent[i] = self.parent[self.parent[i]]
            i = self.parent[i]
        return i

    def components(self) -> int:
        return len({self.root(i) for i in range(len(self.slots))})

    def touches_same_layer(self, s: Slot) -> bool:
        """Shares an edge segment (not just a corner) with a brick of its layer."""
        occ = self.occ.get(s.layer, {})
        return any((i + di, j + dj) in occ for (i, j) in s.cells for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)))

    def add(self, s: Slot) -> None:
        idx = len(self.slots)
        sup = self.supporters(s) if s.layer > 0 else set()
        self.slots.append(s)
        self.parent.append(idx)
        for u in sup:
            self.parent[self.root(u)] = idx
        b = (s.i0, s.j0, s.i0 + s.nx, s.j0 + s.ny)
        self.bbox = b if self.bbox is None else (min(self.bbox[0], b[0]), min(self.bbox[1], b[1]),
                                                 max(self.bbox[2], b[2]), max(self.bbox[3], b[3]))
        layer = self.occ.setdefault(s.layer, {})
        for c in s.cells:
            layer[c] = idx

    def bricks(self, rng: np.random.Generator, colors, decimals: int) -> list[Brick]:
        """The structure as released-style bricks: ``<dims>_brick_<i>``, centres rounded to ``decimals``."""
        p = self.profile.stud_pitch
        ox, oy = self.profile.lattice_origin
        out = []
        for i, s in enumerate(self.slots, start=1):
            x = round(ox + (s.i0 + s.nx / 2) * p, decimals) + 0.0  # + 0.0 turns -0.0 into 0.0
            y = round(oy + (s.j0 + s.ny / 2) * p, decimals) + 0.0
            z = round(self.profile.assembly_z + s.layer * self.profile.layer_height, decimals) + 0.0
            dims = self.profile.brick_types[s.type].dims
            out.append(Brick(f"{dims}_brick_{i}", s.type, str(colors[int(rng.integers(len(colors)))]),
                             (x, y, z), (0, 0, s.yaw)))
        return out


#: When the structure is still in pieces, how often a placement must join pieces (ground bricks
#: only connect through bricks above them; without this most draws end disconnected).
BRIDGE_PROBABILITY = 0.6


def draw_shape(rng: np.random.Generator, spec: TierSpec) -> Shape:
    """The task's per-layer counts and largest span, drawn once per task so that rejections
    while placing bricks do not bias them towards easy tasks."""
    counts = spec.shapes.draw(rng)
    return counts, (spec.span.draw(rng) if spec.limit_span and spec.span is not None else None)


def _choose(rng: np.random.Generator, seq):
    return seq[int(rng.integers(len(seq)))]


def _candidates(g: Grid, spec: TierSpec, btype: str, yaw: int, layer: int, min_support: float,
                span: int | None) -> dict[tuple[float, int], list[Slot]]:
    """Valid placements on ``layer`` (>= 1), keyed by (type, support ratio, number of supporters)."""
    below = g.occ.get(layer - 1, {})
    probe = g.make(btype, yaw, layer, 0, 0)
    xs = [c[0] for c in below]
    ys = [c[1] for c in below]
    base = g.slots[0] if g.slots else None
    out: dict[tuple[float, int], list[Slot]] = {}
    for i0 in range(min(xs) - probe.nx + 1, max(xs) + 1):
        for j0 in range(min(ys) - probe.ny + 1, max(ys) + 1):
            s = g.make(btype, yaw, layer, i0, j0)
            if spec.within_base and not s.cells <= base.cells:
                continue
            if spec.centered and spec.same_type and s.cells != base.cells:
                continue
            if not g.fits(s, span):
                continue
            r = g.support(s)
            if r + 1e-9 < min_support:
                continue
            n_sup = len(g.supporters(s))
            if spec.single_supporter and n_sup != 1:
                continue
            out.setdefault((btype, round(r, 6), n_sup), []).append(s)
    return out


def _pick(rng: np.random.Generator, spec: TierSpec, layer: int, cands: dict, g: Grid) -> Slot | None:
    """Draw (type, support ratio, supporters) among the available keys, then a placement."""
    if not cands:
        return None
    if g.components() > 1 and rng.random() < BRIDGE_PROBABILITY:
        bridging = {k: [s for s in ss if len({g.root(u) for u in g.supporters(s)}) > 1] for k, ss in cands.items()}
        bridging = {k: ss for k, ss in bridging.items() if ss}
        if bridging:
            cands = bridging
    dist = spec.support_at(layer)
    key = dist.draw(rng, allowed=set(cands)) if dist is not None else None
    if key is None:  # none of the measured keys is possible here: any valid placement
        key = _choose(rng, sorted(cands))
    pool = cands[key]
    yaw = spec.yaw.draw(rng, allowed={s.yaw for s in pool})
    return _choose(rng, [s for s in pool if s.yaw == yaw])


def sample_structure(rng: np.random.Generator, spec: TierSpec, profile: WorkspaceProfile,
                     params: GeneratorParams, shape: Shape) -> Grid | None:
    """One structure of ``shape`` under the tier's rules, or None if this draw gets stuck."""
    counts, span = shape
    g = Grid(profile, params.center)
    min_support = profile.limits.min_support
    ground = spec.types_at(0)
    for c in range(counts[0]):
        btype = spec.base_type or ground.draw(rng, allowed=set(profile.brick_types))
        yaw = spec.yaw.draw(rng)
        if c == 0:
            off = spec.start_offset_studs
            di, dj = (0, 0) if spec.centered or not off else (int(rng.integers(-off, off + 1)),
                                                              int(rng.integers(-off, off + 1)))
            s = g.centred(btype, yaw, 0, di, dj)
            if not g.fits(s, span):
                return None
        else:
            probe = g.make(btype, yaw, 0, 0, 0)
            i0, j0, i1, j1 = g.bbox
            cands = [g.make(btype, yaw, 0, i, j)
                     for i in range(i0 - probe.nx, i1 + 1) for j in range(j0 - probe.ny, j1 + 1)]
            cands = [s for s in cands if g.fits(s, span) and (not spec.ground_touching or g.touches_same_layer(s))]
            if not cands:
                return None
            s = _choose(rng, cands)
        g.add(s)
    for layer, count in enumerate(counts[1:], start=1):
        types = [g.slots[0].type] if spec.same_type else list(profile.brick_types)
        yaws = [g.slots[0].yaw] if spec.same_yaw else list(spec.yaw.values)
        for _ in range(count):
            # type, support and supporters are drawn jointly (the grid constrains them most), then a
            # yaw among those that realise the draw, then a position
            cands: dict = {}
            for btype in types:
                for yaw in yaws:
                    for key, ss in _candidates(g, spec, btype, yaw, layer, min_support, span).items():
                        cands.setdefault(key, []).extend(ss)
            s = _pick(rng, spec, layer, cands, g)
            if s is None:
                return None
            g.add(s)
    return g
