"""Benchmark: where to stand the Franka Panda so that it reaches every released pick and place pose.

Run: ``python benchmarks/panda_reach.py [--dataset DIR] [--step M] [--sample K] [--top N] [--base X,Y,YAW ...]``.

Candidate bases lie on a ``--step`` grid on the table plane, each yawed to face the centre of
the released poses, and are kept only if

- link 0's footprint (a disk of ``BASE_RADIUS``) clears the assembly plate and the pick plates, and
- the cell (that disk plus every released brick's footprint, initial and target) fits the
  paper's 1 x 1 m floor footprint (the arm's 1.1 m height fits its 2 m).

Stage 1 checks every candidate on ``--sample`` tasks per tier and ranks them: most poses reached,
then those whose four grid neighbours reach every pose too (a base a few centimetres off still
works), then the widest mean joint margin; stage 2 checks the ``--top`` best (and any ``--base``
given) on the whole release. Each line prints, per candidate base,
reached/total poses (pick, place and each one's pre-grasp: :mod:`wbm_gen.sim.robots.reach`), tasks
with every pose reached, and the time. Only certified tasks are checked (their plans come
from ``wbm_gen.planner.solve``).
"""

from __future__ import annotations

import argparse
import math
import sys
import time

import numpy as np

from wbm_gen.model import load_profile, load_task
from wbm_gen.model.dataset import default_dataset
from wbm_gen.model.geometry import footprint
from wbm_gen.model.profile import RobotMount
from wbm_gen.model.taskset import load_taskset
from wbm_gen.planner import solve
from wbm_gen.sim.robots.reach import ReachSolver, check_reach
from wbm_gen.sim.robots.kinematics import build_robot

#: Radius (m) of link 0's footprint: its collision mesh spans x -0.089..0.090, y -0.097..0.093 in its frame.
BASE_RADIUS = 0.1
#: The paper's cell: 1 x 1 m on the floor.
CELL = 1.0


def disk_clear(x: float, y: float, r: float, rects) -> bool:
    """True when the disk at (x, y) of radius r meets none of the rectangles."""
    for q in rects:
        dx = max(q.xmin - x, 0.0, x - q.xmax)
        dy = max(q.ymin - y, 0.0, y - q.ymax)
        if math.hypot(dx, dy) < r:
            return False
    return True


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataset", default=None, help="release root (default: $WBM_DATASET)")
    ap.add_argument("--step", type=float, default=0.1, help="grid step of the candidate bases (m)")
    ap.add_argument("--sample", type=int, default=5, help="tasks per tier in stage 1")
    ap.add_argument("--top", type=int, default=4, help="candidates checked on the whole release")
    ap.add_argument("--base", action="append", default=[], metavar="X,Y,YAW",
                    help="also check this base on the whole release (repeatable)")
    args = ap.parse_args(argv)
    prof = load_profile()
    refs = list(load_taskset(args.dataset or default_dataset()))
    t0 = time.perf_counter()
    jobs = []
    for ref in refs:
        task = load_task(ref.path)
        plan = solve(task, prof)
        if plan.status == "certified":
            jobs.append((ref, task, plan))
    print(f"{len(jobs)} certified tasks of {len(refs)} (solved in {time.perf_counter() - t0:.1f} s)")

    boxes = [footprint(b, prof) for _, t, _ in jobs for b in list(t.blocks) + list(t.initial_blocks or ())]
    bx = (min(r.xmin for r in boxes), max(r.xmax for r in boxes))
    by = (min(r.ymin for r in boxes), max(r.ymax for r in boxes))
    centre = ((bx[0] + bx[1]) / 2, (by[0] + by[1]) / 2)
    print(f"released bricks span x {bx[0]:.3f}..{bx[1]:.3f}, y {by[0]:.3f}..{by[1]:.3f} m; bases face "
          f"({centre[0]:.3f}, {centre[1]:.3f})")
    plates = [prof.assembly_plate, *prof.pick_plates]

    def cell_of(x, y):
        return (max(bx[1], x + BASE_RADIUS) - min(bx[0], x - BASE_RADIUS),
                max(by[1], y + BASE_RADIUS) - min(by[0], y - BASE_RADIUS))

    cands = []
    for x in np.arange(-0.4, 1.0 + 1e-9, args.step):
        for y in np.arange(-0.7, 0.7 + 1e-9, args.step):
            x, y = round(float(x), 3), round(float(y), 3)
            w, h = cell_of(x, y)
            if w <= CELL + 1e-9 and h <= CELL + 1e-9 and disk_clear(x, y, BASE_RADIUS, plates):
                yaw = round(math.degrees(math.atan2(centre[1] - y, centre[0] - x)), 1)
                cands.append((x, y, yaw))
    per_tier: dict = {}
    for j in jobs:
        per_tier.setdefault(j[0].tier, []).append(j)
    sample = [j for tier in sorted(per_tier) for j in per_tier[tier][:: max(1, len(per_tier[tier]) // args.sample)]
              [: args.sample]]
    print(f"stage 1: {len(cands)} candidate bases, {len(sample)} tasks each")

    def check(base, subset):
        solver = ReachSolver(build_robot(prof, RobotMount("franka-panda", base[:2] + (prof.assembly_z,), base[2])))
        t = time.perf_counter()
        ok = tot = tasks_ok = 0
        tiers: dict = {}
        misses = []
        margins = []
        for ref, task, plan in subset:
            r = check_reach(task, plan, solver, prof, key=ref.key)
            margins += [p.joint_margin for p in r.poses if p.reached]
            n_ok = len(r.poses) - len(r.unreached)
            ok, tot, tasks_ok = ok + n_ok, tot + len(r.poses), tasks_ok + r.reached
            row = tiers.setdefault(ref.tier, [0, 0])
            row[0] += r.reached
            row[1] += 1
            misses += [(ref.key, u) for u in r.unreached]
        margin = float(np.mean(margins)) if margins else 0.0
        return ok, tot, tasks_ok, tiers, misses, margin, time.perf_counter() - t

    scored = []
    for c in cands:
        ok, tot, tasks_ok, _, _, margin, dt = check(c, sample)
        w, h = cell_of(c[0], c[1])
        print(f"  base ({c[0]:+.2f}, {c[1]:+.2f}) yaw {c[2]:+6.1f}: poses {ok}/{tot}, tasks {tasks_ok}/{len(sample)}, "
              f"mean joint margin {margin:.3f} rad, cell {w:.2f} x {h:.2f} m, {dt:.1f} s", flush=True)
        scored.append((ok / tot, margin, c))
    # most poses reached first; then bases whose four grid neighbours (+-step in x and y) reach every
    # pose too, so that a base placed a few centimetres off (or a perception error) still reaches all;
    # then the widest mean joint margin
    full = {(c[0], c[1]) for r, _, c in scored if r == 1.0}

    def interior(c) -> bool:
        st = round(args.step, 3)
        return all((round(c[0] + dx, 3), round(c[1] + dy, 3)) in full
                   for dx, dy in ((st, 0), (-st, 0), (0, st), (0, -st)))

    scored.sort(key=lambda s: (-s[0], not interior(s[2]), -s[1]))
    print("interior bases (every pose reached here and at the 4 neighbours): "
          + ", ".join(f"({c[0]:+.2f}, {c[1]:+.2f})" for r, _, c in scored if r == 1.0 and interior(c)))
    finals = [c for _, _, c in scored[: args.top]]
    for b in args.base:
        x, y, yaw = (float(v) for v in b.split(","))
        finals.append((x, y, yaw))
    print(f"stage 2: the whole release ({len(jobs)} certified tasks)")
    for c in finals:
        ok, tot, tasks_ok, tiers, misses, margin, dt = check(c, jobs)
        tier_s = ", ".join(f"tier{k} {v[0]}/{v[1]}" for k, v in sorted(tiers.items()))
        w, h = cell_of(c[0], c[1])
        print(f"  base ({c[0]:+.2f}, {c[1]:+.2f}) yaw {c[2]:+6.1f}: poses {ok}/{tot}, tasks {tasks_ok}/{len(jobs)} "
              f"({tier_s}), mean joint margin {margin:.3f} rad, cell {w:.2f} x {h:.2f} m, {dt:.1f} s", flush=True)
        for key, u in misses[:5]:
            print(f"      {key} {u.brick} {u.kind} {u.stage} at ({u.pos[0]:.3f}, {u.pos[1]:.3f}, {u.pos[2]:.3f}): "
                  f"{u.pos_error * 1000:.1f} mm, {u.rot_error:.3f} rad")
    return 0


if __name__ == "__main__":
    sys.exit(main())
