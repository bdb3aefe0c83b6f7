"""Generation speed and difficulty: `wbm-gen --tier 4 -n 100 --seed 1` as a whole process, and
log10(feasible orders) per brick of generated tasks against the release, per tier.

Usage: python benchmarks/generate.py [--runs 5] [--n 100] [DATASET]
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from wbm_gen.model.dataset import default_dataset
from wbm_gen.model import load_profile, load_task, load_yaml_file
from wbm_gen.planner import solve


def _orders_per_brick(orders: int | None, bricks: int) -> float | None:
    return math.log10(orders) / bricks if orders else None


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dataset", nargs="?", default=str(default_dataset()))
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--n", type=int, default=100, help="tasks per tier for the difficulty comparison")
    args = ap.parse_args()
    cmd = [sys.executable, "-m", "wbm_gen.cli.main", "--tier", "4", "-n", "100", "--seed", "1", "-q"]
    times = []
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(args.runs):
            out = Path(tmp) / f"run{r}"
            t0 = time.perf_counter()
            subprocess.run([*cmd, "-o", str(out)], check=True)
            times.append(time.perf_counter() - t0)
        run = load_yaml_file(Path(tmp) / "run0" / "manifest.yaml").data["runs"]["tier4"]
        attempts = sum(t["attempts"] for t in run["tasks"])
        print(f"wbm-gen --tier 4 -n 100 --seed 1 (whole process, {os.cpu_count()} cores): median "
              f"{statistics.median(times):.2f} s over {args.runs} runs (min {min(times):.2f}, max {max(times):.2f}); "
              f"acceptance {len(run['tasks']) / attempts:.0%} ({attempts} draws for 100 tasks)")

        gen_dir = Path(tmp) / "difficulty"
        for tier in (1, 2, 3, 4):
            subprocess.run([sys.executable, "-m", "wbm_gen.cli.main", "--tier", str(tier), "-n", str(args.n),
                            "--seed", "1", "-q", "-o", str(gen_dir)], check=True)
        runs = load_yaml_file(gen_dir / "manifest.yaml").data["runs"]
        profile = load_profile()
        print("median log10(feasible orders) per brick (press model supported; infeasible released tasks left out)")
        print(f"{'tier':>5} {'release':>8} {'generated':>10} {'release med. orders':>20} {'generated med. orders':>22}")
        for tier in (1, 2, 3, 4):
            rel = []
            rel_orders = []
            for f in sorted((Path(args.dataset) / "benchmark_tasks" / f"tier{tier}").glob("*.yaml")):
                task = load_task(f)
                plan = solve(task, profile, count_orders=True)
                if plan.certified:
                    rel.append(_orders_per_brick(plan.stats.orders, len(task.blocks)))
                    rel_orders.append(plan.stats.orders)
            gen = [_orders_per_brick(t["orders"], t["bricks"]) for t in runs[f"tier{tier}"]["tasks"]]
            gen_orders = [t["orders"] for t in runs[f"tier{tier}"]["tasks"]]
            print(f"{tier:>5} {statistics.median(rel):>8.3f} {statistics.median(gen):>10.3f} "
                  f"{statistics.median(rel_orders):>20} {statistics.median(gen_orders):>22}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
