"""The runner's tables: per-tier summaries of run records, and one line per task."""

from __future__ import annotations

from typing import Any, Sequence

from ...model import table
from ..robots import ROBOTS
from ..sensors.accuracy import pool_accuracy
from ..sensors.perception import CAMERA, NOISY, ORACLE
from .record import ERROR, INFEASIBLE, RAN, ROBOT, RunRecord

def _as_dicts(records: Sequence[RunRecord | dict[str, Any]]) -> list[dict[str, Any]]:
    return [r.to_dict() if isinstance(r, RunRecord) else r for r in records]


def summary_rows(records: Sequence[RunRecord | dict[str, Any]]) -> list[dict[str, Any]]:
    """Per-tier rows: tasks, ran, infeasible, errors, success rate and mean accuracy / violations over run tasks."""
    records = _as_dicts(records)
    groups: dict[Any, list[dict[str, Any]]] = {}
    for r in records:
        groups.setdefault(r["tier"], []).append(r)
    rows = []
    for tier in sorted(groups, key=lambda t: (t is None, t or 0)):
        rows.append(_row(tier, groups[tier]))
    rows.append(_row("total", list(records)))
    return rows


def _row(tier, rs):
    scored = [r["score"] for r in rs if r["status"] == RAN and r["score"]]
    mean = (lambda xs: (sum(xs) / len(xs)) if xs else None)
    return {"tier": tier, "tasks": len(rs), "ran": sum(r["status"] == RAN for r in rs),
            "infeasible": sum(r["status"] == INFEASIBLE for r in rs), "errors": sum(r["status"] == ERROR for r in rs),
            "success": mean([1.0 if s["success"] else 0.0 for s in scored]),
            "accuracy": mean([s["accuracy"] for s in scored]),
            "violations": mean([s["stability_violation_rate"] for s in scored]),
            "sim_s": sum(r["sim_s"] for r in rs), "wall_s": sum(r["wall_s"] for r in rs),
            "perception": pool_accuracy((r.get("perception") or {}).get("accuracy") for r in rs if r["status"] == RAN)}


def render_table(records: Sequence[RunRecord | dict[str, Any]], fmt: str = "text") -> str:
    """The per-tier table (``text`` | ``markdown``), then one line per task that did not succeed, with its
    triage class (:mod:`.triage`)."""
    from .triage import first_bad_step, triage

    records = _as_dicts(records)
    rows = summary_rows(records)
    pct = (lambda v: "-" if v is None else f"{100 * v:.1f}%")
    num = (lambda v: "-" if v is None else f"{v:.3f}")
    head = ["tier", "tasks", "ran", "infeasible", "errors", "success", "accuracy", "violations", "sim s", "wall s"]
    body = [[str(r["tier"]), str(r["tasks"]), str(r["ran"]), str(r["infeasible"]), str(r["errors"]),
             pct(r["success"]), num(r["accuracy"]), num(r["violations"]), f"{r['sim_s']:.1f}", f"{r['wall_s']:.1f}"]
            for r in rows]
    if any((r.get("perception") or {}).get("name", ORACLE) != ORACLE for r in records):
        # the perception's error against the truth (a diagnostic): median / p95 over every pose it reported
        head += ["perception mm p50/p95", "yaw deg p50/p95"]
        for row, r in zip(body, rows):
            a = r["perception"]
            row += (["-", "-"] if a is None else
                    [f"{a['planar_mm']['median']:.2f}/{a['planar_mm']['p95']:.2f}",
                     f"{a['yaw_deg']['median']:.2f}/{a['yaw_deg']['p95']:.2f}"])
    lines = table.render_table(head, body, fmt, align="r")
    notes = []
    for r in records:
        if r["status"] == ERROR:
            notes.append(f"{r['task']}: error: {r['error']}")
        elif r["status"] == INFEASIBLE:
            notes.append(f"{r['task']}: certified infeasible, not run: {r['error']}")
        elif r["score"] and not r["score"]["success"]:
            bad = first_bad_step(r)
            where = f"step {bad['step']} ({bad['name']}): {bad['status']}: {bad['detail']}" if bad else \
                "every step placed as observed; the structure moved afterwards"
            warn = r.get("physics_warnings") or {}
            extra = f"; MuJoCo warnings {', '.join(f'{k} x{v}' for k, v in sorted(warn.items()))}" if warn else ""
            evs = [e for e in r.get("events") or [] if e["kind"] != "mujoco_warning"]
            if evs:
                shown = "; ".join(_event_line(e) for e in evs[:3])
                extra += f"; events: {shown}" + (f" and {len(evs) - 3} more" if len(evs) > 3 else "")
            t = triage(r)
            cls = f" [{t[0]}]" if t else ""
            notes.append(f"{r['task']}: failed{cls} (accuracy {r['score']['accuracy']:.2f}); first bad {where}{extra}")
    if notes:
        lines += ["", *notes]
    lines.append("")
    kinds = sorted({_perception_line(r) for r in records if r["status"] == RAN}) or [_perception_line({})]
    robots = sorted({r.get("robot", ROBOT) for r in records}) or [ROBOT]
    lines += [f"robot: {name} ({ROBOTS.get(name, '?')})" for name in robots] + [f"perception: {k}" for k in kinds]
    return "\n".join(lines)


def _event_line(e: dict[str, Any]) -> str:
    from .events import Event

    return Event(e["kind"], e["brick"], e["t0"], e["t1"], e["value"], e.get("state", "")).line()


def _perception_line(r: dict[str, Any]) -> str:
    p = r.get("perception") or {"name": ORACLE}
    if p.get("name") == NOISY:
        return (f"noisy: a per-brick bias of {p['bias_mm']:g} mm per axis and {p['yaw_bias_deg']:g} deg held while a "
                f"brick stays put, plus a per-look jitter of {p['jitter_mm']:g} mm and {p['yaw_jitter_deg']:g} deg "
                f"(seed {p.get('seed')})")
    if p.get("name") == CAMERA:
        return f"{p.get('note', 'camera')} (seed {p.get('seed')})"
    return "oracle: exact brick poses read from the simulator (through the perception module)"
