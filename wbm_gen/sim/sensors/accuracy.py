"""Perception accuracy: a run's pose errors against the truth, summarised, and pooled over runs (a diagnostic)."""

from __future__ import annotations

from typing import Iterable, Mapping, Sequence

import numpy as np

#: The quantiles a run keeps of each error (so that runs pool into one distribution without keeping every look).
QUANTILES = tuple(np.linspace(0.0, 1.0, 21).round(2))


def summarise_errors(errors: Sequence[tuple[float, float]]) -> dict:
    """A run's perception errors: how many reports, median and p95 of the planar (mm) and yaw (deg) errors, and
    their :data:`QUANTILES` (for :func:`pool_accuracy`).

    Args:
        errors: (planar error m, yaw error deg) of every pose the perception reported
            (:attr:`~wbm_gen.sim.sensors.perception.Perception.errors`).
    """
    if not len(errors):
        return {"reports": 0}
    e = np.asarray(errors, float)
    mm, deg = e[:, 0] * 1000.0, e[:, 1]
    out: dict = {"reports": int(len(e))}
    for label, v in (("planar_mm", mm), ("yaw_deg", deg)):
        q = np.quantile(v, QUANTILES)
        out[label] = {"median": round(float(np.median(v)), 4), "p95": round(float(np.quantile(v, 0.95)), 4),
                      "quantiles": [round(float(x), 4) for x in q]}
    return out


def pool_accuracy(summaries: Iterable[Mapping | None]) -> dict | None:
    """The median and p95 over several runs' summaries (each run's quantiles pooled, weighted by its reports);
    None when no run reported a pose."""
    rows = [s for s in summaries if s and s.get("reports")]
    if not rows:
        return None
    out: dict = {"reports": sum(int(s["reports"]) for s in rows)}
    for label in ("planar_mm", "yaw_deg"):
        vals = np.concatenate([np.asarray(s[label]["quantiles"], float) for s in rows])
        w = np.concatenate([np.full(len(QUANTILES), float(s["reports"])) for s in rows])
        order = np.argsort(vals)
        cum = np.cumsum(w[order]) / w.sum()
        pick = lambda p: float(vals[order][min(len(vals) - 1, int(np.searchsorted(cum, p)))])  # noqa: E731
        out[label] = {"median": round(pick(0.5), 4), "p95": round(pick(0.95), 4)}
    return out
