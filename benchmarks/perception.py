"""Benchmark: the camera perception's error on the released initial layouts, per tier, and its cost per observation.

Run: ``python benchmarks/perception.py [--dataset DIR] [--tiers 1,2,3,4] [--limit N] [--looks K] [--seed S]
[--calibration-mm MM] [--calibration-deg DEG] [--segmentation colour|ideal] [--no-wrist] [--spawn initial|target]``.

For each task's initial layout (``--spawn target``: its target built on the plate, where a brick under another is
hidden), in the hand robot's scene with the overhead RGB-D camera added, ``--looks`` observations
of every brick; per tier, the median and 95th percentile of the planar (mm), yaw (deg) and height (mm) errors
against the simulator's truth (identical bricks matched as the scorer matches them), the fraction of bricks not seen,
and the median wall time of an observation (ms; rendering included, each perception's first, which creates its GL
context, left out). Calibration errors default to ``sim.yaml``'s (2 mm / 0.2 deg), drawn per task.

Measured on the 2-core dev machine (2026-12-25, shared with other work), 2 looks per task, seed 0, hand robot at its
home pose (its wrist camera looks down on the plates), planar / yaw / |z| as median / p95:

- all 400 initial layouts, sim.yaml's 2 mm / 0.2 deg calibration: tier 1 1.96 / 3.85 mm, 0.14 / 0.55 deg,
  1.08 / 2.08 mm; tier 2 2.28 / 4.37 mm, 0.15 / 0.58 deg; tier 3 2.49 / 4.64 mm, 0.15 / 0.68 deg; tier 4 2.58 /
  4.98 mm, 0.17 / 0.72 deg, 1.0 / 2.3 mm; not seen 0 % (tiers 1-3), 0.1 % (tier 4); 217 ms per observation
  (169-388 ms by tier: more bricks, more fits; 310 ms, 230-438, with the machine's load at 4 on its 2 cores);
- the first 25 of each tier, calibration 0 (the estimate's own error): 0.51-0.60 / 0.84-0.94 mm, 0.08-0.14 /
  0.48-0.68 deg, 0.10-0.13 / 0.30-0.45 mm, none missed: the calibration error dominates;
- the first 25 targets of each tier, built (``--spawn target``): not seen 49 / 31 / 55 / 69 % (bricks under others;
  MuJoCo's own segmentation, ``--segmentation ideal``, misses as many), the seen 2.6-3.2 / 4.6-5.3 mm,
  0.2-0.3 / 0.7-1.3 deg, 1.1-1.2 / 2.1-2.9 mm;
- the overhead camera alone (``--no-wrist``, first 25): 2.4-3.1 / 4.5-5.4 mm, not seen 0-2.3 % (bricks under the
  hand's palm), 132 ms per observation.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

import numpy as np


def _q(values: list[float], q: float) -> float:
    return float(np.percentile(values, q)) if values else float("nan")


def main(argv: list[str] | None = None) -> int:
    from wbm_gen.model import load_profile, load_task
    from wbm_gen.model.dataset import default_dataset
    from wbm_gen.sim import build_scene
    from wbm_gen.sim.sensors.camera_perception import CameraPerception, CameraSettings
    from wbm_gen.sim.sensors.cameras import add_perception_camera

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataset", default=None, help="the released set (default: the usual place)")
    ap.add_argument("--tiers", default="1,2,3,4", help="comma-separated tiers")
    ap.add_argument("--limit", type=int, default=None, help="only the first N tasks of each tier")
    ap.add_argument("--looks", type=int, default=2, help="observations per task")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--calibration-mm", type=float, default=None)
    ap.add_argument("--calibration-deg", type=float, default=None)
    ap.add_argument("--segmentation", default="colour", choices=("colour", "ideal"))
    ap.add_argument("--no-wrist", action="store_true", help="the overhead camera only")
    ap.add_argument("--spawn", default="initial", choices=("initial", "target"))
    a = ap.parse_args(argv)
    root = Path(a.dataset) if a.dataset else default_dataset()
    prof = load_profile()
    settings = CameraSettings(calibration_mm=a.calibration_mm, calibration_deg=a.calibration_deg,
                              segmentation=a.segmentation, wrist=not a.no_wrist)
    print(f"camera perception on released {a.spawn} layouts: {a.looks} looks per task, seed {a.seed}, "
          f"segmentation {a.segmentation}, calibration {settings.calibration_mm or 'sim.yaml'} mm / "
          f"{settings.calibration_deg or 'sim.yaml'} deg")
    print(f"{'tier':>4} {'tasks':>5} {'bricks':>6} {'unseen':>7} {'planar mm med/p95':>18} {'yaw deg med/p95':>16} "
          f"{'|z| mm med/p95':>15} {'ms/obs':>7}")
    every: list[float] = []
    for tier in (int(t) for t in a.tiers.split(",")):
        files = sorted((root / "ground_truth" / f"tier{tier}").glob("task_*.yaml"))[: a.limit]
        planar, yaw, z, ms = [], [], [], []
        unseen = total = 0
        for k, f in enumerate(files):
            task = load_task(f)
            scene = build_scene(task, prof, spawn=a.spawn, edit=lambda spec: add_perception_camera(spec, prof))
            p = CameraPerception(scene, np.random.default_rng([a.seed, tier, k]), settings)
            for _ in range(a.looks):
                p.observe()
            p.close()
            ms += [s * 1000 for s in p.seconds[1:]]
            for r in p.diagnostics:
                total += 1
                if not r["seen"]:
                    unseen += 1
                    continue
                planar.append(r["planar_mm"])
                yaw.append(r["yaw_deg"])
                z.append(abs(r["z_mm"]))
        every += ms
        print(f"{tier:>4} {len(files):>5} {total // max(1, a.looks):>6} {unseen / max(1, total):>7.1%} "
              f"{_q(planar, 50):>8.2f} / {_q(planar, 95):<7.2f} {_q(yaw, 50):>6.2f} / {_q(yaw, 95):<7.2f} "
              f"{_q(z, 50):>5.2f} / {_q(z, 95):<7.2f} {statistics.median(ms) if ms else float('nan'):>7.0f}")
        sys.stdout.flush()
    if every:
        cams = "overhead camera" if a.no_wrist else "overhead + wrist camera"
        print(f"median {statistics.median(every):.0f} ms per observation ({cams}, rendering included)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
