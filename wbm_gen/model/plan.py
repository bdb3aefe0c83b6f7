"""Plan: the solver's certified assembly order (or its proof of infeasibility), as data.

A plan document (``schema/plan.schema.json``) names the task it solves by
path and by the sha256 of its canonical ``blocks`` (:meth:`Task.blocks_sha256`),
the solver, profile and press model that produced it, a status
(``certified`` | ``infeasible``) and either the steps in assembly order or the
reason no order exists. This module only holds, reads and writes plans; the
planner makes them and ``wbm_gen.planner.verify`` checks them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

from .errors import PlanError
from .io import Document, child_path, dump_json, dump_yaml, is_finite_number, load_yaml_file

#: The format tag every plan document carries.
PLAN_FORMAT = "wbm-plan/1"
CERTIFIED = "certified"
INFEASIBLE = "infeasible"
STATUSES = (CERTIFIED, INFEASIBLE)
#: Press models (see ``wbm_gen.planner.checks``): footprint centre, any point above the engaged studs, no check.
PRESS_MODELS = ("center", "supported", "none")
#: The solver's default press model (see wbm_gen.planner for why).
DEFAULT_PRESS_MODEL = "supported"
#: Checks a removal candidate can fail, in the order they are applied.
CANDIDATE_CHECKS = ("supported", "reachable", "press_stable")

Vec3 = tuple[float, float, float]


@dataclass(frozen=True)
class PlanGrasp:
    """The grasp a step uses.

    Attributes:
        axis: World axis the fingers close along (``x`` | ``y``).
        opening: Finger-to-finger opening (m).
        approach: Unit approach direction of the hand.
    """

    axis: str
    opening: float
    approach: Vec3 = (0.0, 0.0, -1.0)

    def to_dict(self) -> dict[str, Any]:
        return {"axis": self.axis, "opening": self.opening, "approach": list(self.approach)}


@dataclass(frozen=True)
class PlanStep:
    """One assembly step: pick ``name`` with ``grasp`` and press it at its target pose.

    Attributes:
        step: 1-based position in the assembly order.
        name: Brick name (as in the task's ``blocks``).
        type: Brick type.
        color: Brick colour.
        pos: Target position (m).
        rotation: Target rotation (deg).
        layer: Target layer index.
        grasp: The grasp used.
        press_location: Where the brick is pressed (x, y, z) m; z is the brick's top face.
        depends_on: Names of the bricks it rests on (all placed earlier).
    """

    step: int
    name: str
    type: str
    color: str
    pos: Vec3
    rotation: Vec3
    layer: int
    grasp: PlanGrasp
    press_location: Vec3
    depends_on: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        return {"step": self.step, "name": self.name, "type": self.type, "color": self.color,
                "pos": list(self.pos), "rotation": list(self.rotation), "layer": self.layer,
                "grasp": self.grasp.to_dict(), "press_location": list(self.press_location),
                "depends_on": list(self.depends_on)}


@dataclass(frozen=True)
class CandidateFailure:
    """Why one removal candidate of a dead-end state cannot be taken out (placed last).

    Attributes:
        brick: The candidate's name.
        fails: The checks it fails, in :data:`CANDIDATE_CHECKS` order.
        blockers: Per grasp axis, the bricks in the finger volumes (only when ``reachable`` fails).
        detail: One-line explanation.
    """

    brick: str
    fails: tuple[str, ...]
    blockers: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    detail: str = ""

    def to_dict(self) -> dict[str, Any]:
        return {"brick": self.brick, "fails": list(self.fails),
                "blockers": {k: list(v) for k, v in self.blockers.items()}, "detail": self.detail}


@dataclass(frozen=True)
class InfeasibleReason:
    """Why no assembly order exists.

    Attributes:
        check: ``search`` (exhaustive search found no order) or a pre-check (``overlap``).
        message: One-line summary.
        dead_end: Bricks of a smallest remaining set in which no candidate passes.
        candidates: Each candidate of ``dead_end`` with the check(s) it fails.
        never_placed: Bricks no build that can still be completed can ever place.
        blocking: Those of ``never_placed`` that are exposed (top-down candidates) in some
            reachable state yet fail a check in every one: the cause; the rest are buried under them.
        exhaustive: Whether every reachable state was explored (else the witness is the smallest found).
        states_explored: States the witness exploration visited.
    """

    check: str
    message: str
    dead_end: tuple[str, ...] = ()
    candidates: tuple[CandidateFailure, ...] = ()
    never_placed: tuple[str, ...] = ()
    blocking: tuple[str, ...] = ()
    exhaustive: bool = True
    states_explored: int = 0

    def to_dict(self) -> dict[str, Any]:
        return {"check": self.check, "message": self.message, "dead_end": list(self.dead_end),
                "candidates": [c.to_dict() for c in self.candidates], "never_placed": list(self.never_placed),
                "blocking": list(self.blocking), "exhaustive": self.exhaustive,
                "states_explored": self.states_explored}


@dataclass(frozen=True)
class OrderStats:
    """Difficulty measures of a task (``None`` where not computed).

    Attributes:
        states_explored: Distinct states the certifying search visited.
        orders: Exact number of feasible assembly orders.
        orders_log10: log10 of ``orders`` (None when 0 or not counted).
        mean_branching: Mean number of feasible choices per state, over the states on feasible orders.
        orders_per_brick: ``orders ** (1 / n)``: the geometric-mean number of choices per step.
        note: Why the counts are missing, if they are.
    """

    states_explored: int = 0
    orders: int | None = None
    orders_log10: float | None = None
    mean_branching: float | None = None
    orders_per_brick: float | None = None
    note: str | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"states_explored": self.states_explored, "orders": self.orders, "orders_log10": self.orders_log10,
                "mean_branching": self.mean_branching, "orders_per_brick": self.orders_per_brick,
                "note": self.note}


@dataclass(frozen=True)
class Plan:
    """A solver verdict for one task.

    Attributes:
        task_path: The task file solved (None for an in-memory task).
        blocks_sha256: sha256 of the task's canonical ``blocks``.
        n_bricks: Number of target bricks.
        solver: Solver name.
        solver_version: Solver version (``wbm_gen.__version__``).
        profile: Workspace profile name.
        press_model: One of :data:`PRESS_MODELS`.
        status: ``certified`` | ``infeasible``.
        planning_ms: Wall time of the solve (ms); None where left out so that a file is reproducible
            byte for byte (the generators' plans).
        steps: Assembly steps (certified only).
        reason: Why no order exists (infeasible only).
        stats: Difficulty measures.
    """

    task_path: str | None
    blocks_sha256: str
    n_bricks: int
    solver: str
    solver_version: str
    profile: str
    press_model: str
    status: str
    planning_ms: float | None
    steps: tuple[PlanStep, ...] = ()
    reason: InfeasibleReason | None = None
    stats: OrderStats = field(default_factory=OrderStats)

    @property
    def certified(self) -> bool:
        return self.status == CERTIFIED

    @property
    def order(self) -> tuple[str, ...]:
        """Brick names in assembly order."""
        return tuple(s.name for s in self.steps)

    def to_dict(self) -> dict[str, Any]:
        """The plan document (plain data, key order as in the schema)."""
        return {"format": PLAN_FORMAT,
                "task": {"path": self.task_path, "blocks_sha256": self.blocks_sha256, "bricks": self.n_bricks},
                "solver": {"name": self.solver, "version": self.solver_version},
                "profile": self.profile, "press_model": self.press_model, "status": self.status,
                "planning_ms": self.planning_ms, "stats": self.stats.to_dict(),
                "steps": [s.to_dict() for s in self.steps],
                "reason": None if self.reason is None else self.reason.to_dict()}

    def dumps(self, fmt: str = "yaml") -> str:
        """The plan as YAML (release style) or JSON text."""
        return dump_json(self.to_dict()) if fmt == "json" else dump_yaml(self.to_dict())


# ----------------------------------------------------------------------------- reading


class _Reader:
    """Typed access to a plan document that raises :class:`PlanError` with the JSON path."""

    def __init__(self, source: str | None):
        self.source = source

    def fail(self, message: str, where: str) -> PlanError:
        return PlanError(message, file=self.source, path=where)

    def mapping(self, v: Any, where: str) -> Mapping[str, Any]:
        if not isinstance(v, dict):
            raise self.fail("must be a mapping", where)
        return v

    def key(self, m: Mapping[str, Any], key: str, where: str) -> Any:
        if key not in m:
            raise self.fail(f"missing '{key}'", where)
        return m[key]

    def string(self, v: Any, where: str, optional: bool = False) -> str | None:
        if v is None and optional:
            return None
        if not isinstance(v, str):
            raise self.fail("must be a string", where)
        return v

    def integer(self, v: Any, where: str, optional: bool = False) -> int | None:
        if v is None and optional:
            return None
        if not isinstance(v, int) or isinstance(v, bool):
            raise self.fail("must be an integer", where)
        return v

    def number(self, v: Any, where: str, optional: bool = False) -> float | None:
        if v is None and optional:
            return None
        if not is_finite_number(v):
            raise self.fail("must be a finite number", where)
        return float(v)

    def vec3(self, v: Any, where: str) -> Vec3:
        if not (isinstance(v, list) and len(v) == 3 and all(is_finite_number(c) for c in v)):
            raise self.fail("must be a list of 3 finite numbers", where)
        return (v[0], v[1], v[2])

    def strings(self, v: Any, where: str) -> tuple[str, ...]:
        if not isinstance(v, list) or not all(isinstance(s, str) for s in v):
            raise self.fail("must be a list of strings", where)
        return tuple(v)

    def items(self, v: Any, where: str) -> list:
        if not isinstance(v, list):
            raise self.fail("must be a list", where)
        return v


def _step(r: _Reader, raw: Any, where: str) -> PlanStep:
    m = r.mapping(raw, where)
    g_where = child_path(where, "grasp")
    g = r.mapping(r.key(m, "grasp", where), g_where)
    grasp = PlanGrasp(r.string(r.key(g, "axis", g_where), child_path(g_where, "axis")),
                      r.number(r.key(g, "opening", g_where), child_path(g_where, "opening")),
                      r.vec3(r.key(g, "approach", g_where), child_path(g_where, "approach")))
    get = lambda k: r.key(m, k, where)  # noqa: E731
    at = lambda k: child_path(where, k)  # noqa: E731
    return PlanStep(step=r.integer(get("step"), at("step")), name=r.string(get("name"), at("name")),
                    type=r.string(get("type"), at("type")), color=r.string(get("color"), at("color")),
                    pos=r.vec3(get("pos"), at("pos")), rotation=r.vec3(get("rotation"), at("rotation")),
                    layer=r.integer(get("layer"), at("layer")), grasp=grasp,
                    press_location=r.vec3(get("press_location"), at("press_location")),
                    depends_on=r.strings(get("depends_on"), at("depends_on")))


def _reason(r: _Reader, raw: Any, where: str) -> InfeasibleReason:
    m = r.mapping(raw, where)
    at = lambda k: child_path(where, k)  # noqa: E731
    cands = []
    for i, c in enumerate(r.items(m.get("candidates", []), at("candidates"))):
        cw = child_path(at("candidates"), i)
        cm = r.mapping(c, cw)
        blk = r.mapping(cm.get("blockers", {}), child_path(cw, "blockers"))
        cands.append(CandidateFailure(
            brick=r.string(r.key(cm, "brick", cw), child_path(cw, "brick")),
            fails=r.strings(r.key(cm, "fails", cw), child_path(cw, "fails")),
            blockers={str(k): r.strings(v, child_path(child_path(cw, "blockers"), k)) for k, v in blk.items()},
            detail=r.string(cm.get("detail", ""), child_path(cw, "detail")) or ""))
    exhaustive = m.get("exhaustive", True)
    if not isinstance(exhaustive, bool):
        raise r.fail("must be true or false", at("exhaustive"))
    return InfeasibleReason(
        check=r.string(r.key(m, "check", where), at("check")),
        message=r.string(r.key(m, "message", where), at("message")),
        dead_end=r.strings(m.get("dead_end", []), at("dead_end")), candidates=tuple(cands),
        never_placed=r.strings(m.get("never_placed", []), at("never_placed")),
        blocking=r.strings(m.get("blocking", []), at("blocking")), exhaustive=exhaustive,
        states_explored=r.integer(m.get("states_explored", 0), at("states_explored")))


def plan_from_dict(data: Any, source: str | None = None) -> Plan:
    """Build a :class:`Plan` from its document.

    Checks the shape the model needs (keys, types, vocabularies); the JSON
    Schema ``schema/plan.schema.json`` states the same contract for other tools.

    Raises:
        PlanError: not shaped like a plan (with the JSON path of the first problem).
    """
    r = _Reader(source)
    m = r.mapping(data, "$")
    fmt = m.get("format")
    if fmt != PLAN_FORMAT:
        raise r.fail(f"'format' must be {PLAN_FORMAT!r}, got {fmt!r}", "$.format")
    task = r.mapping(r.key(m, "task", "$"), "$.task")
    solver = r.mapping(r.key(m, "solver", "$"), "$.solver")
    status = r.string(r.key(m, "status", "$"), "$.status")
    if status not in STATUSES:
        raise r.fail(f"'status' must be one of {list(STATUSES)}, got {status!r}", "$.status")
    press = r.string(r.key(m, "press_model", "$"), "$.press_model")
    if press not in PRESS_MODELS:
        raise r.fail(f"'press_model' must be one of {list(PRESS_MODELS)}, got {press!r}", "$.press_model")
    stats_raw = r.mapping(m.get("stats") or {}, "$.stats")
    orders = stats_raw.get("orders")
    stats = OrderStats(
        states_explored=r.integer(stats_raw.get("states_explored", 0), "$.stats.states_explored"),
        orders=r.integer(orders, "$.stats.orders", optional=True),
        orders_log10=r.number(stats_raw.get("orders_log10"), "$.stats.orders_log10", optional=True),
        mean_branching=r.number(stats_raw.get("mean_branching"), "$.stats.mean_branching", optional=True),
        orders_per_brick=r.number(stats_raw.get("orders_per_brick"), "$.stats.orders_per_brick", optional=True),
        note=r.string(stats_raw.get("note"), "$.stats.note", optional=True))
    steps = tuple(_step(r, s, child_path("$.steps", i)) for i, s in enumerate(r.items(m.get("steps", []), "$.steps")))
    reason_raw = m.get("reason")
    reason = None if reason_raw is None else _reason(r, reason_raw, "$.reason")
    if status == INFEASIBLE and reason is None:
        raise r.fail("an infeasible plan needs a 'reason'", "$.reason")
    return Plan(task_path=r.string(task.get("path"), "$.task.path", optional=True),
                blocks_sha256=r.string(r.key(task, "blocks_sha256", "$.task"), "$.task.blocks_sha256"),
                n_bricks=r.integer(r.key(task, "bricks", "$.task"), "$.task.bricks"),
                solver=r.string(r.key(solver, "name", "$.solver"), "$.solver.name"),
                solver_version=r.string(r.key(solver, "version", "$.solver"), "$.solver.version"),
                profile=r.string(r.key(m, "profile", "$"), "$.profile"), press_model=press, status=status,
                planning_ms=r.number(r.key(m, "planning_ms", "$"), "$.planning_ms", optional=True),
                steps=steps, reason=reason, stats=stats)


def plan_from_document(doc: Document) -> Plan:
    """Build a :class:`Plan` from a parsed document (see :func:`plan_from_dict`)."""
    return plan_from_dict(doc.data, doc.path)


def load_plan(path: str | Path) -> Plan:
    """Load a plan file (YAML, or JSON by suffix).

    Raises:
        LoadError: unreadable or not YAML/JSON.
        PlanError: not shaped like a plan.
    """
    return plan_from_document(load_yaml_file(path))
