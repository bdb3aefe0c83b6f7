"""Benchmark: how close the Panda runs come to a real Franka's limits (issue 18), over a task set.

Run: ``python benchmarks/robot_limits.py [--dataset DIR] [--workers 2] [--tier4 10] [--tasks PATH ...]``.

Default task set: ground_truth ``task_007`` of every tier and the first ``--tier4`` tier-4 tasks (oracle
perception, the Panda). Prints, per joint and quantity, the largest peak over the set and its ratio to the
limit (velocity measured and commanded, acceleration and jerk commanded, motor torque with gravity; the torque
rate is reported, not checked: see ``wbm_gen/sim/run/limits.py``), the Cartesian rates, the grasp force, every
``limit_exceeded`` event, each task's success and the real-time factor of tier4/task_007.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections import Counter
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

from wbm_gen.model.dataset import default_dataset  # noqa: E402
from wbm_gen.sim.run.limits import CARTESIAN_QUANTITIES, CHECKED, JOINT_QUANTITIES  # noqa: E402
from wbm_gen.sim.run.runner import run_files  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataset", type=Path, default=None, help="release root (default: $WBM_DATASET)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--tier4", type=int, default=10, help="tier-4 tasks beside the task_007s (default 10)")
    ap.add_argument("--tasks", nargs="*", type=Path, help="these ground-truth files instead")
    a = ap.parse_args(argv)
    root = a.dataset or default_dataset()
    gt = root / "ground_truth"
    if a.tasks:
        paths = list(a.tasks)
    else:
        paths = [gt / f"tier{t}" / "task_007.yaml" for t in (1, 2, 3, 4)]
        paths += [p for p in sorted((gt / "tier4").glob("task_*.yaml")) if p.name != "task_007.yaml"][:a.tier4]
    t0 = time.perf_counter()
    recs = run_files(paths, workers=a.workers, robot="panda")
    wall = time.perf_counter() - t0
    ran = [r for r in recs if r.status == "ran" and r.limits]
    print(f"{len(paths)} tasks, {len(ran)} ran with the Panda, {wall / 60:.1f} min wall with {a.workers} workers\n")
    names = list(ran[0].limits["joints"]) if ran else []
    print(f"{'quantity':<14}" + "".join(f"{n:>15}" for n in names))
    worst = 0.0
    for q in JOINT_QUANTITIES:
        cells = []
        for n in names:
            peak = max(r.limits["joints"][n][q]["peak"] for r in ran)
            ratio = max(r.limits["joints"][n][q]["ratio"] for r in ran)
            if q in CHECKED:
                worst = max(worst, ratio)
            cells.append(f"{peak:>8.3g} {ratio:>5.2f}")
        print(f"{q + ('' if q in CHECKED else ' *'):<14}" + "".join(f"{c:>15}" for c in cells))
    print("  (each cell: peak, ratio to the limit; * reported, not checked)\n")
    for q in CARTESIAN_QUANTITIES:
        peak = max(r.limits["cartesian"][q]["peak"] for r in ran)
        ratio = max(r.limits["cartesian"][q]["ratio"] for r in ran)
        worst = max(worst, ratio)
        print(f"{q:<26}{peak:>10.4g}  ratio {ratio:.3f}")
    g = max(r.limits["grasp_force"]["peak"] for r in ran)
    gr = max(r.limits["grasp_force"]["ratio"] for r in ran)
    worst = max(worst, gr)
    print(f"{'grasp_force (N)':<26}{g:>10.4g}  ratio {gr:.3f}\n")
    crossings = Counter(e["brick"] for r in ran for e in r.events if e["kind"] == "limit_exceeded")
    print(f"largest checked ratio: {worst:.3f}; limit_exceeded events: {sum(crossings.values())}"
          + (f" ({dict(crossings)})" if crossings else ""))
    for r in recs:
        if r.status != "ran":
            print(f"  {r.task}: not run ({r.status}{': ' + r.error if r.error else ''})")
            continue
        ok = bool(r.score and r.score.get("success"))
        rtf = r.sim_s / r.wall_s if r.wall_s else 0.0
        print(f"  {r.task}: {'success' if ok else 'FAILED'}, {r.sim_s:.1f} s simulated, {rtf:.2f}x real time")
    return 0 if worst <= 1.0 and not crossings else 1


if __name__ == "__main__":
    sys.exit(main())
