"""Renderers of :class:`Results`: text, JSON, CSV and markdown in the layout of the paper's Table 2.

Table 2 layout: one row per metric (success, execution accuracy, planning
time, wall time, stability violation rate; perception rows when reported),
one column per tier and an Overall column (unweighted mean of the tier means).
Rates are shown in percent, times in seconds; a metric no task reports is ``-``.
"""

from __future__ import annotations

import csv
import io

from ..model.final_state import Results, TaskScore
from ..model.io import dump_json
from ..model.table import render_table

FORMATS = ("text", "json", "csv", "markdown")

#: (metric key, row label, scale, decimals) in the paper's row order.
ROWS = (("success", "Success rate (%)", 100.0, 1),
        ("accuracy", "Execution accuracy (%)", 100.0, 1),
        ("planning_s", "Planning time (s)", 1.0, 2),
        ("wall_s", "Wall time (s)", 1.0, 2),
        ("stability_violation_rate", "Stability violation rate (%)", 100.0, 1),
        ("perception_recall", "Perception recall (%)", 100.0, 1),
        ("perception_position_error_m", "Perception position error (mm)", 1000.0, 1),
        ("perception_yaw_error_deg", "Perception yaw error (deg)", 1.0, 1))
_OPTIONAL = {"planning_s", "wall_s", "perception_recall", "perception_position_error_m", "perception_yaw_error_deg"}


def _fmt(value: float | None, scale: float, decimals: int) -> str:
    return "-" if value is None else f"{value * scale:.{decimals}f}"


def table2(results: Results) -> tuple[list[str], list[list[str]]]:
    """Header and rows of the summary in Table 2 layout (optional rows only when any tier reports them)."""
    cols = [*results.tiers, results.overall]
    header = ["Metric", *(c.label for c in cols)]
    rows = []
    for key, label, scale, dec in ROWS:
        values = [c.metrics.get(key) for c in cols]
        if key in _OPTIONAL and key.startswith("perception") and all(v is None for v in values):
            continue
        rows.append([label, *(_fmt(v, scale, dec) for v in values)])
    rows.append(["Tasks (scored / missing / errors)", *(f"{c.tasks} ({c.scored}/{c.missing}/{c.errors})"
                                                       for c in cols)])
    return header, rows


def _task_cells(t: TaskScore) -> list[str]:
    return [t.task, t.status, "1" if t.success else "0", f"{t.accuracy * 100:.1f}",
            f"{t.stability_violation_rate * 100:.1f}", _fmt(t.planning_s, 1, 2), _fmt(t.wall_s, 1, 2)]


TASK_HEADER = ["Task", "Status", "Success", "Accuracy (%)", "Violations (%)", "Planning (s)", "Wall (s)"]


def render_text(results: Results, verbose: bool = False) -> str:
    """Summary table, then the tasks that are not a full success with their reasons."""
    header, rows = table2(results)
    lines = render_table(header, rows)
    bad = [t for t in results.tasks if not t.success or t.accuracy < 1 or t.stability_violation_rate > 0]
    shown = results.tasks if verbose else bad
    if shown:
        lines += ["", *render_table(TASK_HEADER, [_task_cells(t) for t in shown])]
    if bad:
        lines += ["", "Reasons:"]
        for t in bad:
            for f in t.failures:
                lines.append(f"  {t.task}: {f}")
    for t in results.missing:
        lines.append(f"missing final state: {t.task} ({t.ground_truth})")
    for t in results.errors:
        lines.append(f"error: {t.error}")
    for p in results.unpaired:
        lines.append(f"unpaired final state (no ground truth, not scored): {p}")
    lines.append(f"{len(results.tasks)} tasks: {sum(t.success for t in results.tasks)} succeeded, "
                 f"{len(results.missing)} missing, {len(results.errors)} errors")
    return "\n".join(lines) + "\n"


def render_markdown(results: Results) -> str:
    """Table 2 as a markdown table, then a per-task table; pastes as-is into a README or paper draft."""
    header, rows = table2(results)
    lines = [*render_table(header, rows, "markdown"), "",
             *render_table(TASK_HEADER, [_task_cells(t) for t in results.tasks], "markdown", align="ll" + "r" * 5)]
    if results.missing:
        lines += ["", "Missing final states (counted as failures): "
                  + ", ".join(f"`{t.task}`" for t in results.missing)]
    if results.errors:
        lines += ["", "Malformed inputs (counted as failures):", *(f"- `{t.task}`: {t.error}" for t in results.errors)]
    return "\n".join(lines) + "\n"


CSV_HEADER = ["row", "tier", "task", "status", "success", "accuracy", "stability_violation_rate", "planning_s",
              "wall_s", "connections", "connections_ok", "bricks", "bricks_ok", "bricks_in_area",
              "bricks_detached", "extra_bricks", "perception_recall", "perception_position_error_m",
              "perception_yaw_error_deg"]


def render_csv(results: Results) -> str:
    """One row per task (``row=task``), then one per tier (``row=tier``) and ``row=overall``; rates in [0, 1]."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(CSV_HEADER)
    num = lambda v: "" if v is None else repr(float(v)) if isinstance(v, float) else str(v)  # noqa: E731
    for t in results.tasks:
        p = t.perception
        w.writerow(["task", num(t.tier), t.task, t.status, int(t.success), num(t.accuracy),
                    num(t.stability_violation_rate), num(t.planning_s), num(t.wall_s), t.connections,
                    t.connections_ok, t.bricks, t.bricks_ok, t.bricks_in_area, t.bricks_detached, t.extra_bricks,
                    num(None if p is None else p.recall), num(None if p is None else p.position_error_m),
                    num(None if p is None else p.yaw_error_deg)])
    for s in [*results.tiers, results.overall]:
        m = s.metrics
        w.writerow(["overall" if s is results.overall else "tier", num(s.tier), s.label,
                    f"{s.scored}/{s.missing}/{s.errors}", num(m["success"]), num(m["accuracy"]),
                    num(m["stability_violation_rate"]), num(m["planning_s"]), num(m["wall_s"]),
                    "", "", "", "", "", "", "", num(m["perception_recall"]),
                    num(m["perception_position_error_m"]), num(m["perception_yaw_error_deg"])])
    return buf.getvalue()


def render_json(results: Results) -> str:
    """The results document (validated by ``schema/results.schema.json``)."""
    return dump_json(results.to_dict())


def render(results: Results, fmt: str, verbose: bool = False) -> str:
    """Render in one of :data:`FORMATS`."""
    if fmt == "json":
        return render_json(results)
    if fmt == "csv":
        return render_csv(results)
    if fmt == "markdown":
        return render_markdown(results)
    return render_text(results, verbose=verbose)
