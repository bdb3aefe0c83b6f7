"""Benchmark: the bundled MuJoCo runner over the whole release (oracle perception), per tier, with timing.

Run: ``MUJOCO_GL=egl python benchmarks/run_release.py [--robot panda|hand] [--dataset DIR] [--workers 2] [-o DIR]
[--tiers 1,2,3,4] [--limit N]``.

Prints the per-tier table (success, accuracy, violations over the tasks that
ran; certified-infeasible tasks are reported, not run), every failure with its
first bad step, the failures per triage class (planner, physics, control, executor:
``wbm_gen.sim.run.triage``), the total wall time (targets for 400 tasks on 2 cores: <= 45 min with the
Panda, <= 30 min with the hand) and the real-time factor (simulated / wall seconds) of a 12-brick task
run alone (targets: >= 2x Panda, >= 3x hand). Records go to ``-o`` (default a temp folder) as
``<tier>/<task>.final.yaml`` and ``.run.json``; ``summary.json`` holds all of them.

``--assumed-bias-mm`` / ``--assumed-jitter-mm`` set the executor's assumed perception errors (default 0 / 1 mm: no
bias, 1 mm of independent jitter per look, what the executor assumed before issue 19; ``wbm-gen run``'s defaults
are a 1 mm bias and a 0.3 mm jitter). With 0 / 1 (2026-12-25, 3b45df5's executor, whole release, 2 workers): 31.3 min wall,
100 / 100 / 100 / 99.0 % of the certified tasks per tier; one executor failure, tier4/task_066. Measured 2026-12-25 on this session's final executor (seat search,
looks weighed by an assumed bias), cut short: with the default assumption 9 executor failures in the first 165
tasks run (all of tier 4, 65 of tier 3), with the looks trusted (0 / 0) 12 in the first 149, nearly all a brick
tilted after a search. The release at daaddae (below, 2026-12-25) had 3 in all 400.

Measured (2026-12-25, daaddae, ``--robot panda``, whole release, 2 workers, idle 2-core machine): 31.8 min wall
(42,598 s simulated); success 100 / 100 / 98 / 99 % of the certified tasks per tier; failures: planner 3
(certified infeasible), executor 3 (tier3/036, tier3/039, tier4/066); tier4/task_007 alone 15.5x real time.

Measured (2026-12-16, ``--robot panda``, whole release, 2 workers, 2-core machine): 17.9 min wall (34,796 s
simulated); success 100 / 99 / 100 / 99 % of the certified tasks per tier; failures by triage class: planner 3
(tier3/079, tier4/001, tier4/051 certified infeasible), executor 2 (tier2/090, tier4/066); 12-brick
tier4/task_007 alone 203.0 s simulated in 13.6 s wall = 14.95x real time.

Measured (2026-12-13, the hand, whole release, 2 workers, 2-core machine): 10.3 min wall
(14,600 s simulated); success 100 % of the tasks that ran in every tier, mean accuracy
1.000, violations 0.000; tier3/079, tier4/001, tier4/051 certified infeasible (planner),
reported, not run. 12-brick tier4/task_007 alone: 86.4 s simulated in 9.6 s wall = 9.0x
real time.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

from wbm_gen.model.dataset import default_dataset
from wbm_gen.model import load_task  # noqa: E402
from wbm_gen.sim.run.runner import render_table, run_files, run_task  # noqa: E402
from wbm_gen.sim.run.triage import CLASSES, triage  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataset", default=str(default_dataset()))
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("-o", "--output", default=None)
    ap.add_argument("--tiers", default="1,2,3,4")
    ap.add_argument("--limit", type=int, default=None, help="first N tasks per tier")
    ap.add_argument("--skip-rtf", action="store_true")
    ap.add_argument("--robot", choices=("panda", "hand"), default="panda")
    ap.add_argument("--assumed-bias-mm", type=float, default=0.0,
                    help="the executor's assumed perception bias, mm (default 0: the oracle has none)")
    ap.add_argument("--assumed-jitter-mm", type=float, default=1.0,
                    help="its assumed per-look jitter, mm (default 1, what the executor assumed before issue 19; "
                         "wbm-gen run's defaults are 1 and 0.3)")
    a = ap.parse_args()
    assumed = None
    if a.assumed_bias_mm is not None or a.assumed_jitter_mm is not None:
        from wbm_gen.sim.sensors.perception import assumed_noise
        from wbm_gen.sim.world.params import load_sim_params

        assumed = assumed_noise(load_sim_params(), a.assumed_bias_mm, a.assumed_jitter_mm)
    out = Path(a.output or tempfile.mkdtemp(prefix="wbm-run-"))
    files = []
    for t in a.tiers.split(","):
        fs = sorted((Path(a.dataset) / "ground_truth" / f"tier{t}").glob("task_*.yaml"))
        files += fs[: a.limit] if a.limit else fs
    t0 = time.perf_counter()
    records = run_files(files, workers=a.workers, out_dir=out, robot=a.robot, assumed=assumed,
                        progress=lambda d, n: print(f"\r{d}/{n}", end="", file=sys.stderr, flush=True))
    wall = time.perf_counter() - t0
    print(file=sys.stderr)
    (out / "summary.json").write_text(json.dumps([r.to_dict() for r in records], indent=1))
    print(render_table(records))
    classes = Counter(c for c, _ in filter(None, (triage(r.to_dict()) for r in records)))
    print("\nfailures by triage class: " + (", ".join(f"{c} {classes[c]}" for c in CLASSES if classes[c]) or "none"))
    target = 45 if a.robot == "panda" else 30
    print("executor's assumed perception errors: " + ("wbm-gen run's defaults" if assumed is None else
                                                      f"bias {assumed[0] * 1000:g} mm, jitter {assumed[1] * 1000:g} mm"))
    print(f"{len(files)} tasks, {a.workers} workers, {a.robot}: {wall / 60:.1f} min wall "
          f"(target <= {target} min for 400); records in {out}")
    if not a.skip_rtf:
        big = [f for f in sorted((Path(a.dataset) / "ground_truth").glob("tier*/task_*.yaml"))
               if len(load_task(f).blocks) == 12]
        for f in big:
            r = run_task(f, score=False, robot=a.robot, assumed=assumed)
            if r.status == "ran":
                print(f"real-time factor, 12-brick {r.task} alone: {r.sim_s:.1f} s simulated in {r.wall_s:.1f} s "
                      f"wall = {r.sim_s / r.wall_s:.2f}x (target >= {2 if a.robot == 'panda' else 3}x)")
                break
    return 0


if __name__ == "__main__":
    sys.exit(main())
