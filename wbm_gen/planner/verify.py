"""Independent plan verifier: replay a plan forward from an empty plate and check every step.

This module deliberately shares no code with the search (``voxel``,
``checks``, ``subassembly``, ``search``): it recomputes every relation from the
model's world geometry (:mod:`wbm_gen.model.geometry`, :mod:`wbm_gen.model.grasp`)
in metres, with pairwise rectangle tests instead of the search's voxel grid and
bitmasks, so a bug in one is unlikely to be mirrored in the other.

Checks per step (forward, bricks placed so far = the plate plus earlier steps):

``identity``   the step names a target brick once, with its type, colour and pose;
``order``      every brick it rests on is already placed (``depends_on`` must list exactly those);
``supported``  it is on layer 0 or rests on some brick;
``top_down``   no placed brick lies above it in any of its stud columns;
``overlap``    its body does not interpenetrate a placed body;
``grasp``      the named grasp exists for the gripper, with that opening and
               approach, and its finger volumes are free of the placed bodies;
``press``      the press location lies on the brick's top face and, for a brick
               above layer 0, is stable under the press model: inside the convex
               hull of the stud rectangles of the layer-0 bricks of the structure
               the brick joins (its stud-connected placed component(s)); under
               ``center`` it must be the footprint centre, under ``supported``
               above the studs it engages, under ``none`` anything on the brick.

An infeasible plan has no steps to replay; for it the verifier confirms the
witness: in the dead-end state, every top-down candidate really fails when
placed last, and the named candidates are exactly those. That confirms the
explanation, not the non-existence of an order (which only a search can show).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Iterable, Sequence

from shapely.geometry import MultiPoint, Point, box

from ..model.geometry import body_box, layer_of, overlap_1d, penetration, stud_rect
from ..model.grasp import blockers, grasps
from ..model.plan import CERTIFIED, PRESS_MODELS, Plan
from ..model.profile import WorkspaceProfile
from ..model.task import Brick, Task

#: How far (m) a plan's numbers (opening, pose) may differ from the recomputed ones.
NUMBER_TOL = 1e-6


@dataclass(frozen=True)
class Violation:
    """One problem found in a plan.

    Attributes:
        step: 1-based step (None for a plan-level problem).
        brick: The brick concerned, if any.
        check: Which check failed (see the module docstring).
        message: What is wrong.
    """

    step: int | None
    brick: str | None
    check: str
    message: str

    def to_dict(self) -> dict[str, Any]:
        return {"step": self.step, "brick": self.brick, "check": self.check, "message": self.message}

    def __str__(self) -> str:
        where = f"step {self.step}" if self.step is not None else "plan"
        who = f" ({self.brick})" if self.brick else ""
        return f"{where}{who}: {self.check}: {self.message}"


@dataclass
class PlanCheck:
    """The verdict on one plan.

    Attributes:
        status: The plan's status.
        press_model: The press model the plan was checked under.
        steps: Steps replayed.
        violations: Every problem found (empty: valid).
        note: Extra information (e.g. what an infeasible plan's check covers).
    """

    status: str
    press_model: str
    steps: int
    violations: list[Violation] = field(default_factory=list)
    note: str | None = None

    @property
    def valid(self) -> bool:
        return not self.violations

    def to_dict(self) -> dict[str, Any]:
        return {"valid": self.valid, "status": self.status, "press_model": self.press_model, "steps": self.steps,
                "violations": [v.to_dict() for v in self.violations], "note": self.note}


class Replay:
    """Forward replay of an assembly on an empty plate, using the model's world geometry.

    Args:
        bricks: The target bricks.
        profile: The workspace profile.
    """

    def __init__(self, bricks: Sequence[Brick], profile: WorkspaceProfile):
        self.bricks = tuple(bricks)
        self.profile = profile
        self.tol = profile.tolerances.contact
        n = len(self.bricks)
        self.rects = [stud_rect(b, profile) for b in self.bricks]
        self.layers = [layer_of(b.pos[2], profile) for b in self.bricks]
        self.bodies = [body_box(b, profile) for b in self.bricks]
        self.grasps = [grasps(b, profile) for b in self.bricks]
        t = self.tol

        def share(a: int, b: int) -> bool:  # stud rectangles overlap with positive area
            ra, rb = self.rects[a], self.rects[b]
            return (overlap_1d(ra.xmin, ra.xmax, rb.xmin, rb.xmax) > t
                    and overlap_1d(ra.ymin, ra.ymax, rb.ymin, rb.ymax) > t)

        self.rests_on = [[q for q in range(n) if q != p and self.layers[q] == self.layers[p] - 1 and share(p, q)]
                         for p in range(n)]
        self.over = [[q for q in range(n) if self.layers[q] > self.layers[p] and share(p, q)] for p in range(n)]
        self.links = [[q for q in range(n) if abs(self.layers[q] - self.layers[p]) == 1 and share(p, q)]
                      for p in range(n)]
        self.placed: list[int] = []
        self._placed_set: set[int] = set()

    def reset(self, placed: Iterable[int] = ()) -> None:
        """Set the placed bricks (in the given order)."""
        self.placed = list(placed)
        self._placed_set = set(self.placed)

    def place(self, p: int) -> None:
        self.placed.append(p)
        self._placed_set.add(p)

    # -- geometry ----------------------------------------------------------------------------

    def joined_ground(self, p: int) -> list[int]:
        """Layer-0 bricks of the placed structure ``p`` joins (its placed stud-connected component(s))."""
        start = [q for q in self.rests_on[p] if q in self._placed_set]
        seen = set(start)
        todo = list(start)
        while todo:
            q = todo.pop()
            for r in self.links[q]:
                if r in self._placed_set and r not in seen:
                    seen.add(r)
                    todo.append(r)
        return sorted(q for q in seen if self.layers[q] == 0)

    def hull(self, ground: Sequence[int]):
        pts = []
        for q in ground:
            r = self.rects[q]
            pts += [(r.xmin, r.ymin), (r.xmax, r.ymin), (r.xmax, r.ymax), (r.xmin, r.ymax)]
        return MultiPoint(pts).convex_hull

    def engaged(self, p: int) -> list:
        """Rectangles of ``p``'s studs that sit on the bricks it rests on."""
        r = self.rects[p]
        out = []
        for q in self.rests_on[p]:
            s = self.rects[q]
            out.append(box(max(r.xmin, s.xmin), max(r.ymin, s.ymin), min(r.xmax, s.xmax), min(r.ymax, s.ymax)))
        return out

    def stable_location(self, p: int, press_model: str) -> tuple[float, float] | None:
        """Some stable press location for ``p`` on the placed structure, or None if there is none."""
        b = self.bricks[p]
        centre = (b.pos[0], b.pos[1])
        if press_model == "none" or self.layers[p] == 0:
            return centre
        ground = self.joined_ground(p)
        if not ground:
            return None
        hull = self.hull(ground)
        if press_model == "center":
            return centre if Point(centre).distance(hull) <= self.tol else None
        for part in self.engaged(p):
            if part.distance(hull) <= self.tol:
                inter = part.intersection(hull)
                pt = inter.representative_point() if not inter.is_empty else part.representative_point()
                return (pt.x, pt.y)
        return None

    # -- the step check ----------------------------------------------------------------------

    def problems(self, p: int, press_model: str, grasp_axis: str | None = None, opening: float | None = None,
                 approach: Sequence[float] | None = None,
                 press_location: Sequence[float] | None = None) -> list[tuple[str, str]]:
        """Why placing ``p`` now would be wrong, as ``(check, message)`` pairs (empty: fine).

        With ``grasp_axis`` None any free grasp will do; with ``press_location``
        None any stable location will do (the brute-force form of the check).
        """
        out: list[tuple[str, str]] = []
        bricks = self.bricks
        name = lambda q: bricks[q].name  # noqa: E731
        layer = self.layers[p]
        if layer < 0:
            out.append(("supported", f"layer {layer} is below the plate"))
        elif layer > 0 and not self.rests_on[p]:
            out.append(("supported", f"rests on nothing on layer {layer}"))
        missing = [q for q in self.rests_on[p] if q not in self._placed_set]
        if missing:
            out.append(("order", "placed before the brick(s) it rests on: " + ", ".join(map(name, missing))))
        over = [q for q in self.over[p] if q in self._placed_set]
        if over:
            out.append(("top_down", "placed below already placed " + ", ".join(map(name, over))))
        hit = [q for q in self.placed if penetration(self.bodies[p], self.bodies[q]) > self.tol]
        if hit:
            out.append(("overlap", "its body intersects placed " + ", ".join(map(name, hit))))
        # grasp
        others = [(q, self.bodies[q]) for q in self.placed]
        if grasp_axis is None:
            if not any(not blockers(g, others, self.tol) for g in self.grasps[p]):
                detail = "; ".join(f"{g.axis} by {', '.join(map(name, blockers(g, others, self.tol)))}"
                                   for g in self.grasps[p]) or "no grasp fits the gripper opening"
                out.append(("grasp", "every grasp is blocked: " + detail))
        else:
            match = [g for g in self.grasps[p] if g.axis == grasp_axis]
            if not match:
                out.append(("grasp", f"no {grasp_axis!r} grasp fits the gripper for this brick"))
            else:
                g = match[0]
                if opening is not None and abs(opening - g.opening) > NUMBER_TOL:
                    out.append(("grasp", f"opening {opening} differs from the grasp's {g.opening:.6f}"))
                if approach is not None and any(abs(a - b) > NUMBER_TOL for a, b in zip(approach, g.approach)):
                    out.append(("grasp", f"approach {list(approach)} is not the predefined {list(g.approach)}"))
                blk = blockers(g, others, self.tol)
                if blk:
                    out.append(("grasp", f"{grasp_axis} grasp blocked by " + ", ".join(map(name, blk))))
        # press
        if press_location is None:
            if (not missing and (layer == 0 or (layer > 0 and self.rests_on[p]))
                    and self.stable_location(p, press_model) is None):
                out.append(("press", self._press_why(p, press_model)))
        else:
            out += [("press", m) for m in self._press_location_problems(p, press_model, press_location)]
        return out

    def _press_why(self, p: int, press_model: str) -> str:
        ground = self.joined_ground(p)
        if not ground:
            return "the structure it joins does not touch the plate"
        what = "footprint centre" if press_model == "center" else "engaged studs"
        return f"{what} outside the support polygon of " + ", ".join(self.bricks[q].name for q in ground)

    def _press_location_problems(self, p: int, press_model: str, loc: Sequence[float]) -> list[str]:
        b = self.bricks[p]
        r = self.rects[p]
        x, y, z = loc
        out = []
        pt = Point(x, y)
        if pt.distance(box(r.xmin, r.ymin, r.xmax, r.ymax)) > self.tol:
            out.append(f"press location ({x:.4f}, {y:.4f}) is not on the brick")
        top = b.pos[2] + self.profile.layer_height
        if abs(z - top) > self.profile.tolerances.layer:
            out.append(f"press height {z:.4f} is not the brick's top face {top:.4f}")
        if press_model == "center" and math.hypot(x - b.pos[0], y - b.pos[1]) > self.tol:
            out.append(f"press location ({x:.4f}, {y:.4f}) is not the footprint centre under the center model")
        if press_model == "none" or self.layers[p] <= 0 or not self.rests_on[p]:
            return out
        if any(q not in self._placed_set for q in self.rests_on[p]):
            return out  # already reported as an order violation
        ground = self.joined_ground(p)
        if not ground:
            out.append("the structure it joins does not touch the plate")
            return out
        if press_model == "supported" and min(part.distance(pt) for part in self.engaged(p)) > self.tol:
            out.append(f"press location ({x:.4f}, {y:.4f}) is not above the studs it engages")
        if pt.distance(self.hull(ground)) > self.tol:
            out.append(f"press location ({x:.4f}, {y:.4f}) is outside the support polygon of "
                       + ", ".join(self.bricks[q].name for q in ground))
        return out


def order_problems(task: Task, order: Sequence[str], profile: WorkspaceProfile,
                   press_model: str) -> list[Violation]:
    """Violations of an assembly order given only by brick names (any free grasp, any stable press).

    The brute-force form of the verifier: each step may use any grasp and press
    location that works.
    """
    index = {b.name: i for i, b in enumerate(task.blocks)}
    rp = Replay(task.blocks, profile)
    out = []
    for n_step, nm in enumerate(order, start=1):
        p = index[nm]
        out += [Violation(n_step, nm, c, m) for c, m in rp.problems(p, press_model)]
        rp.place(p)
    return out


def _check_steps(task: Task, plan: Plan, profile: WorkspaceProfile, press_model: str) -> list[Violation]:
    bricks = task.blocks
    index = {b.name: i for i, b in enumerate(bricks)}
    rp = Replay(bricks, profile)
    out: list[Violation] = []
    used: set[str] = set()
    for k, st in enumerate(plan.steps, start=1):
        bad = lambda check, msg: out.append(Violation(k, st.name, check, msg))  # noqa: E731
        if st.step != k:
            bad("identity", f"step number {st.step}, expected {k}")
        if st.name not in index:
            bad("identity", "not a brick of the task")
            continue
        if st.name in used:
            bad("identity", "placed a second time")
            continue
        used.add(st.name)
        p = index[st.name]
        b = bricks[p]
        if st.type != b.type:
            bad("identity", f"type {st.type!r}, the task says {b.type!r}")
        if st.color != b.color:
            bad("identity", f"colour {st.color!r}, the task says {b.color!r}")
        if any(abs(a - c) > NUMBER_TOL for a, c in zip(st.pos, b.pos)):
            bad("identity", f"pos {list(st.pos)} is not the target {list(b.pos)}")
        if any(abs(a - c) > NUMBER_TOL for a, c in zip(st.rotation, b.rotation)):
            bad("identity", f"rotation {list(st.rotation)} is not the target {list(b.rotation)}")
        if st.layer != rp.layers[p]:
            bad("identity", f"layer {st.layer}, the target is on layer {rp.layers[p]}")
        deps = sorted(bricks[q].name for q in rp.rests_on[p])
        if sorted(st.depends_on) != deps:
            bad("order", f"depends_on {sorted(st.depends_on)} but it rests on {deps}")
        for check, msg in rp.problems(p, press_model, st.grasp.axis, st.grasp.opening, st.grasp.approach,
                                      st.press_location):
            bad(check, msg)
        rp.place(p)
    missing = [b.name for b in bricks if b.name not in used]
    if missing:
        out.append(Violation(None, None, "identity", "bricks never placed: " + ", ".join(missing)))
    return out


def _check_witness(task: Task, plan: Plan, profile: WorkspaceProfile, press_model: str) -> list[Violation]:
    reason = plan.reason
    bricks = task.blocks
    index = {b.name: i for i, b in enumerate(bricks)}
    out: list[Violation] = []
    if plan.steps:
        out.append(Violation(None, None, "status", "an infeasible plan must not have steps"))
    unknown = sorted({nm for nm in (*reason.dead_end, *reason.never_placed, *reason.blocking,
                                    *(c.brick for c in reason.candidates)) if nm not in index})
    if unknown:
        out.append(Violation(None, None, "identity", "reason names bricks not in the task: " + ", ".join(unknown)))
        return out
    rp = Replay(bricks, profile)
    if reason.check == "overlap":
        ids = [index[nm] for nm in reason.blocking]
        if not any(penetration(rp.bodies[a], rp.bodies[b]) > rp.tol for a in ids for b in ids if a < b):
            out.append(Violation(None, None, "reason", "the bricks named do not overlap"))
        return out
    if reason.check == "below_plate":
        if not all(rp.layers[index[nm]] < 0 for nm in reason.blocking):
            out.append(Violation(None, None, "reason", "a brick named is not below the plate"))
        return out
    dead = {index[nm] for nm in reason.dead_end}
    if not dead:
        out.append(Violation(None, None, "reason", "the witness state is empty"))
        return out
    cands = sorted(p for p in dead if not any(q in dead for q in rp.over[p]))
    named = sorted(index[c.brick] for c in reason.candidates)
    if named != cands:
        out.append(Violation(None, None, "reason", "the witness candidates are "
                             + ", ".join(bricks[p].name for p in cands) + ", not those named"))
    for p in cands:
        rp.reset(sorted(dead - {p}))
        if not rp.problems(p, press_model):
            out.append(Violation(None, bricks[p].name, "reason",
                                 "can be placed last into the witness state, so it is no dead end"))
    return out


def check_plan(task: Task, plan: Plan, profile: WorkspaceProfile | None = None,
               press_model: str | None = None) -> PlanCheck:
    """Verify a plan against its task by forward replay (see the module docstring).

    Args:
        task: The task the plan claims to solve (only ``blocks`` is used).
        plan: The plan.
        profile: Workspace profile (default: the shipped one).
        press_model: Check under this press model instead of the plan's.

    Returns:
        A :class:`PlanCheck`; ``valid`` when no violation was found.
    """
    from ..model.profile import load_profile

    prof = profile or load_profile()
    model = press_model or plan.press_model
    if model not in PRESS_MODELS:
        from ..model.errors import UsageError

        raise UsageError(f"unknown press model {model!r}; choose one of {', '.join(PRESS_MODELS)}")
    out: list[Violation] = []
    sha = task.blocks_sha256()
    if plan.blocks_sha256 != sha:
        out.append(Violation(None, None, "task", f"the plan solves blocks with sha256 {plan.blocks_sha256[:12]}..., "
                                                 f"this task's is {sha[:12]}..."))
    if plan.n_bricks != len(task.blocks):
        out.append(Violation(None, None, "task", f"the plan is for {plan.n_bricks} bricks, the task has "
                                                 f"{len(task.blocks)}"))
    note = None
    if plan.status == CERTIFIED:
        out += _check_steps(task, plan, prof, model)
    else:
        out += _check_witness(task, plan, prof, model)
        note = ("infeasible plan: the dead-end witness was checked; that no order exists is the "
                "solver's claim (re-run 'wbm-gen solve' to reproduce it)")
    return PlanCheck(status=plan.status, press_model=model, steps=len(plan.steps), violations=out, note=note)
