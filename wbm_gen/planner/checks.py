"""The ABD feasibility checks: top-down candidates, grasp reachability, press stability.

Disassembly semantics (assembly order is the reverse of removal). Removing
brick ``p`` from state ``S`` is allowed when all of these hold, and each is
exactly the forward condition for pressing ``p`` onto the structure ``S \\ {p}``:

``top_down``
    No brick of ``S`` lies above ``p`` in any of its stud columns (forward: ``p`` is
    never placed below an already placed brick). Bricks ``p`` rests on are
    automatically still present, since ``p`` is above them.
``supported``
    ``p`` is on layer 0 (the plate) or rests on at least one brick (forward: a
    brick is never placed in mid-air). Only a malformed target fails this.
``reachable``
    At least one predefined grasp of the profile's gripper
    (:func:`wbm_gen.model.grasp.grasps`) has both finger volumes free of every
    *other* brick of ``S`` (body boxes, tolerance ``tolerances.contact``). The
    fingers come down from above beside the brick, so the volumes reach from the
    grip height up without bound.
``press_stable``
    Forward, ``p`` is pressed onto the *structure it joins*: the stud-connected
    component(s) of ``S \\ {p}`` that ``p`` rests on. Its support polygon is the
    convex hull (shapely) of the stud rectangles of that structure's layer-0
    bricks. The press is stable when the press location projects into the
    polygon (boundary included, within ``tolerances.contact``):

    * ``center``: the press location is the footprint centre of ``p`` (the literal
      reading of the paper);
    * ``supported``: the press location may be any point above the studs ``p``
      engages (its cells that sit on a brick below), so the check is that this
      region meets the polygon (what a careful robot does);
    * ``none``: no check.

    A layer-0 brick is pressed straight onto the plate, which is always stable,
    so it is never checked. The polygon uses stud rectangles, not the bodies
    (0.2 mm smaller): the stud grid is the model's resolution, and a press right
    over the outer edge of the ground bricks is on the boundary, not outside it.

Geometry is computed in grid units (1 = one stud pitch, origin at the lattice
origin), where every corner and centre is an exact half-integer.
"""

from __future__ import annotations

from typing import Iterable

from shapely.geometry import MultiPoint, Point, box
from shapely.geometry.base import BaseGeometry
from shapely.ops import nearest_points, unary_union

from ..model.plan import DEFAULT_PRESS_MODEL, CandidateFailure, PRESS_MODELS
from .voxel import Structure, VoxelState, bits, names_of

#: The press model used when none is given; see ``wbm_gen.planner`` for why.


def check_press_model(model: str) -> str:
    """Return ``model`` if it is a known press model.

    Raises:
        UsageError: it is not one of :data:`wbm_gen.model.plan.PRESS_MODELS`.
    """
    if model not in PRESS_MODELS:
        from ..model.errors import UsageError

        raise UsageError(f"unknown press model {model!r}; choose one of {', '.join(PRESS_MODELS)}")
    return model


class Checker:
    """The checks for one :class:`Structure` and press model, with caches keyed by bitmasks.

    Press stability depends only on the layer-0 bricks of the structure ``p``
    joins, so results are cached per ``(p, ground mask)`` and hulls per ground mask.
    """

    def __init__(self, structure: Structure, press_model: str = DEFAULT_PRESS_MODEL):
        self.structure = structure
        self.press_model = check_press_model(press_model)
        prof = structure.profile
        self.tol = prof.tolerances.contact / prof.stud_pitch
        self._hulls: dict[int, BaseGeometry] = {}
        self._press: dict[tuple[int, int], bool] = {}
        self._regions: dict[int, BaseGeometry] = {}
        self._parts: dict[int, list[BaseGeometry]] = {}
        s = structure
        self._rects = []
        for cc in s.cells:
            if cc:
                self._rects.append((min(i for i, _ in cc), min(j for _, j in cc),
                                    max(i for i, _ in cc) + 1, max(j for _, j in cc) + 1))
            else:  # pragma: no cover - every catalog type has studs
                self._rects.append((0, 0, 0, 0))

    # -- geometry in grid units ------------------------------------------------------------

    def centre(self, p: int) -> tuple[float, float]:
        """Footprint centre of brick ``p`` in grid units."""
        x0, y0, x1, y1 = self._rects[p]
        return (x0 + x1) / 2, (y0 + y1) / 2

    def hull(self, ground: int) -> BaseGeometry:
        """Convex hull of the stud rectangles of the bricks in ``ground``."""
        h = self._hulls.get(ground)
        if h is None:
            pts = []
            for q in bits(ground):
                x0, y0, x1, y1 = self._rects[q]
                pts += [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
            h = MultiPoint(pts).convex_hull
            self._hulls[ground] = h
        return h

    def region_parts(self, p: int) -> list[BaseGeometry]:
        """The press region of ``p`` as rectangles: its stud rectangle cut with each supporter's."""
        r = self._parts.get(p)
        if r is None:
            x0, y0, x1, y1 = self._rects[p]
            r = []
            for q in bits(self.structure.supporters[p]):
                a0, b0, a1, b1 = self._rects[q]
                r.append(box(max(x0, a0), max(y0, b0), min(x1, a1), min(y1, b1)))
            self._parts[p] = r
        return r

    def region(self, p: int) -> BaseGeometry:
        """Union of the stud cells of ``p`` that sit on a brick below (its press region)."""
        r = self._regions.get(p)
        if r is None:
            r = unary_union(self.region_parts(p))
            self._regions[p] = r
        return r

    # -- the checks ------------------------------------------------------------------------

    def candidates(self, state: int) -> int:
        """Mask of the top-down candidates of ``state``: bricks nothing in ``state`` lies above."""
        above = self.structure.above
        out = 0
        for p in bits(state):
            if not above[p] & state:
                out |= 1 << p
        return out

    def supported(self, p: int) -> bool:
        """Whether ``p`` is on the plate or rests on some brick (its supporters are present whenever it is)."""
        s = self.structure
        return s.layers[p] == 0 or bool(s.supporters[p])

    def free_grasp(self, p: int, state: int) -> int:
        """Index (into ``structure.grasp_masks[p]``) of the first grasp free in ``state``, or -1."""
        for gi, (_, m) in enumerate(self.structure.grasp_masks[p]):
            if not m & state:
                return gi
        return -1

    def joined_ground(self, p: int, rest: int) -> int:
        """Layer-0 bricks of the structure ``p`` joins when pressed onto ``rest``."""
        s = self.structure
        return s.component(s.supporters[p] & rest, rest) & s.ground

    def press_stable(self, p: int, rest: int) -> bool:
        """Whether pressing ``p`` onto the structure ``rest`` (``p`` not in it) is stable."""
        s = self.structure
        if self.press_model == "none" or s.layers[p] == 0:
            return True
        ground = self.joined_ground(p, rest)
        if not ground:
            return False  # the structure it joins does not touch the plate
        key = (p, ground)
        ok = self._press.get(key)
        if ok is None:
            hull = self.hull(ground)
            if self.press_model == "center":
                ok = Point(self.centre(p)).distance(hull) <= self.tol
            else:
                # the union of rectangles meets the hull iff one of them does; no union needed
                ok = any(part.distance(hull) <= self.tol for part in self.region_parts(p))
            self._press[key] = ok
        return ok

    def passes(self, p: int, state: int) -> bool:
        """Whether ``p`` (a top-down candidate of ``state``) may be removed from ``state``."""
        return (self.supported(p) and self.free_grasp(p, state & ~(1 << p)) >= 0
                and self.press_stable(p, state & ~(1 << p)))

    def passing(self, state: int) -> list[int]:
        """The candidates of ``state`` that pass every check, highest layer first, then by index."""
        layers = self.structure.layers
        cand = [p for p in bits(self.candidates(state)) if self.passes(p, state)]
        cand.sort(key=lambda p: (-layers[p], p))
        return cand

    # -- explanations ----------------------------------------------------------------------

    def failure(self, p: int, state: int) -> CandidateFailure:
        """Which checks candidate ``p`` of ``state`` fails, with blockers and a one-line detail."""
        s = self.structure
        rest = state & ~(1 << p)
        names = s.names
        fails, details = [], []
        blockers: dict[str, tuple[str, ...]] = {}
        if not self.supported(p):
            fails.append("supported")
            details.append(f"rests on nothing on layer {s.layers[p]}")
        if self.free_grasp(p, rest) < 0:
            fails.append("reachable")
            if not s.grasp_masks[p]:
                details.append("no grasp fits the gripper opening")
            for g, m in s.grasp_masks[p]:
                blockers[g.axis] = names_of(m & rest, names)
            if blockers:
                details.append("grasps blocked: " + "; ".join(f"{a} by {', '.join(v)}" for a, v in blockers.items()))
        if self.supported(p) and not self.press_stable(p, rest):
            fails.append("press_stable")
            ground = self.joined_ground(p, rest)
            if not ground:
                details.append("the structure it would join does not touch the plate")
            else:
                what = "footprint centre" if self.press_model == "center" else "engaged studs"
                details.append(f"{what} outside the support polygon of {', '.join(names_of(ground, names))}")
        return CandidateFailure(brick=names[p], fails=tuple(fails), blockers=blockers, detail="; ".join(details))

    # -- press location --------------------------------------------------------------------

    def press_point(self, p: int, rest: int) -> tuple[float, float]:
        """Press location of ``p`` pressed onto ``rest``, in grid units.

        The footprint centre, except under ``supported`` when the centre is not
        itself stable: then the point of (press region within the support
        polygon) nearest to the centre.
        """
        c = self.centre(p)
        s = self.structure
        if self.press_model != "supported" or s.layers[p] == 0:
            return c
        ground = self.joined_ground(p, rest)
        hull = self.hull(ground) if ground else None
        if hull is None:
            return c
        on_studs = any(part.bounds[0] <= c[0] <= part.bounds[2] and part.bounds[1] <= c[1] <= part.bounds[3]
                       for part in self.region_parts(p))
        cp = Point(c)
        if on_studs and cp.distance(hull) <= self.tol:
            return c
        region = self.region(p)
        inter = region.intersection(hull)
        # touching within the tolerance but not exactly: take the region point nearest the polygon
        pt = nearest_points(region, hull)[0] if inter.is_empty else nearest_points(inter, cp)[0]
        return pt.x, pt.y

    def to_world(self, uv: tuple[float, float]) -> tuple[float, float]:
        """Grid units -> world (x, y) metres."""
        prof = self.structure.profile
        ox, oy = prof.lattice_origin
        return ox + uv[0] * prof.stud_pitch, oy + uv[1] * prof.stud_pitch


# ----------------------------------------------------------------------------- state API


def top_down_candidates(state: VoxelState) -> list[int]:
    """Bricks of ``state`` that nothing in ``state`` lies above (removal candidates)."""
    return list(bits(Checker(state.structure, "none").candidates(state.mask)))


def reachable(p: int, state: VoxelState):
    """The first predefined grasp of brick ``p`` whose fingers are free in ``state``, or None.

    Returns:
        A :class:`wbm_gen.model.grasp.Grasp`, or None if every grasp is blocked.
    """
    gi = Checker(state.structure, "none").free_grasp(p, state.mask & ~(1 << p))
    return None if gi < 0 else state.structure.grasp_masks[p][gi][0]


def press_stable(p: int, state: VoxelState, press_model: str = DEFAULT_PRESS_MODEL) -> bool:
    """Whether removing ``p`` from ``state`` leaves a structure ``p`` can later be pressed onto stably."""
    return Checker(state.structure, press_model).press_stable(p, state.mask & ~(1 << p))


def failures(state: VoxelState, press_model: str = DEFAULT_PRESS_MODEL,
             bricks: Iterable[int] | None = None) -> list[CandidateFailure]:
    """For each top-down candidate of ``state`` (or of ``bricks``) that fails, which checks it fails."""
    ch = Checker(state.structure, press_model)
    cand = ch.candidates(state.mask)
    chosen = bits(cand) if bricks is None else (p for p in bricks if cand >> p & 1)
    return [ch.failure(p, state.mask) for p in chosen if not ch.passes(p, state.mask)]
