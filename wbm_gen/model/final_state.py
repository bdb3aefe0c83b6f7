"""FinalState (what a system built) and Results (how it scored), as data with load/dump.

A final-state document (``schema/final_state.schema.json``) is what any system
(the MuJoCo runner, another simulator, a real robot) reports after one task::

    format: wbm-final-state/1      # optional when written by hand
    task: tier1/task_001            # the task it belongs to (informational; default: file stem)
    system: my-robot                # optional
    blocks:                         # every brick seen, in the task format
    - {name: b1, type: brick_4x2, color: red, pos: [0.0, 0.148, 0.0], rotation: [0, 0, 90]}
    - {name: b2, type: brick_2x2, color: blue, pos: [0.0, 0.148, 0.0191], quat: [1, 0, 0, 0]}
    timing: {planning_s: 6.9, wall_s: 15.9}   # optional
    perceived_initial: [...]        # optional: the system's estimate of the initial layout
    robot_contact: false            # optional: does the robot still touch the product?

``pos`` is the footprint centre (x, y) and the bottom face z in metres, as in
tasks. The orientation is either ``rotation`` = [roll, pitch, yaw] in degrees
(R = Rz(yaw) Ry(pitch) Rx(roll), i.e. fixed-axis x-y-z) or ``quat`` = [w, x, y, z];
a quaternion is converted to ``rotation`` on load. ``name`` is optional (the
scorer matches bricks by type, colour and pose, never by name).

Building one in code (e.g. in a runner)::

    from wbm_gen.model.final_state import FinalState
    fs = FinalState(task="tier1/task_001", blocks=observed_bricks,   # a list of Brick
                    timing={"planning_s": 1.2, "wall_s": 9.8}, robot_contact=False)
    write_atomic(out_path, fs.dumps())                               # YAML; fs.dumps("json") for JSON

The result classes (:class:`TaskScore`, :class:`MetricSummary`, :class:`Results`)
are filled by :mod:`wbm_gen.scoring`; here they are only held and serialised.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping

from .errors import FinalStateError, UsageError
from .io import Document, child_path, dump_json, dump_yaml, load_yaml_file
from .rotation import quat_to_rpy  # the loader converts `quat`; tests and callers import it from here too
from .task import Brick

#: The format tag of final-state documents (optional on input, always written).
FINAL_STATE_FORMAT = "wbm-final-state/1"
#: The format tag of results documents.
RESULTS_FORMAT = "wbm-results/1"
#: Per-task scoring statuses.
SCORED, MISSING, ERROR = "scored", "missing", "error"
TASK_STATUSES = (SCORED, MISSING, ERROR)


Vec3 = tuple[float, float, float]

#: Largest |coordinate| (m) of a reported brick. The workspace is about 1 m across, so a larger
#: value is a unit or sensor error; within it every scoring step (differences, rotations, rounding
#: to the stud lattice) stays finite and exact to far below a micrometre (float spacing ~1e-13 m).
MAX_COORDINATE = 1000.0
#: Largest reported time (s, ~32 years): per-tier sums and means of any set stay finite.
MAX_SECONDS = 1e9
#: Most bricks in a list (as the schema's maxItems).
MAX_BRICKS = 1000


@dataclass(frozen=True)
class Timing:
    """Times a system reports for one task (seconds; None when not measured).

    Attributes:
        planning_s: Perception, reasoning and motion planning, without robot motion.
        wall_s: The whole instance, start to finish.
        sim_s: Simulated time, for a simulator (written only when set).
    """

    planning_s: float | None = None
    wall_s: float | None = None
    sim_s: float | None = None

    def to_dict(self) -> dict[str, Any]:
        out = {"planning_s": self.planning_s, "wall_s": self.wall_s}
        if self.sim_s is not None:
            out["sim_s"] = self.sim_s
        return out


def _bricks(items: Iterable[Brick] | None) -> tuple[Brick, ...] | None:
    if items is None:
        return None
    out = tuple(items)
    for b in out:
        if not isinstance(b, Brick):
            raise UsageError(f"blocks must be Brick objects, got {type(b).__name__}")
    return out


@dataclass(frozen=True)
class FinalState:
    """The observed end of one task.

    Lists, tuples and mappings are accepted for ``blocks``, ``perceived_initial``
    and ``timing`` and normalised (tuples of :class:`Brick`, a :class:`Timing`).

    Attributes:
        task: The task it belongs to (e.g. ``tier1/task_001`` or a path); informational.
        blocks: Observed pose of every brick seen (rotation as roll/pitch/yaw degrees).
        timing: Reported times, or None.
        perceived_initial: The system's estimate of the initial layout, or None.
        robot_contact: Whether the robot still touches the product (None: not reported,
            scored as no contact).
        system: Name of the system that produced it, or None.
        path: Source file, if loaded from one.
    """

    task: str
    blocks: tuple[Brick, ...] = ()
    timing: Timing | None = None
    perceived_initial: tuple[Brick, ...] | None = None
    robot_contact: bool | None = None
    system: str | None = None
    path: str | None = field(default=None, compare=False)

    def __post_init__(self):
        object.__setattr__(self, "blocks", _bricks(self.blocks) or ())
        object.__setattr__(self, "perceived_initial", _bricks(self.perceived_initial))
        if isinstance(self.timing, Mapping):
            object.__setattr__(self, "timing", Timing(**dict(self.timing)))

    @classmethod
    def from_bricks(cls, task: str, bricks: Iterable[Brick], *, planning_s: float | None = None,
                    wall_s: float | None = None, robot_contact: bool | None = None,
                    perceived_initial: Iterable[Brick] | None = None, system: str | None = None,
                    sim_s: float | None = None) -> "FinalState":
        """A final state from observed bricks (convenience for runners and tests)."""
        timing = (None if planning_s is None and wall_s is None and sim_s is None
                  else Timing(planning_s, wall_s, sim_s))
        return cls(task=task, blocks=tuple(bricks), timing=timing, perceived_initial=perceived_initial,
                   robot_contact=robot_contact, system=system)

    def to_dict(self) -> dict[str, Any]:
        """The document (key order as in the schema; optional keys only when set)."""
        out: dict[str, Any] = {"format": FINAL_STATE_FORMAT, "task": self.task}
        if self.system is not None:
            out["system"] = self.system
        out["blocks"] = [b.to_dict() for b in self.blocks]
        if self.timing is not None:
            out["timing"] = {k: v for k, v in self.timing.to_dict().items() if v is not None}
        if self.perceived_initial is not None:
            out["perceived_initial"] = [b.to_dict() for b in self.perceived_initial]
        if self.robot_contact is not None:
            out["robot_contact"] = self.robot_contact
        return out

    def dumps(self, fmt: str = "yaml") -> str:
        """The final state as YAML (release style) or JSON text."""
        return dump_json(self.to_dict()) if fmt == "json" else dump_yaml(self.to_dict())


# ----------------------------------------------------------------------------- reading


def _fail(doc: Document, message: str, where: str, hint: str | None = None) -> FinalStateError:
    return FinalStateError(message, file=doc.path, path=where, line=doc.line_of(where), hint=hint)


def _is_number(v: Any) -> bool:
    """An int of any size or a finite float, not a bool: what a final state may hold.

    Wider than tasks' ``is_finite_number`` (ints beyond float range): here each
    field either bounds its numbers (positions, times) or handles any size
    exactly (angles modulo 360, quaternions scaled as fractions), so the
    loader takes every JSON number, as the schema does.
    """
    if isinstance(v, bool):
        return False
    return isinstance(v, int) or (isinstance(v, float) and math.isfinite(v))


def _vec(doc: Document, v: Any, n: int, where: str, limit: float | None = None) -> tuple[float, ...]:
    if not (isinstance(v, list) and len(v) == n):
        raise _fail(doc, f"must be a list of {n} finite numbers", where)
    for i, c in enumerate(v):
        if not _is_number(c):
            raise _fail(doc, f"must be a finite number, got {_show(c)}", child_path(where, i), _text_hint(c))
        if limit is not None and abs(c) > limit:
            raise _fail(doc, f"must be within +-{limit:g} (metres), got {_show(c)}", child_path(where, i))
    return tuple(v)


def _text_hint(v: Any) -> str | None:
    """Why a number the user wrote came out as text: YAML 1.1 wants a dot and a signed exponent."""
    if not isinstance(v, str):
        return None
    try:
        float(v)
    except ValueError:
        return None
    return "YAML reads 1e-3 as text: write a dot and a signed exponent, 1.0e-3"


def _show(v: Any) -> str:
    """A value for a message: short even for an int of a thousand digits."""
    if isinstance(v, int) and not isinstance(v, bool) and abs(v) > 10**15:
        return f"an integer of {len(str(abs(v)))} digits"
    text = repr(v)
    return text if len(text) <= 40 else text[:37] + "..."


def _read_brick(doc: Document, raw: Any, where: str, index: int) -> Brick:
    if not isinstance(raw, dict):
        raise _fail(doc, "a brick must be a mapping", where)
    for key in ("type", "color", "pos"):
        if key not in raw:
            raise _fail(doc, f"brick lacks '{key}'", where)
    name = raw.get("name", f"brick_{index + 1}")
    for key, value in (("name", name), ("type", raw["type"]), ("color", raw["color"])):
        if not isinstance(value, str) or not value:
            raise _fail(doc, f"'{key}' must be a non-empty string", child_path(where, key))
    pos = _vec(doc, raw["pos"], 3, child_path(where, "pos"), MAX_COORDINATE)
    has_rot, has_quat = "rotation" in raw, "quat" in raw
    if has_rot == has_quat:
        raise _fail(doc, "give exactly one of 'rotation' [roll, pitch, yaw] (deg) or 'quat' [w, x, y, z]", where)
    if has_rot:
        # an int angle beyond float precision is kept as its exact residue (the same rotation)
        rot = tuple(float(a % 360) if isinstance(a, int) and abs(a) > 2**53 else a
                    for a in _vec(doc, raw["rotation"], 3, child_path(where, "rotation")))
    else:
        q_where = child_path(where, "quat")
        try:
            rot = quat_to_rpy(_vec(doc, raw["quat"], 4, q_where))
        except ValueError as exc:
            raise _fail(doc, str(exc), q_where) from None
    return Brick(name, raw["type"], raw["color"], pos, rot)  # type: ignore[arg-type]


def _read_bricks(doc: Document, raw: Any, where: str) -> tuple[Brick, ...]:
    if not isinstance(raw, list):
        raise _fail(doc, "must be a list of bricks", where)
    if len(raw) > MAX_BRICKS:
        raise _fail(doc, f"at most {MAX_BRICKS} bricks, got {len(raw)}", where)
    out = tuple(_read_brick(doc, b, child_path(where, i), i) for i, b in enumerate(raw))
    seen: dict[str, int] = {}
    for i, b in enumerate(out):
        if b.name in seen:
            raise _fail(doc, f"duplicate brick name {b.name!r} (also at index {seen[b.name]})",
                        child_path(child_path(where, i), "name"))
        seen[b.name] = i
    return out


def final_state_from_document(doc: Document) -> FinalState:
    """Build a :class:`FinalState` from a parsed document.

    Lenient where it costs nothing: ``format`` and ``task`` may be omitted
    (``task`` then defaults to the file's stem) and keys it does not know are
    ignored (the JSON Schema, the canonical form, forbids them).

    Raises:
        FinalStateError: not shaped like a final state; the message names the file,
            the JSON path of the first bad field (and its line, for YAML).
    """
    data = doc.data
    if not isinstance(data, dict):
        raise _fail(doc, "a final state must be a mapping with 'task' and 'blocks'", "$")
    fmt = data.get("format", FINAL_STATE_FORMAT)
    if fmt != FINAL_STATE_FORMAT:
        raise _fail(doc, f"'format' must be {FINAL_STATE_FORMAT!r}, got {fmt!r}", "$.format")
    if "blocks" not in data:
        raise _fail(doc, "missing 'blocks' (the observed bricks)", "$")
    task = data.get("task", Path(doc.path).stem)
    if not isinstance(task, str) or not task:
        raise _fail(doc, "'task' must be a non-empty string (e.g. tier1/task_001)", "$.task")
    system = data.get("system")
    if system is not None and not isinstance(system, str):
        raise _fail(doc, "'system' must be a string", "$.system")
    blocks = _read_bricks(doc, data["blocks"], "$.blocks")
    timing = None
    if data.get("timing") is not None:
        t = data["timing"]
        if not isinstance(t, dict):
            raise _fail(doc, "'timing' must be a mapping with planning_s, wall_s and/or sim_s", "$.timing")
        vals = {}
        for key in ("planning_s", "wall_s", "sim_s"):
            v = t.get(key)
            if v is not None and not (_is_number(v) and 0 <= v <= MAX_SECONDS):
                raise _fail(doc, f"must be a non-negative number of seconds, at most {MAX_SECONDS:g}, got {_show(v)}",
                            child_path("$.timing", key))
            vals[key] = None if v is None else float(v)
        timing = Timing(**vals)
    perceived = None
    if data.get("perceived_initial") is not None:
        perceived = _read_bricks(doc, data["perceived_initial"], "$.perceived_initial")
    contact = data.get("robot_contact")
    if contact is not None and not isinstance(contact, bool):
        raise _fail(doc, "'robot_contact' must be true or false", "$.robot_contact")
    return FinalState(task=task, blocks=blocks, timing=timing, perceived_initial=perceived,
                      robot_contact=contact, system=system, path=doc.path)


def load_final_state(path: str | Path) -> FinalState:
    """Load a final-state file (YAML, or JSON by suffix).

    Raises:
        LoadError: unreadable or not YAML/JSON.
        FinalStateError: not shaped like a final state.
    """
    return final_state_from_document(load_yaml_file(path))


# ----------------------------------------------------------------------------- results


@dataclass(frozen=True)
class PerceptionScore:
    """Perceived vs ground-truth initial bricks of one task.

    Attributes:
        matched: Ground-truth bricks matched by a perceived one within the match radius.
        missed: Ground-truth bricks without such a match.
        false_positives: Perceived bricks matched to no ground-truth brick.
        position_error_m: Mean planar centre error of the matches (None if none).
        yaw_error_deg: Mean yaw error of the matches, modulo the brick's symmetry (None if none).
    """

    matched: int
    missed: int
    false_positives: int
    position_error_m: float | None
    yaw_error_deg: float | None

    @property
    def recall(self) -> float:
        n = self.matched + self.missed
        return self.matched / n if n else 1.0

    def to_dict(self) -> dict[str, Any]:
        return {"matched": self.matched, "missed": self.missed, "false_positives": self.false_positives,
                "recall": self.recall, "position_error_m": self.position_error_m,
                "yaw_error_deg": self.yaw_error_deg}


@dataclass(frozen=True)
class TaskScore:
    """The paper's metrics for one task.

    Attributes:
        task: Task key, e.g. ``tier1/task_001``.
        tier: Tier number, or None when the path names none.
        status: ``scored``, ``missing`` (no final state: a failure) or ``error`` (malformed input).
        success: Assembly success.
        accuracy: Execution accuracy in [0, 1].
        stability_violation_rate: Fraction of assembly-area bricks not in the main structure.
        connections: Target connections (assembly-graph edges + layer-0 plate connections).
        connections_ok: Those realised within tolerance.
        bricks: Target bricks.
        bricks_ok: Target bricks at their target pose (planar, yaw, seated, in the assembly area).
        bricks_in_area: Observed bricks in the assembly area.
        bricks_detached: Of those, bricks not in the main structure.
        extra_bricks: Observed bricks matched to no target brick.
        planning_s: Reported planning time, or None.
        wall_s: Reported wall time, or None.
        robot_contact: Reported robot contact, or None.
        perception: Perception score when ``perceived_initial`` was given.
        failures: Human-readable reasons the task is not perfect (failed bricks, connections,
            detached extras, robot contact).
        ground_truth: Ground-truth file.
        final_state: Final-state file, or None.
        error: The error message when ``status`` is ``error``.
    """

    task: str
    tier: int | None
    status: str
    success: bool
    accuracy: float
    stability_violation_rate: float
    connections: int = 0
    connections_ok: int = 0
    bricks: int = 0
    bricks_ok: int = 0
    bricks_in_area: int = 0
    bricks_detached: int = 0
    extra_bricks: int = 0
    planning_s: float | None = None
    wall_s: float | None = None
    robot_contact: bool | None = None
    perception: PerceptionScore | None = None
    failures: tuple[str, ...] = ()
    ground_truth: str | None = None
    final_state: str | None = None
    error: str | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"task": self.task, "tier": self.tier, "status": self.status, "success": self.success,
                "accuracy": self.accuracy, "stability_violation_rate": self.stability_violation_rate,
                "connections": self.connections, "connections_ok": self.connections_ok,
                "bricks": self.bricks, "bricks_ok": self.bricks_ok, "bricks_in_area": self.bricks_in_area,
                "bricks_detached": self.bricks_detached, "extra_bricks": self.extra_bricks,
                "planning_s": self.planning_s, "wall_s": self.wall_s, "robot_contact": self.robot_contact,
                "perception": None if self.perception is None else self.perception.to_dict(),
                "failures": list(self.failures), "ground_truth": self.ground_truth,
                "final_state": self.final_state, "error": self.error}


#: Summary metrics, in the row order of the paper's Table 2 (perception rows after).
SUMMARY_METRICS = ("success", "accuracy", "planning_s", "wall_s", "stability_violation_rate",
                   "perception_recall", "perception_position_error_m", "perception_yaw_error_deg")


@dataclass(frozen=True)
class MetricSummary:
    """Means of the metrics over a tier's tasks (or, for Overall, over the tier means).

    A metric is None when no task (tier) in the group reports it (timing, perception).

    Attributes:
        label: ``Tier N``, ``untiered`` or ``Overall``.
        tier: Tier number, or None (untiered, Overall).
        tasks: Tasks in the group (Overall: all tasks).
        scored: Tasks with a final state that was scored.
        missing: Tasks without a final state (counted as failures).
        errors: Tasks whose files were malformed (counted as failures).
        metrics: Metric name (:data:`SUMMARY_METRICS`) -> mean or None.
    """

    label: str
    tier: int | None
    tasks: int
    scored: int
    missing: int
    errors: int
    metrics: Mapping[str, float | None]

    def to_dict(self) -> dict[str, Any]:
        return {"label": self.label, "tier": self.tier, "tasks": self.tasks, "scored": self.scored,
                "missing": self.missing, "errors": self.errors,
                **{k: self.metrics.get(k) for k in SUMMARY_METRICS}}


@dataclass(frozen=True)
class Results:
    """A scored set: per-task rows, per-tier means and the Overall column.

    Attributes:
        tasks: One :class:`TaskScore` per ground-truth task, sorted by task key.
        tiers: One summary per tier, ascending.
        overall: Unweighted mean of the tier means.
        tolerances: The scoring tolerances used (name -> value).
        profile: Workspace profile name.
        ground_truth: Ground-truth path given.
        final_states: Final-states path given.
        unpaired: Final-state files with no ground truth (not scored).
        version: wbm-gen version that scored.
    """

    tasks: tuple[TaskScore, ...]
    tiers: tuple[MetricSummary, ...]
    overall: MetricSummary
    tolerances: Mapping[str, float]
    profile: str
    ground_truth: str | None = None
    final_states: str | None = None
    unpaired: tuple[str, ...] = ()
    version: str = ""

    @property
    def errors(self) -> tuple[TaskScore, ...]:
        return tuple(t for t in self.tasks if t.status == ERROR)

    @property
    def missing(self) -> tuple[TaskScore, ...]:
        return tuple(t for t in self.tasks if t.status == MISSING)

    def to_dict(self) -> dict[str, Any]:
        """The results document (``schema/results.schema.json``)."""
        return {"format": RESULTS_FORMAT, "scorer": {"name": "wbm-gen", "version": self.version},
                "profile": self.profile, "tolerances": dict(self.tolerances),
                "ground_truth": self.ground_truth, "final_states": self.final_states,
                "summary": {"tiers": [t.to_dict() for t in self.tiers], "overall": self.overall.to_dict()},
                "tasks": [t.to_dict() for t in self.tasks],
                "missing": [t.task for t in self.missing],
                "errors": [{"task": t.task, "file": t.final_state or t.ground_truth, "message": t.error}
                           for t in self.errors],
                "unpaired_final_states": list(self.unpaired)}

    def dumps(self, fmt: str = "json") -> str:
        """The results as JSON (default) or YAML text."""
        return dump_yaml(self.to_dict()) if fmt == "yaml" else dump_json(self.to_dict())


def _summary_from_dict(d: Mapping[str, Any]) -> MetricSummary:
    return MetricSummary(label=d["label"], tier=d["tier"], tasks=d["tasks"], scored=d["scored"],
                         missing=d["missing"], errors=d["errors"], metrics={k: d.get(k) for k in SUMMARY_METRICS})


def _task_from_dict(d: Mapping[str, Any]) -> TaskScore:
    p = d.get("perception")
    perception = None if p is None else PerceptionScore(p["matched"], p["missed"], p["false_positives"],
                                                         p["position_error_m"], p["yaw_error_deg"])
    kw = {k: d[k] for k in TaskScore.__dataclass_fields__ if k in d and k not in ("perception", "failures")}
    return TaskScore(**kw, perception=perception, failures=tuple(d.get("failures", ())))


def results_from_dict(data: Any, source: str | None = None) -> Results:
    """Build :class:`Results` from a results document (as written by :meth:`Results.to_dict`).

    The JSON Schema is the full contract (``wbm_gen.scoring.validate_results``);
    this checks only what rebuilding the objects needs.

    Raises:
        FinalStateError: not shaped like a results document.
    """
    try:
        if data.get("format") != RESULTS_FORMAT:
            raise FinalStateError(f"'format' must be {RESULTS_FORMAT!r}", file=source, path="$.format")
        summary = data["summary"]
        return Results(tasks=tuple(_task_from_dict(t) for t in data["tasks"]),
                       tiers=tuple(_summary_from_dict(t) for t in summary["tiers"]),
                       overall=_summary_from_dict(summary["overall"]), tolerances=dict(data["tolerances"]),
                       profile=data["profile"], ground_truth=data.get("ground_truth"),
                       final_states=data.get("final_states"),
                       unpaired=tuple(data.get("unpaired_final_states", ())),
                       version=data.get("scorer", {}).get("version", ""))
    except (KeyError, TypeError, AttributeError) as exc:
        raise FinalStateError(f"not a results document: {exc!r}", file=source, path="$") from None


def load_results(path: str | Path) -> Results:
    """Load a results file written by ``wbm-gen score --format json``.

    Raises:
        LoadError: unreadable or not JSON/YAML.
        FinalStateError: not shaped like a results document.
    """
    doc = load_yaml_file(path)
    return results_from_dict(doc.data, doc.path)
