"""Exhaustive memoised ABD search: certify a task, count its orders, explain infeasibility.

The search is Algorithm 1 of the paper over bitmask states (bit ``p`` set =
brick ``p`` still in the structure), with three additions that keep it exact
and fast:

* memoisation on the set of bricks still present, so every state is expanded
  at most once and "infeasible" means no removal order passes the checks;
* sub-assembly splitting (:mod:`wbm_gen.planner.subassembly`): a state made of
  independent parts is feasible iff each part is;
* a sound dead-state test, run on a state once its first child has failed: a
  relaxed removal closure in which top-down, grasp and support are evaluated as
  usual (removing bricks only ever helps them) and press stability for ``p`` in
  the largest sub-state where ``p`` can be removed (``S`` minus the bricks above
  ``p``; a smaller structure only shrinks the support polygon). If some brick
  survives the closure, no removal order of ``S`` exists.

Difficulty measures (``count_orders=True``, up to ``max_count_bricks`` bricks):

* ``orders``: the exact number of feasible assembly orders, by DP over subsets
  (Python ints), with sub-assemblies combined by multinomial interleaving;
* ``mean_branching``: over the states that lie on at least one feasible order
  (reachable from the target by passing removals, and from which the empty
  state is reachable), the mean number of removals that keep the state on a
  feasible order; the empty state is excluded;
* ``orders_per_brick``: ``orders ** (1 / n)``, the geometric-mean number of
  choices per step (``10 ** (orders_log10 / n)``).

Infeasibility witness: all states reachable from the target by passing
removals are explored (up to ``witness_budget`` states). The witness is a
smallest reachable state in which no candidate passes (ties: the smallest
sorted tuple of brick indices), with each candidate and the checks it fails.
``never_placed`` are the bricks removed in no reachable state, i.e. bricks that
no build from which the target can still be completed can ever place;
``blocking`` are those of them that are top-down candidates in some reachable
state, i.e. they are exposed yet fail a check every time (the cause; the rest
of ``never_placed`` lies under them). Past the budget the witness is marked
``exhaustive: false``: ``never_placed`` are then the bricks the relaxed closure
cannot remove (provably never placed, possibly not all of them), ``blocking``
those of them exposed in the closure's end state, and the dead end is the one
a greedy dive reaches (reachable, not necessarily smallest).
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass

from .. import __version__
from ..model.plan import (CERTIFIED, INFEASIBLE, InfeasibleReason, OrderStats, Plan, PlanGrasp, PlanStep)
from ..model.profile import WorkspaceProfile
from ..model.task import Task
from .checks import DEFAULT_PRESS_MODEL, Checker
from .subassembly import interaction_masks, subassemblies
from .voxel import Structure, bits, names_of

SOLVER_NAME = "wbm-gen-abd"
#: Order counting is exponential in the worst case; beyond this many bricks it is refused.
MAX_COUNT_BRICKS = 20
#: States the infeasibility-witness exploration may visit (about 50 us each); beyond it the witness
#: falls back on the relaxed closure and is marked ``exhaustive: false``. The verdict never depends on it.
WITNESS_BUDGET = 5_000
#: States the branching statistics may enumerate.
BRANCHING_BUDGET = 200_000
#: Larger targets are refused: the recursive search would need a deep stack.
MAX_BRICKS = 300


@dataclass
class SearchResult:
    """The raw outcome of a search (brick indices, before names are attached).

    Attributes:
        feasible: Whether some removal order passes every check.
        removal: A removal order (brick indices), when feasible.
        states: Distinct states the certifying search expanded.
    """

    feasible: bool
    removal: tuple[int, ...]
    states: int


class Search:
    """The memoised search over one structure and press model."""

    def __init__(self, structure: Structure, press_model: str = DEFAULT_PRESS_MODEL):
        self.structure = structure
        self.checker = Checker(structure, press_model)
        self.inter = interaction_masks(structure)
        self._feasible: dict[int, bool] = {}
        self._choice: dict[int, int | list[int]] = {}
        self._count: dict[int, int] = {}

    # -- feasibility -----------------------------------------------------------------------

    def feasible(self, state: int) -> bool:
        """Whether ``state`` can be disassembled completely (memoised)."""
        if not state:
            return True
        known = self._feasible.get(state)
        if known is not None:
            return known
        parts = subassemblies(state, self.inter)
        if len(parts) > 1:
            ok = all(self.feasible(a) for a in parts)
            if ok:
                self._choice[state] = parts
            self._feasible[state] = ok
            return ok
        ok = False
        for n_tried, p in enumerate(self.checker.passing(state)):
            if n_tried == 1 and not self.closure_ok(state):
                break  # the first child failed and the state is provably dead: skip the rest
            if self.feasible(state & ~(1 << p)):
                self._choice[state] = p
                ok = True
                break
        self._feasible[state] = ok
        return ok

    def closure_ok(self, state: int) -> bool:
        """Sound necessary condition for feasibility (see the module docstring)."""
        return not self.closure_left(state)

    def closure_left(self, state: int) -> int:
        """Bricks of ``state`` that the relaxed removal closure cannot remove (provably never removable)."""
        s = self.structure
        ch = self.checker
        press_max = {}
        alive = state
        changed = True
        while changed and alive:
            changed = False
            for p in bits(alive):
                if s.above[p] & alive or not ch.supported(p):
                    continue
                if ch.free_grasp(p, alive & ~(1 << p)) < 0:
                    continue
                ok = press_max.get(p)
                if ok is None:
                    ok = press_max[p] = ch.press_stable(p, state & ~s.above[p] & ~(1 << p))
                if not ok:
                    continue
                alive &= ~(1 << p)
                changed = True
        return alive

    def removal_order(self, state: int) -> list[int]:
        """A removal order of a feasible ``state`` (reconstructed from the memo)."""
        out: list[int] = []
        stack = [state]
        while stack:
            st = stack.pop()
            while st:
                c = self._choice[st]
                if isinstance(c, list):
                    stack.extend(reversed(c[1:]))
                    st = c[0]
                    continue
                out.append(c)
                st &= ~(1 << c)
        return out

    def run(self) -> SearchResult:
        """Search from the finished target."""
        full = self.structure.full
        ok = self.feasible(full)
        return SearchResult(ok, tuple(self.removal_order(full)) if ok else (), len(self._feasible))

    # -- counting --------------------------------------------------------------------------

    def count(self, state: int) -> int:
        """Number of removal orders of ``state`` that pass every check (memoised DP)."""
        if not state:
            return 1
        c = self._count.get(state)
        if c is not None:
            return c
        if not self.feasible(state):
            c = 0
        else:
            parts = subassemblies(state, self.inter)
            if len(parts) > 1:
                c = 1
                left = state.bit_count()
                for a in parts:
                    k = a.bit_count()
                    c *= math.comb(left, k) * self.count(a)
                    left -= k
            else:
                c = sum(self.count(state & ~(1 << p)) for p in self.checker.passing(state))
        self._count[state] = c
        return c

    def branching(self, budget: int = BRANCHING_BUDGET) -> float | None:
        """Mean feasible branching over the states on feasible orders; None beyond ``budget`` states."""
        full = self.structure.full
        if not self.feasible(full):
            return None
        seen = {full}
        frontier = [full]
        degrees = 0
        n_states = 0
        while frontier:
            nxt = []
            for st in frontier:
                if not st:
                    continue
                n_states += 1
                for p in self.checker.passing(st):
                    child = st & ~(1 << p)
                    if self.feasible(child):
                        degrees += 1
                        if child not in seen:
                            seen.add(child)
                            nxt.append(child)
                            if len(seen) > budget:
                                return None
            frontier = nxt
        return degrees / n_states if n_states else 0.0

    # -- infeasibility witness -------------------------------------------------------------

    def witness(self, budget: int = WITNESS_BUDGET) -> InfeasibleReason:
        """Explain why the target cannot be disassembled (see the module docstring).

        The reachable states are explored per sub-assembly: the states reachable
        from a state made of independent parts are exactly the unions of states
        reachable from each part, a union is a dead end iff every part is dead or
        empty, so a smallest dead end is the union of each part's smallest
        dead-or-empty state (ties broken per part by the smallest sorted tuple).
        """
        s = self.structure
        ch = self.checker
        names = s.names
        full = s.full
        memo: dict[int, tuple[int, int, tuple[int, tuple[int, ...]]]] = {}
        empty_key = (0, ())

        def info(st: int) -> tuple[int, int, tuple[int, tuple[int, ...]]]:
            """(removed mask, exposed mask, smallest dead-or-empty reachable state) of ``st``."""
            if not st:
                return 0, 0, empty_key
            got = memo.get(st)
            if got is not None:
                return got
            if len(memo) >= budget:
                raise _BudgetExceeded
            parts = subassemblies(st, self.inter)
            if len(parts) > 1:
                removed = exposed = 0
                cells: list[int] = []
                for a in parts:
                    r, e, (_, tup) = info(a)
                    removed |= r
                    exposed |= e
                    cells += tup
                res = (removed, exposed, (len(cells), tuple(sorted(cells))))
            else:
                exposed = ch.candidates(st)
                removed = 0
                passing = [p for p in bits(exposed) if ch.passes(p, st)]
                best = None if passing else (st.bit_count(), tuple(bits(st)))
                for p in passing:
                    r, e, b = info(st & ~(1 << p))
                    removed |= r | (1 << p)
                    exposed |= e
                    if best is None or b < best:
                        best = b
                res = (removed, exposed, best)
            memo[st] = res
            return res

        old = sys.getrecursionlimit()
        sys.setrecursionlimit(max(old, 4 * s.n + 200))
        try:
            removed, exposed, (_, dead_tuple) = info(full)
            exhaustive = True
            never = full & ~removed
            blocking = never & exposed
        except _BudgetExceeded:
            # fall back on the relaxed closure, whose survivors are provably never removable, and on a
            # greedy dive for a reachable (not necessarily smallest) dead end
            exhaustive = False
            never = self.closure_left(full)
            blocking = ch.candidates(never)
            st = full
            while True:
                passing = ch.passing(st)
                if not passing:
                    break
                st &= ~(1 << passing[0])
            dead_tuple = tuple(bits(st))
        finally:
            sys.setrecursionlimit(old)
        dead = 0
        for p in dead_tuple:
            dead |= 1 << p
        cands = [ch.failure(p, dead) for p in bits(ch.candidates(dead))]
        msg = (f"no removal order passes the checks; {blocking.bit_count()} brick(s) can never be placed: "
               f"{', '.join(names_of(blocking, names))}")
        return InfeasibleReason(check="search", message=msg, dead_end=names_of(dead, names),
                                candidates=tuple(cands), never_placed=names_of(never, names),
                                blocking=names_of(blocking, names), exhaustive=exhaustive,
                                states_explored=len(memo))


class _BudgetExceeded(Exception):
    """The witness exploration hit its state budget."""


# ----------------------------------------------------------------------------- public API


def precheck(structure: Structure) -> InfeasibleReason | None:
    """Targets no order can build for a reason outside the search: overlapping bricks, bricks below the plate."""
    names = structure.names
    if structure.overlaps:
        pairs = "; ".join(f"{names[a]} and {names[b]}" for a, b in structure.overlaps)
        involved = sorted({i for pr in structure.overlaps for i in pr})
        return InfeasibleReason(check="overlap", message=f"bricks share a stud cell on the same layer: {pairs}",
                                never_placed=tuple(names[i] for i in involved),
                                blocking=tuple(names[i] for i in involved), states_explored=0)
    below = [p for p, k in enumerate(structure.layers) if k < 0]
    if below:
        nm = tuple(names[p] for p in below)
        return InfeasibleReason(check="below_plate", message=f"bricks below the plate: {', '.join(nm)}",
                                never_placed=nm, blocking=nm, states_explored=0)
    return None


def _r7(v: float) -> float:
    # 0.1 um rounding keeps float noise (3 * 0.016 = 0.048000000000000001) out of plan files
    return round(v, 7) + 0.0


def assembly_steps(structure: Structure, checker: Checker, assembly: list[int]) -> tuple[PlanStep, ...]:
    """Plan steps for an assembly order (brick indices) that passes every check."""
    s = structure
    prof = s.profile
    names = s.names
    placed = 0
    steps = []
    for n_step, p in enumerate(assembly, start=1):
        b = s.bricks[p]
        gi = checker.free_grasp(p, placed)
        g = s.grasp_masks[p][gi][0]
        x, y = checker.to_world(checker.press_point(p, placed))
        z_top = b.pos[2] + prof.layer_height
        steps.append(PlanStep(step=n_step, name=b.name, type=b.type, color=b.color, pos=tuple(b.pos),
                              rotation=tuple(b.rotation), layer=s.layers[p],
                              grasp=PlanGrasp(g.axis, _r7(g.opening), tuple(float(c) + 0.0 for c in g.approach)),
                              press_location=(_r7(x), _r7(y), _r7(z_top)),
                              depends_on=names_of(s.supporters[p], names)))
        placed |= 1 << p
    return tuple(steps)


def order_stats(search: Search, n: int, states: int, count_orders: bool,
                max_count_bricks: int = MAX_COUNT_BRICKS) -> OrderStats:
    """The difficulty measures of a searched task (see the module docstring)."""
    if not count_orders:
        return OrderStats(states_explored=states)
    if n > max_count_bricks:
        return OrderStats(states_explored=states,
                          note=f"order counting is limited to {max_count_bricks} bricks; this task has {n}")
    orders = search.count(search.structure.full)
    if orders == 0:
        return OrderStats(states_explored=states, orders=0, note="no feasible order")
    lg = math.log10(orders) if n else 0.0
    mb = search.branching()
    return OrderStats(states_explored=states, orders=orders, orders_log10=round(lg, 6),
                      mean_branching=None if mb is None else round(mb, 6),
                      orders_per_brick=round(10 ** (lg / n), 6) if n else None,
                      note=None if mb is not None else f"branching not computed: over {BRANCHING_BUDGET} states")


def solve(task: Task, profile: WorkspaceProfile | None = None, press_model: str = DEFAULT_PRESS_MODEL,
          count_orders: bool = False, max_count_bricks: int = MAX_COUNT_BRICKS,
          witness_budget: int = WITNESS_BUDGET, task_path: str | None = None) -> Plan:
    """Certify that a task can be built, or prove it cannot, by exhaustive ABD search.

    Args:
        task: The task; only ``blocks`` is used.
        profile: Workspace profile (default: the shipped one).
        press_model: ``center`` | ``supported`` | ``none`` (see :mod:`wbm_gen.planner.checks`).
        count_orders: Also count feasible orders and the branching statistics.
        max_count_bricks: Refuse to count beyond this many bricks (a note, not an error).
        witness_budget: States the infeasibility explanation may explore.
        task_path: Path recorded in the plan (default: ``task.path``).

    Returns:
        A :class:`wbm_gen.model.plan.Plan`: ``certified`` with the steps in assembly
        order, or ``infeasible`` with the reason.

    Raises:
        TaskError: a brick type is not in the profile's catalog, or the task is too large.
        UsageError: unknown press model.
    """
    from ..model.errors import TaskError
    from ..model.profile import load_profile

    t0 = time.perf_counter()
    prof = profile or load_profile()
    if len(task.blocks) > MAX_BRICKS:
        raise TaskError(f"{len(task.blocks)} bricks is over the solver's limit of {MAX_BRICKS}",
                        file=task.path, path="$.blocks")
    structure = Structure.of(task, prof)
    n = structure.n
    reason = precheck(structure)
    steps: tuple[PlanStep, ...] = ()
    search = Search(structure, press_model)
    if reason is None:
        old = sys.getrecursionlimit()
        sys.setrecursionlimit(max(old, 4 * n + 200))
        try:
            res = search.run()
            stats = order_stats(search, n, res.states, count_orders, max_count_bricks)
        finally:
            sys.setrecursionlimit(old)
        if res.feasible:
            steps = assembly_steps(structure, search.checker, list(reversed(res.removal)))
        else:
            reason = search.witness(witness_budget)
    else:
        stats = OrderStats(orders=0 if count_orders else None, note="not searched: " + reason.check)
    ms = (time.perf_counter() - t0) * 1000.0
    return Plan(task_path=task_path if task_path is not None else task.path, blocks_sha256=task.blocks_sha256(),
                n_bricks=n, solver=SOLVER_NAME, solver_version=__version__, profile=prof.name,
                press_model=press_model, status=CERTIFIED if reason is None else INFEASIBLE,
                planning_ms=round(ms, 3), steps=steps, reason=reason, stats=stats)
