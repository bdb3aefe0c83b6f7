"""Benchmark: clutch (pull-apart) forces, drift of every released Tier-4 target spawned assembled, steps per second.

Run: ``python benchmarks/brick_physics.py [--dataset DIR] [--seconds 5] [--limit N] [--workers N]``.

Prints the force (N) to pull a 2x2 and a 4x2 straight up off the plate and
off a brick of their own type (empirical Duplo range 6-18 N, median ~12 N;
dm_control's calibrated Duplo), then, for each released Tier-4 target spawned
assembled on the plate, the largest brick drift after ``--seconds`` of
simulation (bound 1 mm) and the physics steps per second. Parameters come from
``wbm_gen/data/sim.yaml``; nothing is welded, snapped or teleported.

Measured on the 2-core dev machine (2026-12-13, partly shared with the test suite):
pull-apart 2x2/plate 16.6 N, 2x2/2x2 9.8 N, 4x2/plate 16.2 N, 4x2/4x2 10.5 N
(median 13.4 N); Tier-4 drift after 5 s, every body awake: median 0.022 mm, max
0.926 mm (task_066, whose cantilever chain hangs from a one-row joint), 0 of 100
over 1 mm; 193-750 steps/s awake (median 447, 300-600 stud contacts). The runner
itself lets resting bricks sleep, which is what makes it run several times real time.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

from wbm_gen.model.dataset import default_dataset
from wbm_gen.model import load_profile, load_task
from wbm_gen.sim.world.physics import pull_apart_force, spawned_drift


def _drift(job: tuple[str, float]) -> tuple[str, int, object]:
    path, seconds = job
    task = load_task(path)
    return Path(path).stem, len(task.blocks), spawned_drift(task, seconds, load_profile())


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataset", default=str(default_dataset()))
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--limit", type=int, default=None, help="only the first N Tier-4 tasks")
    ap.add_argument("--workers", type=int, default=1,
                    help="processes for the drift runs (steps/s are then per process, on shared cores)")
    a = ap.parse_args()
    prof = load_profile()
    forces = []
    print("pull-apart force (empirical Duplo 6-18 N, median ~12 N):")
    for top in ("brick_2x2", "brick_4x2"):
        for on in ("plate", top):
            f = pull_apart_force(top, on, prof)
            forces.append(f)
            ok = "ok" if 6.0 <= f <= 18.0 else "OUT OF RANGE"
            print(f"  {top} on {on:9s}: {f:6.2f} N  {ok}")
    print(f"  median {statistics.median(forces):.2f} N")
    files = sorted((Path(a.dataset) / "ground_truth" / "tier4").glob("task_*.yaml"))[: a.limit]
    print(f"\ndrift after {a.seconds:g} s, {len(files)} Tier-4 targets spawned assembled (bound 1 mm):")
    drifts, speeds, over = [], [], []
    jobs = [(str(f), a.seconds) for f in files]
    if a.workers > 1:
        import multiprocessing as mp

        pool = mp.get_context("spawn").Pool(a.workers)
        results = pool.imap(_drift, jobs)
    else:
        pool, results = None, map(_drift, jobs)
    for stem, n, r in results:
        drifts.append(r.max_drift)
        speeds.append(r.steps_per_s)
        if r.max_drift > 1e-3:
            over.append(f"{stem} ({r.worst}: {r.max_drift * 1000:.2f} mm)")
        print(f"  {stem}: {n:2d} bricks  max drift {r.max_drift * 1000:6.3f} mm ({r.worst})  "
              f"{r.steps_per_s:6.0f} steps/s  {r.contacts} contacts", flush=True)
    if pool is not None:
        pool.close()
        pool.join()
    print(f"\nmax drift {max(drifts) * 1000:.3f} mm, median {statistics.median(drifts) * 1000:.3f} mm; "
          f"{len(over)} over 1 mm{': ' + ', '.join(over) if over else ''}")
    print(f"steps/s: median {statistics.median(speeds):.0f}, min {min(speeds):.0f} "
          f"(timestep 2 ms: median real-time factor {statistics.median(speeds) * 0.002:.2f}x)")
    return 0 if not over and all(6.0 <= f <= 18.0 for f in forces) else 1


if __name__ == "__main__":
    sys.exit(main())
