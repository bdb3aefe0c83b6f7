"""Benchmark: demonstration episodes per CPU-hour per tier, with and without cameras; 10,000 tier-3 episodes projected.

Run: ``python benchmarks/demos.py [--producer scripted|synthetic] [--tasks 3] [--episodes-per-task 1]
[--size 128] [--tiers 1,2,3,4] [--camera-tiers T,...] [--dataset DIR]``.

For each tier, ``make_dataset`` runs the producer on the first ``--tasks`` released ground-truth tasks of the
tier in this process (one worker, so the process's CPU time is the whole cost, encoder threads included) and
writes the LeRobot dataset, twice: with the two default cameras (``agentview``, ``eye_in_hand``) at
``--size`` px, and state-only (``--cameras none``). It prints CPU seconds per episode, episodes per CPU-hour
and frames per episode, then the CPU time 10,000 tier-3 episodes with cameras would take. The held-out check
is off here (the release is both the input and the default held-out set); it is not part of the cost.

Measured on the 2-core dev machine (2026-12-16), ``--producer scripted --tasks 1 --camera-tiers 1`` (the env's
scripted policy on the Panda, one certified release task per tier, 128 px): with both cameras tier 1 50.7 CPU-s per
episode (662 frames, 71 episodes per CPU-hour); state-only 2.6 / 4.3 / 9.9 / 13.3 CPU-s (662 / 989 / 1,654 / 2,027
frames; 1,364 / 845 / 365 / 270 per CPU-hour) for tiers 1-4; cameras 0.073 CPU-s per frame (software EGL rendering of
both views, and encoding); 10,000 tier-3 episodes with cameras projected at 1.30 M CPU-s = 361 CPU-hours.
``--producer synthetic`` (the plan flown without physics: the pipeline's own cost, drawing, encoding, writing), 3 tasks
per tier: with cameras 0.48 / 0.64 / 1.36 / 1.11 s per episode for tiers 1-4, state-only 0.006-0.010 s.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
import time
from pathlib import Path

from wbm_gen.demos.produce import DEFAULT_CAMERAS, PRODUCERS, make_dataset
from wbm_gen.model.dataset import default_dataset
from wbm_gen.model import load_task
from wbm_gen.model.errors import WbmError
from wbm_gen.planner import solve


def _measure(tasks: list[Path], producer: str, cameras: tuple[str, ...], size: int, k: int) -> tuple[float, int, int]:
    """(CPU seconds, episodes written, frames) of one dataset of ``tasks``."""
    out = Path(tempfile.mkdtemp(prefix="wbm-demos-bench-")) / "d"
    try:
        c0 = time.process_time()
        res = make_dataset(tasks, out, PRODUCERS[producer], episodes_per_task=k, cameras=cameras, size=size,
                           holdout=[], workers=1)
        cpu = time.process_time() - c0
        return cpu, res.episodes, res.written.frames if res.written else 0
    finally:
        shutil.rmtree(out.parent, ignore_errors=True)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataset", default=str(default_dataset()))
    ap.add_argument("--producer", choices=sorted(PRODUCERS), default="scripted")
    ap.add_argument("--tasks", type=int, default=3, help="released tasks per tier (default: 3)")
    ap.add_argument("--episodes-per-task", type=int, default=1)
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--tiers", default="1,2,3,4")
    ap.add_argument("--camera-tiers", default=None,
                    help="tiers also measured with cameras (default: every tier of --tiers); a tier-3 figure "
                         "without its own camera run is projected from the camera cost per frame measured here")
    args = ap.parse_args()
    root = Path(args.dataset)
    per_episode: dict[tuple[int, bool], float] = {}
    frames_of: dict[tuple[int, bool], float] = {}
    cam_tiers = {int(t) for t in (args.camera_tiers or args.tiers).split(",")}
    print(f"producer {args.producer}, {args.tasks} tasks x {args.episodes_per_task} episodes per tier, "
          f"{args.size} px, cameras {','.join(DEFAULT_CAMERAS)} or none")
    print(f"{'tier':>4} {'cameras':>8} {'episodes':>8} {'frames/ep':>9} {'CPU s/ep':>9} {'ep/CPU-h':>9}")
    for tier in (int(t) for t in args.tiers.split(",")):
        # certified tasks only: an infeasible one has no plan to demonstrate (tier4/task_001)
        tasks = [f for f in sorted((root / "ground_truth" / f"tier{tier}").glob("task_*.yaml"))
                 if solve(load_task(f)).certified][:args.tasks]
        for with_cameras in ((True, False) if tier in cam_tiers else (False,)):
            try:
                cpu, n, frames = _measure(tasks, args.producer, DEFAULT_CAMERAS if with_cameras else (), args.size,
                                          args.episodes_per_task)
            except WbmError as exc:
                print(f"wbm-gen: error: {exc}", file=sys.stderr)
                return 2
            per_episode[tier, with_cameras] = cpu / n
            frames_of[tier, with_cameras] = frames / n
            print(f"{tier:>4} {'yes' if with_cameras else 'no':>8} {n:>8} {frames / n:>9.0f} {cpu / n:>9.3f} "
                  f"{3600 * n / cpu:>9.0f}")
    how = "measured"
    if (3, True) not in per_episode and (3, False) in per_episode:
        both = [t for t in cam_tiers if (t, True) in per_episode and (t, False) in per_episode]
        if both:
            # cameras cost per frame (rendering both views, encoding), from the tiers run both ways
            per_frame = sum((per_episode[t, True] - per_episode[t, False]) / frames_of[t, True] for t in both) / len(both)
            per_episode[3, True] = per_episode[3, False] + per_frame * frames_of[3, False]
            how = (f"projected: tier-3 state-only cost + {frames_of[3, False]:.0f} frames x {per_frame:.3f} CPU-s "
                   f"of cameras per frame (measured on tier {', '.join(map(str, sorted(both)))})")
    if (3, True) in per_episode:
        s = 10_000 * per_episode[3, True]
        print(f"10,000 tier-3 episodes with cameras: {s:,.0f} CPU-s = {s / 3600:.1f} CPU-hours "
              f"({s / 3600 / 2:.1f} h on this 2-core machine); {how}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
