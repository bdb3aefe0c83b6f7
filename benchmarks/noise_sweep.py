"""Benchmark: the runner's success per tier as the perception's pose error grows (issue 11).

Run: ``python benchmarks/noise_sweep.py [--robot panda|hand] [--tiers 3,4] [--limit N] [--sample-12 N]
[--levels 0,1,2,3] [--workers 2]``.

For each noise level L (planar standard deviation L mm per axis and yaw L deg, per observation:
``wbm-gen run --perception noisy --pose-noise-mm L --yaw-noise-deg L``; level 0 is the oracle), every
certified task of the chosen released tiers (the first ``--limit`` per tier, if given; tiers 1-2 only
``--sample-12`` tasks each, evenly spaced) is run and the success rate per tier printed, over the tasks
certified feasible (certified-infeasible tasks are counted apart). The perception's errors are drawn from
seed 0 and the task key, so a level is the same draw every time. The issue's target: >= 90 % of the
certified tasks of each tier at 1 mm / 1 deg.

Measured (2026-12-16, 2-core machine, 2 workers, Panda): ``--tiers 1,2,3,4 --limit 20 --sample-12 10 --levels 1``:
10/10, 10/10, 19/20, 19/19 (tier4/task_001 infeasible) = 100 / 100 / 95.0 / 100 % at 1 mm / 1 deg, 3.3 min wall;
level 0 is the oracle release run (benchmarks/run_release.py: 100 / 99 / 100 / 99 %).
``--limit 10 --sample-12 5 --levels 2,3``: 2 mm 100 / 100 / 80.0 / 88.9 %, 3 mm 80.0 / 80.0 / 70.0 / 44.4 %
(3.3 min per level).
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
from wbm_gen.sim.run.runner import INFEASIBLE, RAN, run_files  # noqa: E402


def _tasks(dataset: Path, tier: int, limit: int | None, sample: int | None) -> list[Path]:
    files = sorted((dataset / "ground_truth" / f"tier{tier}").glob("task_*.yaml"))
    if sample and tier in (1, 2):
        step = max(1, len(files) // sample)
        return files[::step][:sample]
    return files[:limit] if limit else files


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataset", default=str(default_dataset()))
    ap.add_argument("--robot", choices=("panda", "hand"), default="panda")
    ap.add_argument("--tiers", default="3,4")
    ap.add_argument("--limit", type=int, default=None, help="first N tasks of each of tiers 3-4")
    ap.add_argument("--sample-12", type=int, default=10, help="tasks of tiers 1-2, evenly spaced")
    ap.add_argument("--levels", default="0,1,2,3", help="noise levels: mm per axis and deg of yaw")
    ap.add_argument("--workers", type=int, default=2)
    a = ap.parse_args()
    tiers = [int(t) for t in a.tiers.split(",")]
    levels = [float(v) for v in a.levels.split(",")]
    files = [f for t in tiers for f in _tasks(Path(a.dataset), t, a.limit, a.sample_12)]
    rows = []
    for level in levels:
        t0 = time.perf_counter()
        noisy = dict(perception="noisy", pose_noise_mm=level, yaw_noise_deg=level, seed=None) if level else {}
        records = run_files(files, workers=a.workers, robot=a.robot, **noisy,
                            progress=lambda d, n: print(f"\r{level:g} mm: {d}/{n}", end="", file=sys.stderr,
                                                        flush=True))
        print(file=sys.stderr)
        wall = time.perf_counter() - t0
        for t in tiers:
            rs = [r for r in records if r.tier == t]
            ran = [r for r in rs if r.status == RAN]
            ok = sum(1 for r in ran if r.score and r.score["success"])
            certified = len(rs) - sum(1 for r in rs if r.status == INFEASIBLE)
            rows.append([f"{level:g}", str(t), str(len(rs)), str(certified), str(ok),
                         f"{100 * ok / certified:.1f}%" if certified else "-", f"{wall / 60:.1f}"])
        for r in records:
            if r.status == RAN and r.score and not r.score["success"]:
                tri = r.to_dict()["triage"]
                print(f"  {level:g} mm: {r.task} failed [{tri['class']}] {tri['why']}", file=sys.stderr)
    head = ["noise mm/deg", "tier", "tasks", "certified", "success", "rate", "level wall min"]
    print("\n".join(render_table(head, rows, "text", align="r")))
    print(f"\nrobot {a.robot}; target: >= 90 % of the certified tasks of each tier at 1 mm / 1 deg")
    return 0


if __name__ == "__main__":
    sys.exit(main())
