"""Benchmark: ``wbm_gen/Assembly-v0`` steps per second, and one scripted tier-4 episode, in state and rgb mode.

Run: ``MUJOCO_GL=egl python benchmarks/env_speed.py [--dataset DIR] [--steps N] [--task tier4/task_002]
[--size 128] [--skip-rgb-episode]``.

Prints

1. environment steps per second with uniform random actions (seed 0, ``--steps`` steps after a reset) on a
   tier-1 task: in state mode (proprioception + perceived brick poses, nothing rendered) and in rgb mode
   (both cameras, ``agentview`` and ``eye_in_hand``, at ``--size`` pixels square, every step);
2. the wall time of one scripted-policy episode of a tier-4 task (the honest executor through the
   environment, :class:`wbm_gen.env.policies.ScriptedPolicy`) in state mode, and in rgb mode with the
   brick poses added (``brick_poses=True``: the scripted policy needs them; both cameras rendered every step).

Measured here (2 cores shared with two other engineers' jobs, software EGL, mujoco 4.0.1; timings vary
2-3x with the load):

- state mode: 102 env steps/s (tier1/task_001, 300 random steps; 311 steps/s on a quieter machine
  earlier the same day); rgb mode, both cameras at 128 x 128: 10.2 steps/s (the two renders are ~90 % of
  a step);
- one scripted tier4/task_002 episode (3,902 steps, 195.1 s simulated; the executor fails it, as
  ``wbm-gen run --robot panda`` fails most tier-4 tasks today): 35.7 s wall in state mode, 335.5 s in
  rgb mode with the brick poses added; the same 3,902 steps and the same end in both (rendering does
  not touch the physics).
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")


def steps_per_second(path: Path, mode: str, steps: int, size: int) -> float:
    from wbm_gen.env import AssemblyEnv

    env = AssemblyEnv(task=path, obs_mode=mode, image_size=size, max_steps=steps + 1)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    t0 = time.perf_counter()
    for _ in range(steps):
        env.step(rng.uniform(-1, 1, 7))
    dt = time.perf_counter() - t0
    env.close()
    return steps / dt


def scripted_episode(path: Path, mode: str, size: int, limit: int | None = None) -> tuple[float, int, bool, float]:
    """(wall s, steps, success, simulated s) of one scripted episode (at most ``limit`` steps)."""
    from wbm_gen.env import AssemblyEnv, ScriptedPolicy

    env = AssemblyEnv(task=path, obs_mode=mode, image_size=size, brick_poses=True)
    t0 = time.perf_counter()
    obs, info = env.reset(seed=0)
    policy = ScriptedPolicy()
    policy.reset(info)
    n = 0
    while True:
        obs, _, terminated, truncated, info = env.step(policy.act(obs))
        n += 1
        if terminated or truncated or policy.done or (limit is not None and n >= limit):
            break
    wall = time.perf_counter() - t0
    policy.close()
    env.close()
    return wall, n, bool(info["success"]), float(info["sim_time"])


def main() -> None:
    from wbm_gen.model.dataset import default_dataset

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataset", type=Path, default=default_dataset())
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--task", default="tier4/task_002")
    ap.add_argument("--skip-rgb-episode", action="store_true",
                    help="extrapolate the rgb episode from --steps of it instead of running it to the end")
    args = ap.parse_args()
    gt = args.dataset / "ground_truth"
    t1 = gt / "tier1" / "task_001.yaml"
    for mode in ("state", "rgb"):
        sps = steps_per_second(t1, mode, args.steps, args.size)
        what = "nothing rendered" if mode == "state" else f"both cameras at {args.size} x {args.size}"
        print(f"{mode:5s} mode: {sps:7.1f} env steps/s ({what}; tier1/task_001, {args.steps} random steps)")
    t4 = gt / f"{args.task}.yaml"
    wall, n, ok, sim = scripted_episode(t4, "state", args.size)
    print(f"scripted {args.task}, state mode: {wall:.1f} s wall, {n} steps, {sim:.1f} s simulated, "
          f"success {ok}")
    if args.skip_rgb_episode:
        w, k, _, _ = scripted_episode(t4, "rgb", args.size, limit=args.steps)
        print(f"scripted {args.task}, rgb mode: ~{w / k * n:.0f} s wall extrapolated from its first {k} steps "
              f"({w / k * 10:.2f} s per 10 steps)")
    else:
        wall, n, ok, sim = scripted_episode(t4, "rgb", args.size)
        print(f"scripted {args.task}, rgb mode: {wall:.1f} s wall, {n} steps, {sim:.1f} s simulated, success {ok}")


if __name__ == "__main__":
    main()
