"""Sample target structures on the stud grid from a tier's measured distributions and rules.

A structure grows layer by layer in grid coordinates: a brick is its type,
yaw (0 or 90), layer and lower-left stud cell. The per-layer brick counts,
the largest extent, the type per layer and the (support ratio, number of
supporters) of each upper brick are drawn from the distributions measured on
the release (the tier's ``generator: measured:`` section of
``wbm_gen/data/tiers/released.yaml``); placements are then uniform among the
lattice positions that realise the draw. A sampler returns None when a draw
paints itself into a corner; the caller draws again with the same generator,
so results stay deterministic.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.profile import WorkspaceProfile
from ..model.task import Brick
from .params import GeneratorParams, TierSpec, brick_key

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
        # per layer, brick index + 1 in every plate cell (0: empty); array index = cell - (imin, jmin)
        self.labels: dict[int, np.ndarray] = {}

    def label(self, layer: int) -> np.ndarray:
        got = self.labels.get(layer)
        if got is None:
            got = self.labels[layer] = np.zeros((self.imax - self.imin, self.jmax - self.jmin), dtype=np.int16)
        return got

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
        self.label(s.layer)[s.i0 - self.imin:s.i0 - self.imin + s.nx, s.j0 - self.jmin:s.j0 - self.jmin + s.ny] = idx + 1

    def keys(self) -> list[str]:
        """Per brick its calibration key (as :func:`wbm_gen.generators.fit.brick_keys` computes it)."""
        return [brick_key(min(s.layer, 2), s.type, self.support(s), len(self.supporters(s))) if s.layer
                else brick_key(0, s.type) for s in self.slots]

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


def _integral(a: np.ndarray) -> np.ndarray:
    """Summed-area table of ``a`` with a zero border: window sums become four lookups."""
    c = np.zeros((a.shape[0] + 1, a.shape[1] + 1), dtype=np.int32)
    np.cumsum(np.cumsum(a, axis=0), axis=1, out=c[1:, 1:])
    return c


def _window(c: np.ndarray, nx: int, ny: int) -> np.ndarray:
    """Sums over every nx x ny window of the table ``c``; result[i, j] is the window with corner (i, j)."""
    return c[nx:, ny:] - c[:-nx, ny:] - c[nx:, :-ny] + c[:-nx, :-ny]


@dataclass
class Candidates:
    """Valid placements on one layer, grouped by (type, support ratio, number of supporters).

    ``groups[key]`` holds chunks (type, yaw, i0s, j0s, bridging): positions as arrays, in
    enumeration order, and whether each placement rests on bricks of more than one component.
    Tuples are only built for the chunk a draw picks from.
    """

    groups: dict[tuple[str, float, int], list[tuple[str, int, np.ndarray, np.ndarray, np.ndarray]]]


def _candidates(g: Grid, spec: TierSpec, types, yaws, layer: int, min_support: float,
                span: int | None) -> Candidates:
    """Every valid placement on ``layer`` (>= 1), computed with summed-area tables over the plate's cells."""
    below = g.labels.get(layer - 1)
    out = Candidates({})
    if below is None or not below.any():
        return out
    base = g.slots[0]
    under = [int(u) for u in np.unique(below[below > 0]) - 1]
    roots: dict[int, list[int]] = {}
    for u in under:
        roots.setdefault(g.root(u), []).append(u)
    t_below = _integral(below > 0)
    t_here = _integral(g.label(layer) > 0)
    t_under = [_integral(below == u + 1) for u in under]
    t_roots = [_integral(np.isin(below, [u + 1 for u in us])) for us in roots.values()] if len(roots) > 1 else []
    t_base = _integral(g.label(0) == 1) if spec.within_base else None
    for btype in types:
        for yaw in yaws:
            nx, ny = g.profile.brick_types[btype].studs
            if yaw % 180 == 90:
                nx, ny = ny, nx
            area = nx * ny
            if nx > below.shape[0] or ny > below.shape[1]:
                continue
            sup = _window(t_below, nx, ny)
            ok = (_window(t_here, nx, ny) == 0) & (sup > 0) & (sup + 1e-9 >= min_support * area)
            if span is not None and g.bbox is not None:
                ok &= _span_ok(g, ok.shape, nx, ny, span)
            if t_base is not None:
                ok &= _window(t_base, nx, ny) == area
            if spec.centered and spec.same_type:
                mask = np.zeros_like(ok)
                a, b = base.i0 - g.imin, base.j0 - g.jmin
                if a < mask.shape[0] and b < mask.shape[1] and (nx, ny) == (base.nx, base.ny):
                    mask[a, b] = True
                ok &= mask
            if not ok.any():
                continue
            n_sup = sum((_window(t, nx, ny) > 0).astype(np.int32) for t in t_under)
            if spec.single_supporter:
                ok &= n_sup == 1
            aa, bb = np.nonzero(ok)
            if not len(aa):
                continue
            n_comp = (sum((_window(t, nx, ny) > 0).astype(np.int32) for t in t_roots)[aa, bb] if t_roots
                      else np.zeros(len(aa), dtype=np.int32))
            sups, nsups = sup[aa, bb], n_sup[aa, bb]
            # group the positions by (support, supporters), keeping their enumeration order
            codes = sups.astype(np.int64) * 64 + nsups
            for code in dict.fromkeys(codes.tolist()):
                sel = codes == code
                key = (btype, round(int(code // 64) / area, 6), int(code % 64))
                out.groups.setdefault(key, []).append(
                    (btype, yaw, aa[sel] + g.imin, bb[sel] + g.jmin, n_comp[sel] > 1))
    return out


def _span_ok(g: Grid, shape: tuple[int, int], nx: int, ny: int, span: int) -> np.ndarray:
    """Positions (array shape ``shape``) whose brick keeps the structure within ``span`` studs."""
    i0, j0, i1, j1 = g.bbox
    ii = np.arange(shape[0])[:, None] + g.imin
    jj = np.arange(shape[1])[None, :] + g.jmin
    return ((np.maximum(i1, ii + nx) - np.minimum(i0, ii) <= span)
            & (np.maximum(j1, jj + ny) - np.minimum(j0, jj) <= span))


def _pick(rng: np.random.Generator, spec: TierSpec, layer: int, cands: Candidates, g: Grid) -> Slot | None:
    """Draw (type, support ratio, supporters) among the available keys, then a yaw, then a placement."""
    groups = cands.groups
    if not groups:
        return None
    if g.components() > 1 and rng.random() < BRIDGE_PROBABILITY:
        bridging = {k: [(t, y, ii[br], jj[br], br[br]) for t, y, ii, jj, br in v if br.any()]
                    for k, v in groups.items()}
        bridging = {k: v for k, v in bridging.items() if v}
        if bridging:
            groups = bridging
    dist = spec.support_at(layer)
    key = dist.draw(rng, allowed=set(groups), weight=spec.weight(min(layer, 2))) if dist is not None else None
    if key is None:  # none of the measured keys is possible here: any valid placement
        key = _choose(rng, sorted(groups))
    pool = groups[key]
    yaw = spec.yaw.draw(rng, allowed={chunk[1] for chunk in pool})
    chunks = [c for c in pool if c[1] == yaw]
    k = int(rng.integers(sum(len(c[2]) for c in chunks)))
    for btype, y, ii, jj, _ in chunks:
        if k < len(ii):
            return g.make(btype, y, layer, int(ii[k]), int(jj[k]))
        k -= len(ii)
    raise AssertionError("unreachable: k is within the pool")


def _ground_candidates(g: Grid, btype: str, yaw: int, span: int | None, touching: bool) -> list[tuple[int, int]]:
    """Positions (i0, j0) on the ground layer near the structure: free, within the span and,
    if ``touching``, sharing an edge with a ground brick; in the order rows i, then j."""
    nx, ny = g.profile.brick_types[btype].studs
    if yaw % 180 == 90:
        nx, ny = ny, nx
    occ = g.label(0) > 0
    ok = _window(_integral(occ), nx, ny) == 0
    if span is not None and g.bbox is not None:
        ok &= _span_ok(g, ok.shape, nx, ny, span)
    if touching:
        near = np.zeros_like(occ)
        near[1:, :] |= occ[:-1, :]
        near[:-1, :] |= occ[1:, :]
        near[:, 1:] |= occ[:, :-1]
        near[:, :-1] |= occ[:, 1:]
        ok &= _window(_integral(near & ~occ), nx, ny) > 0
    # the same neighbourhood of the structure as a loop over its bounding box would visit
    i0, j0, i1, j1 = g.bbox
    ia = np.arange(ok.shape[0])[:, None] + g.imin
    jb = np.arange(ok.shape[1])[None, :] + g.jmin
    ok &= (ia >= i0 - nx) & (ia <= i1) & (jb >= j0 - ny) & (jb <= j1)
    aa, bb = np.nonzero(ok)
    return list(zip((aa + g.imin).tolist(), (bb + g.jmin).tolist()))


def sample_structure(rng: np.random.Generator, spec: TierSpec, profile: WorkspaceProfile,
                     params: GeneratorParams, shape: Shape) -> Grid | None:
    """One structure of ``shape`` under the tier's rules, or None if this draw gets stuck."""
    counts, span = shape
    g = Grid(profile, params.center)
    min_support = profile.limits.min_support
    ground = spec.types_at(0)
    for c in range(counts[0]):
        btype = spec.base_type or ground.draw(rng, allowed=set(profile.brick_types), weight=spec.weight(0))
        yaw = spec.yaw.draw(rng)
        if c == 0:
            off = spec.start_offset_studs
            di, dj = (0, 0) if spec.centered or not off else (int(rng.integers(-off, off + 1)),
                                                              int(rng.integers(-off, off + 1)))
            s = g.centred(btype, yaw, 0, di, dj)
            if not g.fits(s, span):
                return None
        else:
            cands = _ground_candidates(g, btype, yaw, span, spec.ground_touching)
            if not cands:
                return None
            s = g.make(btype, yaw, 0, *_choose(rng, cands))
        g.add(s)
    for layer, count in enumerate(counts[1:], start=1):
        types = [g.slots[0].type] if spec.same_type else list(profile.brick_types)
        yaws = [g.slots[0].yaw] if spec.same_yaw else list(spec.yaw.values)
        for _ in range(count):
            # type, support and supporters are drawn jointly (the grid constrains them most), then a
            # yaw among those that realise the draw, then a position
            s = _pick(rng, spec, layer, _candidates(g, spec, types, yaws, layer, min_support, span), g)
            if s is None:
                return None
            g.add(s)
    return g
