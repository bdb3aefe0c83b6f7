"""Per-tier statistics of a task set, and a two-sample comparison of two sets.

What is counted
---------------
Every feature is a categorical distribution (a :class:`collections.Counter` of
values) per tier. The *unit* is what one count stands for:

========================  ============  ==================================================
feature                   unit          value
========================  ============  ==================================================
``bricks_per_task``       task          number of target bricks (``blocks``)
``layers_per_task``       task          number of distinct target layers
``support_ratio``         upper brick   fraction of the brick's studs with a brick of the
                                        layer below directly under them (rounded to 1e-4;
                                        e.g. 0.5, 0.625, 0.75, 0.875, 1.0)
``supporters_per_brick``  upper brick   number of bricks it rests on
``type``                  brick         brick type, e.g. ``brick_4x2``
``color``                 brick         colour
``yaw``                   brick         target yaw in degrees, modulo 360
``footprint_span_studs``  task          max of the x and y extent (in studs) of the
                                        bounding box of the target's stud rectangles
``min_pick_clearance_mm`` task          smallest edge-to-edge gap between two initial
                                        bricks' body footprints, in 1-mm bins (value 33
                                        means [33, 34) mm); only files with
                                        ``initial_blocks`` and at least 2 of them
========================  ============  ==================================================

"Upper brick" means a target brick above layer 0. Per tier there are also the
number of tasks, the number of tasks with a brick less than 100 % supported
(``partial_support_tasks``), the smallest support ratio and the smallest pick
clearance in metres (unbinned). Geometry (layers, stud cells, footprints) comes
from :mod:`wbm_gen.model.geometry` and the workspace profile.

Which files, which tier
-----------------------
The paths are a task set (:func:`wbm_gen.model.taskset.load_taskset`): files, folders
(searched recursively for ``*.yaml``, ``*.yml`` and ``*.json``; hidden entries and
wbm-gen's artefacts ignored), release roots and globs. A task's tier is the number of the
innermost ``tierN`` folder in its path; tasks without one go under the tier ``"unknown"``.

The release ships every task twice: ``benchmark_tasks/tierN/task_NNN.yaml``
(``blocks`` only) and ``ground_truth/tierN/task_NNN.yaml`` (the same ``blocks``
plus ``initial_blocks``). The task set pairs them into one task, counted once from
its ground-truth file. If the twins' ``blocks`` differ, a warning is emitted and
both are counted; if the ground-truth twin cannot be read, the benchmark file is
counted.

Unreadable or malformed files are skipped with one warning (``path: message``)
each, collected in :attr:`SetStats.warnings`.

Comparison
----------
:func:`compare_stats` compares two sets per tier and feature on the union of
their bins (for ``min_pick_clearance_mm`` the 1-mm bins are merged into 5-mm
bins, labelled ``"30-35"``, before comparing): the total-variation distance
``tvd = 1/2 * sum |p_a - p_b|`` of the two normalised histograms, and the
p-value of a chi-square test of homogeneity
(:func:`scipy.stats.chi2_contingency`, with its default Yates correction for
2 x 2) on the 2 x bins table of counts, after dropping all-zero bins. A table
with a single non-empty bin gives ``p_value = 1.0`` (both sets put everything
in the same bin). When one side has no observation, ``tvd`` and ``p_value``
are ``null``. A small p-value says the sets differ; a large one says this
test cannot tell them apart at these sample sizes. Per-brick features treat
bricks as independent draws, which they are not quite (bricks of one task are
correlated), so their p-values are optimistic.

JSON shape (``wbm-gen stats --format json``)
--------------------------------------------
::

    {
      "format": "wbm-gen-stats", "version": 1,
      "sets": [
        {"path": "PATH", "paths": ["PATH"],
         "files": 800,           # task files found
         "tasks": 400,           # tasks counted
         "twins_skipped": 400,   # benchmark_tasks files counted via their ground_truth twin
         "skipped": 0,           # unreadable / malformed files
         "overall": {"tasks": 400, "partial_support_tasks": 251,
                     "min_support_ratio": 0.5, "min_pick_clearance_m": 0.033},
         "tiers": {
           "1": {"tasks": 100, "tasks_with_initial_blocks": 100,
                 "partial_support_tasks": 0, "min_support_ratio": 1.0,
                 "min_pick_clearance_m": 0.0382,
                 "features": {"bricks_per_task": {"2": 100}, "layers_per_task": {"2": 100},
                              "support_ratio": {"1.0": 100}, ..., "min_pick_clearance_mm": {"38": 1, ...}}},
           "2": {...}, ..., "unknown": {...}
         }}
      ],
      "compare": null | {
        "1": {"bricks_per_task": {"tvd": 0.0, "p_value": 1.0, "chi2": 0.0, "dof": 0,
                                  "n": [100, 100], "bins": {"2": [100, 100]}},
              ...},
        ...
      }
    }

Tier keys are strings (``"1"`` ... and ``"unknown"``), sorted numerically;
feature keys are always all of :data:`FEATURES`, in that order; value labels
are strings (ints as ``"2"``, ratios as ``"0.625"``), sorted numerically.
``compare`` covers the union of both sets' tiers.
"""

from __future__ import annotations

import math
import textwrap
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from ..model.errors import TaskError, UsageError, WbmError
from ..model.geometry import GridLayout, body_separations, stud_rect
from ..model.profile import WorkspaceProfile, load_profile
from ..model.table import render_table
from ..model.task import Task, load_task
from ..model.taskset import load_taskset, tier_from_path

#: Feature names, in output order.
FEATURES = ("bricks_per_task", "layers_per_task", "support_ratio", "supporters_per_brick",
            "type", "color", "yaw", "footprint_span_studs", "min_pick_clearance_mm")
#: What one count of a feature stands for.
FEATURE_UNITS = {"bricks_per_task": "task", "layers_per_task": "task", "support_ratio": "upper brick",
                 "supporters_per_brick": "upper brick", "type": "brick", "color": "brick", "yaw": "brick",
                 "footprint_span_studs": "task", "min_pick_clearance_mm": "task with initial_blocks"}
#: Bin width used by the comparison for numeric features binned coarser than collected.
COMPARE_BIN_WIDTH = {"min_pick_clearance_mm": 5}
#: Significance level used only by the text renderer's verdict column.
ALPHA = 0.05
UNKNOWN_TIER = "unknown"



# ---------------------------------------------------------------- data classes


@dataclass
class TierStats:
    """Statistics of one tier of a set.

    Attributes:
        tasks: Number of tasks counted.
        tasks_with_initial_blocks: Tasks whose file has ``initial_blocks``.
        partial_support_tasks: Tasks with a target brick less than 100 % supported.
        min_support_ratio: Smallest support ratio of an upper brick, or None.
        min_pick_clearance_m: Smallest initial-brick gap (m) over the tier, or None.
        features: Feature name -> Counter of values (see the module docstring).
    """

    tasks: int = 0
    tasks_with_initial_blocks: int = 0
    partial_support_tasks: int = 0
    min_support_ratio: float | None = None
    min_pick_clearance_m: float | None = None
    features: dict[str, Counter] = field(default_factory=lambda: {f: Counter() for f in FEATURES})

    def add(self, tf: "TaskFeatures") -> None:
        self.tasks += 1
        f = self.features
        f["bricks_per_task"][tf.bricks] += 1
        f["layers_per_task"][tf.layers] += 1
        f["support_ratio"].update(tf.support_ratios)
        f["supporters_per_brick"].update(tf.supporters)
        f["type"].update(tf.types)
        f["color"].update(tf.colors)
        f["yaw"].update(tf.yaws)
        if tf.footprint_span_studs is not None:
            f["footprint_span_studs"][tf.footprint_span_studs] += 1
        if tf.support_ratios and min(tf.support_ratios) < 1.0:
            self.partial_support_tasks += 1
        if tf.support_ratios:
            self.min_support_ratio = _min(self.min_support_ratio, min(tf.support_ratios))
        if tf.has_initial:
            self.tasks_with_initial_blocks += 1
        if tf.min_pick_clearance_m is not None:
            f["min_pick_clearance_mm"][_mm_bin(tf.min_pick_clearance_m)] += 1
            self.min_pick_clearance_m = _min(self.min_pick_clearance_m, tf.min_pick_clearance_m)

    def to_dict(self) -> dict[str, Any]:
        return {"tasks": self.tasks, "tasks_with_initial_blocks": self.tasks_with_initial_blocks,
                "partial_support_tasks": self.partial_support_tasks,
                "min_support_ratio": self.min_support_ratio,
                "min_pick_clearance_m": _round_m(self.min_pick_clearance_m),
                "features": {name: counter_to_dict(self.features[name]) for name in FEATURES}}


@dataclass
class SetStats:
    """Statistics of a task set, per tier.

    Attributes:
        paths: The paths given.
        tiers: Tier key (``"1"``, ..., ``"unknown"``) -> :class:`TierStats`, sorted.
        files: Task files found (before twin removal).
        twins_skipped: ``benchmark_tasks`` files counted through their ``ground_truth`` twin.
        skipped: Files that could not be read or analysed.
        warnings: One ``path: message`` line per skipped file or twin mismatch.
    """

    paths: tuple[str, ...]
    tiers: dict[str, TierStats] = field(default_factory=dict)
    files: int = 0
    twins_skipped: int = 0
    skipped: int = 0
    warnings: list[str] = field(default_factory=list)

    @property
    def label(self) -> str:
        return ", ".join(self.paths)

    @property
    def tasks(self) -> int:
        return sum(t.tasks for t in self.tiers.values())

    @property
    def partial_support_tasks(self) -> int:
        return sum(t.partial_support_tasks for t in self.tiers.values())

    @property
    def min_support_ratio(self) -> float | None:
        return _min_all(t.min_support_ratio for t in self.tiers.values())

    @property
    def min_pick_clearance_m(self) -> float | None:
        return _min_all(t.min_pick_clearance_m for t in self.tiers.values())

    def feature(self, name: str, tier: str | None = None) -> Counter:
        """A feature's Counter for one tier, or summed over all tiers (``tier=None``)."""
        if name not in FEATURES:
            raise UsageError(f"unknown feature {name!r}", hint=f"features: {', '.join(FEATURES)}")
        if tier is not None:
            t = self.tiers.get(str(tier))
            return Counter(t.features[name]) if t else Counter()
        total: Counter = Counter()
        for t in self.tiers.values():
            total.update(t.features[name])
        return total

    def to_dict(self) -> dict[str, Any]:
        return {"path": self.label, "paths": list(self.paths), "files": self.files, "tasks": self.tasks,
                "twins_skipped": self.twins_skipped, "skipped": self.skipped,
                "overall": {"tasks": self.tasks, "partial_support_tasks": self.partial_support_tasks,
                            "min_support_ratio": self.min_support_ratio,
                            "min_pick_clearance_m": _round_m(self.min_pick_clearance_m)},
                "tiers": {k: t.to_dict() for k, t in self.tiers.items()}}


@dataclass(frozen=True)
class TaskFeatures:
    """The features of one task (see the module docstring)."""

    bricks: int
    layers: int
    support_ratios: tuple[float, ...]
    supporters: tuple[int, ...]
    types: tuple[str, ...]
    colors: tuple[str, ...]
    yaws: tuple[float | int, ...]
    footprint_span_studs: float | int | None
    has_initial: bool
    min_pick_clearance_m: float | None


# ---------------------------------------------------------------- per task


def _num(v: float, ndigits: int) -> float | int:
    """Round; return an int when the value is integral (so labels read ``2``, not ``2.0``)."""
    r = round(float(v), ndigits) + 0.0
    return int(r) if r.is_integer() else r


def _min(a: float | None, b: float) -> float:
    return b if a is None else min(a, b)


def _min_all(values: Iterable[float | None]) -> float | None:
    vals = [v for v in values if v is not None]
    return min(vals) if vals else None


def _round_m(v: float | None) -> float | None:
    return None if v is None else round(v, 7)


def _mm_bin(metres: float) -> int:
    # 1e-9 mm guards against 0.034 m landing in the 33-mm bin through float noise
    return int(math.floor(metres * 1000.0 + 1e-9))


def min_pick_clearance(bricks: Sequence, profile: WorkspaceProfile) -> float | None:
    """Smallest edge-to-edge gap (m) between two bricks' body footprints at their exact yaws (0 where two overlap).

    The gap is :func:`wbm_gen.model.geometry.body_separation`, the one the
    ``pick_clearance`` validator checks. None for fewer than 2 bricks.
    """
    seps = [sep for _, _, sep in body_separations(bricks, profile)]
    return max(0.0, min(seps)) if seps else None


def task_features(task: Task, profile: WorkspaceProfile) -> TaskFeatures:
    """Compute one task's features.

    Raises:
        TaskError: a brick type is not in the profile's catalog.
    """
    for section in (task.blocks, task.initial_blocks or ()):
        for b in section:
            if b.type not in profile.brick_types:
                raise TaskError(f"brick {b.name!r} has unknown type {b.type!r} "
                                f"(profile knows {', '.join(sorted(profile.brick_types))})", file=task.path)
    bricks = task.blocks
    layout = GridLayout.of(bricks, profile)
    ratios: list[float] = []
    supporters: list[int] = []
    for idx, k in enumerate(layout.layers):
        if k > 0:
            ratios.append(round(layout.supported_fraction(idx), 4) + 0.0)
            supporters.append(len(layout.supporters(idx)))
    span = None
    if bricks:
        rects = [stud_rect(b, profile) for b in bricks]
        ext = max(max(r.xmax for r in rects) - min(r.xmin for r in rects),
                  max(r.ymax for r in rects) - min(r.ymin for r in rects))
        span = _num(ext / profile.stud_pitch, 3)
    clearance = None
    if task.initial_blocks is not None:
        clearance = min_pick_clearance(task.initial_blocks, profile)
    return TaskFeatures(
        bricks=len(bricks), layers=len(set(layout.layers)), support_ratios=tuple(ratios),
        supporters=tuple(supporters), types=tuple(b.type for b in bricks),
        colors=tuple(b.color for b in bricks), yaws=tuple(_num(b.yaw % 360.0, 6) for b in bricks),
        footprint_span_studs=span, has_initial=task.initial_blocks is not None,
        min_pick_clearance_m=clearance)


# ---------------------------------------------------------------- collecting


def tier_of(path: str | Path) -> str:
    """Tier key of a file: N of its innermost ``tierN`` folder (the task-set rule), else ``"unknown"``."""
    t = tier_from_path(path)
    return UNKNOWN_TIER if t is None else str(t)


def tier_sort_key(key: str) -> tuple[int, int, str]:
    return (0, int(key), "") if key.isdigit() else (1, 0, key)


def _message(path: Path, exc: BaseException) -> str:
    if isinstance(exc, WbmError):
        text = str(exc)
        return text if exc.file else f"{path}: {text}"
    return f"{path}: cannot analyse: {exc!r}"


def collect_stats(paths: str | Path | Iterable[str | Path], profile: WorkspaceProfile | None = None) -> SetStats:
    """Read the task files under ``paths`` and compute per-tier statistics.

    Args:
        paths: A file or folder, or several.
        profile: Workspace profile (stud grid, brick catalog); default: the shipped one.

    Returns:
        A :class:`SetStats`; files that cannot be read are counted in ``skipped``
        and described in ``warnings``. A set with no readable task has ``tasks == 0``.

    Raises:
        UsageError: a path does not exist.
    """
    if isinstance(paths, (str, Path)):
        paths = [paths]
    paths = list(paths)
    prof = profile or load_profile()
    tasks = load_taskset(paths)
    stats = SetStats(paths=tuple(str(p) for p in paths), files=sum(len(t.files) for t in tasks))

    def read(f: Path) -> Task | None:
        try:
            return load_task(f)
        except (WbmError, OSError, ValueError, TypeError, RecursionError) as exc:
            stats.skipped += 1
            stats.warnings.append(_message(f, exc))
            return None

    tiers: dict[str, TierStats] = {}
    for ref in tasks:
        counted: list[Task] = []
        truth = read(ref.ground_truth) if ref.ground_truth is not None else None
        target = read(ref.target) if ref.target is not None else None
        if truth is not None:
            counted.append(truth)
        if target is not None:
            if truth is None:
                counted.append(target)
            elif target.blocks == truth.blocks:
                stats.twins_skipped += 1
            else:
                stats.warnings.append(f"{ref.target}: blocks differ from its ground_truth twin {ref.ground_truth}; "
                                      "counting both")
                counted.append(target)
        for task in counted:
            try:
                tf = task_features(task, prof)
            except (WbmError, KeyError, ValueError, TypeError, ZeroDivisionError, OverflowError) as exc:
                stats.skipped += 1
                stats.warnings.append(_message(Path(task.path or ref.key), exc))
                continue
            tiers.setdefault(UNKNOWN_TIER if ref.tier is None else str(ref.tier), TierStats()).add(tf)
    stats.tiers = {k: tiers[k] for k in sorted(tiers, key=tier_sort_key)}
    return stats


# ---------------------------------------------------------------- comparing


def _value_key(v: Any) -> tuple:
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return (0, float(v), "")
    return (1, 0.0, str(v))


def value_label(v: Any) -> str:
    """String label of a feature value (``2``, ``0.625``, ``brick_4x2``)."""
    if isinstance(v, float):
        return repr(v)
    return str(v)


def counter_to_dict(c: Mapping[Any, int]) -> dict[str, int]:
    """Counter -> {label: count}, labels sorted by value."""
    return {value_label(v): int(c[v]) for v in sorted(c, key=_value_key) if c[v]}


def _coarsen(c: Mapping[Any, int], width: int | None) -> dict[Any, int]:
    if not width:
        return dict(c)
    out: dict[Any, int] = {}
    for v, n in c.items():
        lo = int(math.floor(float(v) / width) * width)
        out[lo] = out.get(lo, 0) + n
    return out


#: Smallest expected count per bin the chi-square test is run with.
MIN_EXPECTED = 5


def _merge_for_expected(ra: list[int], rb: list[int]) -> list[list[int]]:
    """Merge neighbouring bins of a 2 x k table until every expected count is >= MIN_EXPECTED."""
    na, nb = sum(ra), sum(rb)
    need = MIN_EXPECTED * (na + nb) / min(na, nb)  # column total that gives the smaller row expected >= 5
    out_a: list[int] = []
    out_b: list[int] = []
    ca = cb = 0
    for x, y in zip(ra, rb):
        ca, cb = ca + x, cb + y
        if ca + cb >= need:
            out_a.append(ca)
            out_b.append(cb)
            ca = cb = 0
    if ca or cb:  # a short tail joins the last bin
        if out_a:
            out_a[-1] += ca
            out_b[-1] += cb
        else:
            out_a.append(ca)
            out_b.append(cb)
    return [out_a, out_b]


def compare_counts(a: Mapping[Any, int], b: Mapping[Any, int], bin_width: int | None = None) -> dict[str, Any]:
    """Total-variation distance and chi-square p-value of two histograms.

    Args:
        a, b: Value -> count.
        bin_width: Merge numeric values into bins ``[k*w, (k+1)*w)`` first (labelled ``"lo-hi"``).

    Returns:
        ``{"tvd", "p_value", "chi2", "dof", "n": [na, nb], "bins": {label: [ca, cb]}, "test_bins"}``;
        ``tvd``/``p_value``/``chi2``/``dof`` are None when a side is empty, and a
        single non-empty bin gives ``p_value`` 1.0. The tvd is over the bins as
        listed; the chi-square test first merges neighbouring bins until every
        expected count is >= 5 (the test's usual validity condition), and
        ``test_bins`` says how many bins it used.
    """
    from scipy.stats import chi2_contingency

    a2, b2 = _coarsen(a, bin_width), _coarsen(b, bin_width)
    keys = sorted((k for k in set(a2) | set(b2) if a2.get(k, 0) or b2.get(k, 0)), key=_value_key)
    rows = [[int(a2.get(k, 0)) for k in keys], [int(b2.get(k, 0)) for k in keys]]
    na, nb = sum(rows[0]), sum(rows[1])
    label = (lambda k: f"{k}-{k + bin_width}") if bin_width else value_label
    out: dict[str, Any] = {"tvd": None, "p_value": None, "chi2": None, "dof": None, "n": [na, nb], "test_bins": 0,
                           "bins": {label(k): [ca, cb] for k, ca, cb in zip(keys, rows[0], rows[1])}}
    if na == 0 or nb == 0:
        return out
    out["tvd"] = 0.5 * sum(abs(ca / na - cb / nb) for ca, cb in zip(rows[0], rows[1]))
    merged = _merge_for_expected(rows[0], rows[1])
    out["test_bins"] = len(merged[0])
    if len(merged[0]) < 2:
        out.update(p_value=1.0, chi2=0.0, dof=0)
        return out
    res = chi2_contingency(merged)
    chi2, p, dof = float(res[0]), float(res[1]), int(res[2])
    if not math.isfinite(p):  # pragma: no cover - cannot happen with non-zero margins
        p = 1.0
    out.update(p_value=min(1.0, max(0.0, p)), chi2=chi2, dof=dof)
    return out


def compare_stats(a: SetStats, b: SetStats) -> dict[str, dict[str, dict[str, Any]]]:
    """Compare two sets per tier and feature: ``{tier: {feature: compare_counts(...)}}``.

    Covers the union of both sets' tiers; a tier missing on one side gets
    ``None`` statistics. See :func:`compare_counts` for each entry.
    """
    keys = sorted(set(a.tiers) | set(b.tiers), key=tier_sort_key)
    out: dict[str, dict[str, dict[str, Any]]] = {}
    for t in keys:
        out[t] = {name: compare_counts(a.feature(name, t), b.feature(name, t), COMPARE_BIN_WIDTH.get(name))
                  for name in FEATURES}
    return out


# ---------------------------------------------------------------- rendering


def to_json_dict(sets: SetStats | Sequence[SetStats], comparison: Mapping | None = None) -> dict[str, Any]:
    """The JSON document of ``wbm-gen stats --format json`` (shape in the module docstring)."""
    if isinstance(sets, SetStats):
        sets = [sets]
    return {"format": "wbm-gen-stats", "version": 1, "sets": [s.to_dict() for s in sets],
            "compare": None if comparison is None else dict(comparison)}


def _n(count: int, noun: str) -> str:
    return f"{count} {noun}" + ("" if count == 1 else "s")


def _fmt_m(v: float | None) -> str:
    return "-" if v is None else f"{v:.4f} m"


def _fmt_ratio(v: float | None) -> str:
    return "-" if v is None else f"{v:.3f}"


def _range(c: Counter) -> str:
    nums = [v for v in c if isinstance(v, (int, float))]
    if not nums:
        return "-"
    lo, hi = min(nums), max(nums)
    return value_label(lo) if lo == hi else f"{value_label(lo)}-{value_label(hi)}"


def render_set_text(s: SetStats) -> str:
    """A readable per-tier summary table and each tier's distributions."""
    head = (f"{s.label}: {_n(s.tasks, 'task')} from {_n(s.files, 'file')}"
            f" ({s.twins_skipped} benchmark_tasks twins counted once, {s.skipped} skipped)")
    rows = []
    for k, t in s.tiers.items():
        f = t.features
        rows.append([k, str(t.tasks), _range(f["bricks_per_task"]), _range(f["layers_per_task"]),
                     str(t.partial_support_tasks), _fmt_ratio(t.min_support_ratio),
                     _range(f["supporters_per_brick"]), _range(f["footprint_span_studs"]),
                     _fmt_m(t.min_pick_clearance_m)])
    rows.append(["all", str(s.tasks), _range(s.feature("bricks_per_task")), _range(s.feature("layers_per_task")),
                 str(s.partial_support_tasks), _fmt_ratio(s.min_support_ratio),
                 _range(s.feature("supporters_per_brick")), _range(s.feature("footprint_span_studs")),
                 _fmt_m(s.min_pick_clearance_m)])
    lines = [head, ""]
    lines += render_table(["tier", "tasks", "bricks", "layers", "partial", "min support", "supporters",
                           "span studs", "min pick gap"], rows, align="l")
    lines.append("(partial: tasks with a brick < 100 % supported; supporters: per upper brick)")
    width = max(len(n) for n in FEATURES)
    for k, t in s.tiers.items():
        lines += ["", f"tier {k}: {_n(t.tasks, 'task')} ({t.tasks_with_initial_blocks} with initial_blocks)"]
        for name in FEATURES:
            c = t.features[name]
            body = " ".join(f"{lab}:{n}" for lab, n in counter_to_dict(c).items()) or "-"
            prefix = f"  {name.ljust(width)}  "
            lines += textwrap.wrap(body, width=100, initial_indent=prefix,
                                   subsequent_indent=" " * len(prefix), break_on_hyphens=False)
    return "\n".join(lines) + "\n"


def _fmt_p(p: float | None) -> str:
    if p is None:
        return "-"
    return f"{p:.3f}" if p >= 1e-3 else f"{p:.1e}"


def render_compare_text(comparison: Mapping[str, Mapping[str, Mapping[str, Any]]],
                        label_a: str = "A", label_b: str = "B") -> str:
    """Per tier and feature: tvd, p-value, bins and a verdict at :data:`ALPHA`."""
    lines = [f"compare A = {label_a}", f"   with B = {label_b}",
             f"(tvd: total-variation distance; p: chi-square p-value on binned counts; differ: p < {ALPHA})"]
    for t, feats in comparison.items():
        na, nb = feats["bricks_per_task"]["n"] if "bricks_per_task" in feats else (1, 1)
        if na == 0 or nb == 0:
            side = "B" if na == 0 else "A"
            lines += ["", f"tier {t}: only in {side} ({_n(max(na, nb), 'task')}); nothing to compare"]
            continue
        rows = []
        for name, r in feats.items():
            if r["tvd"] is None:
                verdict = "no data"
            else:
                verdict = "differ" if r["p_value"] < ALPHA else "indistinguishable"
            rows.append([name, f"{r['n'][0]}/{r['n'][1]}", "-" if r["tvd"] is None else f"{r['tvd']:.3f}",
                         _fmt_p(r["p_value"]), str(len(r["bins"])), verdict])
        lines += ["", f"tier {t}"]
        lines += ["  " + x for x in render_table(["feature", "n A/B", "tvd", "p", "bins", "verdict"], rows, align="l")]
    return "\n".join(lines) + "\n"


def render_text(sets: SetStats | Sequence[SetStats], comparison: Mapping | None = None) -> str:
    """Text report: each set's tables, then the comparison (if any)."""
    if isinstance(sets, SetStats):
        sets = [sets]
    parts = [render_set_text(s) for s in sets]
    if comparison is not None:
        labels = [s.label for s in sets] + ["A", "B"]
        parts.append(render_compare_text(comparison, labels[0], labels[1]))
    return "\n".join(parts)


__all__ = ["ALPHA", "COMPARE_BIN_WIDTH", "FEATURES", "FEATURE_UNITS", "SetStats", "TaskFeatures", "TierStats",
           "collect_stats", "compare_counts", "compare_stats", "counter_to_dict",
           "min_pick_clearance", "render_compare_text", "render_set_text", "render_text", "task_features",
           "tier_of", "to_json_dict", "value_label"]
