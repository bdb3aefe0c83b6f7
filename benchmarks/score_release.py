"""Time `score` on the exact final states of all 400 released tasks (scoring alone and end to end).

Usage: python benchmarks/score_release.py [--runs 5] [DATASET]
DATASET defaults to $WBM_DATASET, else ../shared/workbenchmark-dataset. The
final states (each = its target) are written to a temporary folder, never
into the repository.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

from wbm_gen.model.dataset import default_dataset
from wbm_gen.model import load_profile, load_task
from wbm_gen.model.final_state import FinalState
from wbm_gen.scoring import load_tolerances, score_paths, score_task


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dataset", nargs="?", default=str(default_dataset()))
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    gt_root = Path(args.dataset) / "ground_truth"
    files = sorted(gt_root.glob("tier*/task_*.yaml"))
    if not files:
        print(f"no ground-truth files under {gt_root}", file=sys.stderr)
        return 2
    profile, tol = load_profile(), load_tolerances()
    tasks = [load_task(f) for f in files]
    finals = [FinalState(task=f.stem, blocks=t.blocks) for f, t in zip(files, tasks)]
    score_task(tasks[0], finals[0], profile, tol)  # warm imports
    in_memory = []
    for _ in range(args.runs):
        t0 = time.perf_counter()
        scores = [score_task(t, fs, profile, tol) for t, fs in zip(tasks, finals)]
        in_memory.append(time.perf_counter() - t0)
    perfect = sum(s.success and s.accuracy == 1.0 and s.stability_violation_rate == 0.0 for s in scores)
    with tempfile.TemporaryDirectory() as tmp:
        for f, fs in zip(files, finals):
            out = Path(tmp) / "final_states" / f.relative_to(gt_root)
            out.parent.mkdir(parents=True, exist_ok=True)
            out.write_text(fs.dumps())
        end_to_end = []
        for _ in range(args.runs):
            t0 = time.perf_counter()
            results = score_paths(args.dataset, tmp, profile, tol)
            end_to_end.append(time.perf_counter() - t0)
    n = len(files)
    o = results.overall.metrics
    print(f"tasks: {n}  perfect (success 1, accuracy 1, violations 0): {perfect}")
    print(f"overall: success {o['success']:.3f}  accuracy {o['accuracy']:.3f}  "
          f"violations {o['stability_violation_rate']:.3f}")
    med = statistics.median(in_memory)
    print(f"score_task, in memory: median {med:.3f} s for {n} tasks ({med / n * 100:.3f} s per 100 tasks)")
    med = statistics.median(end_to_end)
    print(f"score_paths, files (load {2 * n} YAML files + score): median {med:.3f} s "
          f"({med / n * 100:.3f} s per 100 tasks) over {args.runs} runs")
    return 0 if perfect == n else 1


if __name__ == "__main__":
    sys.exit(main())
