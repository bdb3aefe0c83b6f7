"""Benchmark: the runner's success per tier as the perception's error grows: oracle, a biased pose estimator, cameras.

Run: ``python benchmarks/noise_sweep.py [--robot panda|hand] [--tiers 1,2,3,4] [--limit 20] [--sample-12 10]
[--levels oracle,0.5,1,2,camera] [--jitter 0.3] [--workers 2]``.

Each level is a perception: ``oracle``; a number B, the noisy perception with a bias per brick of B mm per axis
and B deg of yaw plus a per-look jitter of ``--jitter`` mm / deg (``wbm-gen run --perception noisy
--pose-bias-mm B --yaw-bias-deg B --pose-jitter-mm J --yaw-jitter-deg J``); ``camera``, poses estimated from
rendered RGB-D images. Every certified task of the chosen released tiers (the first ``--limit`` per tier of
tiers 3-4; tiers 1-2 ``--sample-12`` tasks each, evenly spaced) is run; one table gives per level and tier the
success rate over the tasks certified feasible, the mean accuracy, and the perception's error against the truth
(median / p95, planar mm and yaw deg, over every pose it reported: a diagnostic). The perception's draws come
from seed 0 and the task key, so a level is the same draw every time. Issue 19's target: >= 90 % of the
certified tasks of each tier at bias 1 mm / 1 deg with jitter 0.3 mm / 0.3 deg.

Measured (2026-12-25, 2-core machine, 2 workers, Panda), ``--levels 1``: 10/10, 10/10, 17/20, 19/19 (tier4/task_001
infeasible) = 100 / 100 / 85.0 / 100 %, perception error p50 / p95 1.17-1.41 / 2.25-2.81 mm, 11 min wall; the
three tier-3 failures are bricks set between two placed neighbours. ``--levels camera --limit 3 --sample-12 3
--workers 1``: 2/3, 3/3, 2/3, 2/2. The oracle level uses ``wbm-gen run``'s default assumed errors (1 mm bias);
``benchmarks/run_release.py`` runs the oracle with the looks trusted.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

from wbm_gen.model.dataset import default_dataset  # noqa: E402
from wbm_gen.model.table import render_table  # noqa: E402
from wbm_gen.sim.run.report import summary_rows  # noqa: E402
from wbm_gen.sim.run.runner import INFEASIBLE, RAN, run_files  # noqa: E402
from wbm_gen.sim.sensors.perception import perception_spec  # noqa: E402


def _tasks(dataset: Path, tier: int, limit: int | None, sample: int | None) -> list[Path]:
    files = sorted((dataset / "ground_truth" / f"tier{tier}").glob("task_*.yaml"))
    if sample and tier in (1, 2):
        step = max(1, len(files) // sample)
        return files[::step][:sample]
    return files[:limit] if limit else files


def _spec(level: str, jitter: float):
    if level in ("oracle", "camera"):
        return perception_spec(level)
    b = float(level)
    return perception_spec("noisy", bias_mm=b, yaw_bias_deg=b, jitter_mm=jitter, yaw_jitter_deg=jitter)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataset", default=str(default_dataset()))
    ap.add_argument("--robot", choices=("panda", "hand"), default="panda")
    ap.add_argument("--tiers", default="1,2,3,4")
    ap.add_argument("--limit", type=int, default=20, help="first N tasks of each of tiers 3-4")
    ap.add_argument("--sample-12", type=int, default=10, help="tasks of tiers 1-2, evenly spaced")
    ap.add_argument("--levels", default="oracle,0.5,1,2,camera",
                    help="perceptions: oracle, camera, or a noisy bias B (mm per axis and deg of yaw)")
    ap.add_argument("--jitter", type=float, default=0.3, help="the noisy levels' per-look jitter, mm and deg")
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args()
    tiers = [int(t) for t in a.tiers.split(",")]
    files = [f for t in tiers for f in _tasks(Path(a.dataset), t, a.limit, a.sample_12)]
    rows = []
    for level in a.levels.split(","):
        spec = _spec(level, a.jitter)
        t0 = time.perf_counter()
        records = run_files(files, workers=a.workers, robot=a.robot, perception=spec,
                            progress=lambda d, n: print(f"\r{level}: {d}/{n}", end="", file=sys.stderr, flush=True))
        print(file=sys.stderr)
        wall = time.perf_counter() - t0
        by_tier = {r["tier"]: r for r in summary_rows(records)}
        for t in tiers:
            rs = [r for r in records if r.tier == t]
            ok = sum(1 for r in rs if r.status == RAN and r.score and r.score["success"])
            certified = len(rs) - sum(1 for r in rs if r.status == INFEASIBLE)
            row, acc = by_tier[t], by_tier[t]["perception"]
            err = ("-", "-") if acc is None else (f"{acc['planar_mm']['median']:.2f}/{acc['planar_mm']['p95']:.2f}",
                                                  f"{acc['yaw_deg']['median']:.2f}/{acc['yaw_deg']['p95']:.2f}")
            rows.append([level, str(t), str(len(rs)), str(certified), str(ok),
                         f"{100 * ok / certified:.1f}%" if certified else "-",
                         "-" if row["accuracy"] is None else f"{row['accuracy']:.3f}", *err, f"{wall / 60:.1f}"])
        for r in records:
            if r.status == RAN and r.score and not r.score["success"]:
                tri = r.to_dict()["triage"]
                print(f"  {level}: {r.task} failed [{tri['class']}] {tri['why']}", file=sys.stderr)
    head = ["perception", "tier", "tasks", "certified", "success", "rate", "accuracy", "error mm p50/p95",
            "yaw deg p50/p95", "level wall min"]
    print("\n".join(render_table(head, rows, "text", align="r")))
    print(f"\nrobot {a.robot}; noisy levels: bias B mm / B deg, jitter {a.jitter:g} mm / {a.jitter:g} deg; target: "
          ">= 90 % of the certified tasks of each tier at bias 1")
    return 0


if __name__ == "__main__":
    sys.exit(main())
