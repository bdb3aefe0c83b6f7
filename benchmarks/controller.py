"""Benchmark: the Panda's delta-pose controller (cost, tracking) and scripted pick-and-place on tier 1.

Run: ``python benchmarks/controller.py [--dataset DIR] [--tasks 001-010] [--repeat N]``.

Prints

1. the cost of one 20 Hz control step (IK plus 25 physics steps of 2 ms), on the bare arm and in a
   tier-1 task scene (bricks, plates, contacts), as the median over ``--repeat`` steps of a move;
2. the tracking error (measured minus commanded fingertip pose) while moving at 0.25 m/s and after
   settling;
3. per tier-1 task, a scripted two-brick pick and place (:func:`wbm_gen.sim.run.scripted.pick_and_place`,
   pick poses from the task file as oracle perception would give them, the solver's plan order and
   grasps), each brick's error against the scorer's tolerances, the scorer's verdict and the
   real-time factor; then the number of successes.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path

import numpy as np


def _tasks(spec: str) -> list[str]:
    a, _, b = spec.partition("-")
    return [f"{i:03d}" for i in range(int(a), int(b or a) + 1)]


def step_cost(repeat: int, dataset: Path) -> None:
    import mujoco as mj

    from wbm_gen.model import load_task
    from wbm_gen.sim.control.arm import ArmController
    from wbm_gen.sim.robots.panda import build_panda_scene
    from wbm_gen.sim.robots.kinematics import build_robot

    robot = build_robot()
    data = mj.MjData(robot.model)
    data.qpos[:] = robot.home
    scene = build_panda_scene(load_task(dataset / "ground_truth" / "tier1" / "task_001.yaml"))
    for label, model, d in (("bare arm", robot.model, data), ("tier1/task_001 scene", scene.model, scene.data)):
        ctl = ArmController.on_model(model, d, robot)
        times, track = [], []
        for k in range(repeat):
            # a back-and-forth sweep at 0.25 m/s (12.5 mm per step) along y
            a = np.array([0.0, 0.25 if (k // 20) % 2 == 0 else -0.25, 0.0, 0.0, 0.0, 0.0, -1.0])
            t = time.perf_counter()
            ctl.step(a)
            times.append(time.perf_counter() - t)
            track.append(ctl.tracking_error()[0])
        for _ in range(30):
            ctl.step([0.0] * 6 + [-1.0])
        pe, re = ctl.tracking_error()
        print(f"{label}: {statistics.median(times) * 1e6:.0f} us per 20 Hz action (median of {repeat}; "
              f"min {min(times) * 1e6:.0f}, max {max(times) * 1e6:.0f}); tracking at 0.25 m/s: "
              f"median {statistics.median(track) * 1000:.2f} mm, max {max(track) * 1000:.2f} mm; "
              f"after 1.5 s at rest {pe * 1000:.4f} mm, {np.degrees(re):.4f} deg")


def pick_place(tasks: list[str], dataset: Path) -> None:
    from wbm_gen.model import load_task
    from wbm_gen.model.final_state import FinalState
    from wbm_gen.model.profile import load_profile
    from wbm_gen.planner.search import solve
    from wbm_gen.scoring.metrics import score_task
    from wbm_gen.sim.run.scripted import run_scripted

    prof = load_profile()
    ok = 0
    sims = walls = 0.0
    for n in tasks:
        task = load_task(dataset / "ground_truth" / "tier1" / f"task_{n}.yaml")
        plan = solve(task, prof)
        t0 = time.perf_counter()
        scene, robot, _ = run_scripted(task, plan, prof)
        wall = time.perf_counter() - t0
        sims += scene.time
        walls += wall
        rows = []
        for step in plan.steps:
            p, _ = scene.brick_pose(step.name)
            b = scene.brick_observed(step.name)
            rows.append(f"{step.name} {np.hypot(p[0] - step.pos[0], p[1] - step.pos[1]) * 1000:.2f} mm, "
                        f"z {(p[2] - step.pos[2]) * 1000:+.2f} mm, tilt {max(abs(b.rotation[0]), abs(b.rotation[1])):.2f} deg")
        final = FinalState.from_bricks(f"tier1/task_{n}", [scene.brick_observed(k) for k in scene.bricks],
                                       robot_contact=bool(scene.hand_touches()))
        s = score_task(task, final, prof)
        ok += s.success
        missed = [e for e in robot.events if not e.goal_reached]
        print(f"tier1/task_{n}: {'success' if s.success else 'FAIL'}; {'; '.join(rows)}; "
              f"{scene.time / wall:.1f}x real time; {len(missed)} control events; warnings {scene.warnings() or 'none'}",
              flush=True)
    print(f"tier 1 scripted pick-and-place: {ok}/{len(tasks)} successes; {sims:.1f} s simulated in {walls:.1f} s "
          f"({sims / walls:.1f}x real time)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataset", type=Path,
                    default=Path(os.environ.get("WBM_DATASET", "../shared/workbenchmark-dataset")))
    ap.add_argument("--tasks", default="001-010", help="tier-1 task numbers, e.g. 001-010")
    ap.add_argument("--repeat", type=int, default=200)
    args = ap.parse_args()
    step_cost(args.repeat, args.dataset)
    pick_place(_tasks(args.tasks), args.dataset)


if __name__ == "__main__":
    main()
