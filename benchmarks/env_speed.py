"""Benchmark: ``wbm_gen/Assembly-v0`` steps per second in state and rgb mode, one scripted episode, the runner, side by side.

Run: ``MUJOCO_GL=egl python benchmarks/env_speed.py [--baseline REV] [--repeat 3] [--dataset DIR] [--steps 300]
[--rgb-steps 100] [--size 128] [--task tier4/task_002] [--run-task tier1/task_001] [--release] [--workers 2]
[--only state,rgb,scripted,run,release] [--skip-rgb-episode]``.

Measures

1. ``state``: environment steps per second with uniform random actions (seed 0, ``--steps`` steps after a reset)
   on tier1/task_001, in state mode (proprioception + perceived brick poses, nothing rendered);
2. ``rgb``: the same in rgb mode, frames per second (both cameras, ``agentview`` and ``eye_in_hand``, at
   ``--size`` pixels square, every step; ``--rgb-steps`` steps);
3. ``scripted``: the wall time of one scripted-policy episode of ``--task`` in state mode (the honest executor
   through the environment, :class:`wbm_gen.env.policies.ScriptedPolicy`);
4. ``run``: the wall time of the runner on the Panda for ``--run-task`` (``wbm_gen.sim.run_task(path,
   robot="panda")``: plan, simulate, score);
5. with ``--release``: the whole release run on the Panda (``run_files`` over every ground-truth task,
   ``--workers`` processes), its wall time and a digest of every task's outcome (status, success, accuracy,
   simulated time), which two trees that simulate alike share.

Alone, it measures this tree once (and, unless ``--skip-rgb-episode``, the scripted episode in rgb mode with the
brick poses added, or its first ``--steps`` steps extrapolated). With ``--baseline REV`` it checks REV out in a
temporary git worktree (or takes REV as a tree if it is a folder) and runs every measurement ``--repeat`` times for
each tree, alternating which goes first, each in a fresh subprocess with that tree on ``PYTHONPATH``; it prints
the medians side by side with the ratio (baseline time / this tree's, or this tree's rate / the baseline's) and
the machine's load average before and after. ``--release`` runs each tree's release once per repeat.

Measured here against ``d218478`` (the commit before issue 17's work), 2 cores shared with other engineers' jobs
(load average 3-7 throughout), software EGL (llvmpipe), mujoco 4.0.1, medians of 3 alternating runs: see
``benchmarks/RESULTS.md`` when it exists, else the figures below.

- figures: to be measured.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")

ROOT = Path(__file__).resolve().parents[1]
#: (measurement, label, unit, higher is better)
MEASUREMENTS = [("state", "state mode, env steps/s (tier1/task_001, random actions)", "steps/s", True),
                ("rgb", "rgb mode, frames/s (both cameras)", "frames/s", True),
                ("scripted", "scripted episode, state mode (wall)", "s", False),
                ("run", "runner on the Panda, one task (wall)", "s", False),
                ("release", "whole release on the Panda (wall)", "min", False)]


# ------------------------------------------------------------------ measurements (run in the tree under test)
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
    policy.reset(env.task_spec())  # a policy gets the task spec, never info
    n = 0
    while True:
        obs, _, terminated, truncated, info = env.step(policy.act(obs))
        n += 1
        # a success still settling when the policy is done is stepped on (wbm_gen.env.rollout's rule)
        if terminated or truncated or (policy.done and not env.success_pending) or (limit is not None and n >= limit):
            break
    wall = time.perf_counter() - t0
    policy.close()
    env.close()
    return wall, n, bool(info["success"]), float(info["sim_time"])


def runner_wall(path: Path) -> tuple[float, bool, float]:
    """(wall s, success, simulated s) of the runner on the Panda for one task."""
    from wbm_gen.sim import run_task

    t0 = time.perf_counter()
    rec = run_task(path, robot="panda")
    return time.perf_counter() - t0, bool(rec.score and rec.score["success"]), float(rec.sim_s)


def release_run(dataset: Path, workers: int) -> dict:
    """The whole release on the Panda: wall minutes, per-tier successes, a digest of every task's outcome."""
    import hashlib

    from wbm_gen.sim import run_files

    files = sorted((dataset / "ground_truth").glob("tier*/task_*.yaml"))
    t0 = time.perf_counter()
    records = run_files(files, workers=workers, robot="panda")
    wall = time.perf_counter() - t0
    rows = [(r.task, r.status, bool(r.score and r.score["success"]), round(r.score["accuracy"], 9) if r.score else None,
             round(r.sim_s, 6)) for r in records]
    tiers: dict[str, list[int]] = {}
    for task, status, ok, _, _ in rows:
        t = tiers.setdefault(task.split("/")[0], [0, 0])
        t[0] += ok
        t[1] += status == "ran"
    return {"value": wall / 60.0, "success": {k: f"{v[0]}/{v[1]}" for k, v in sorted(tiers.items())},
            "outcomes_sha256": hashlib.sha256(json.dumps(rows).encode()).hexdigest()[:16],
            "sim_s": round(sum(r[4] for r in rows), 1)}


def measure(kind: str, a: argparse.Namespace) -> dict:
    """One measurement in this process (the tree on ``PYTHONPATH``), as a JSON-able dict with ``value``."""
    gt = a.dataset / "ground_truth"
    t1 = gt / "tier1" / "task_001.yaml"
    if kind == "state":
        return {"value": steps_per_second(t1, "state", a.steps, a.size)}
    if kind == "rgb":
        return {"value": steps_per_second(t1, "rgb", a.rgb_steps, a.size)}
    if kind == "scripted":
        wall, n, ok, sim = scripted_episode(gt / f"{a.task}.yaml", "state", a.size)
        return {"value": wall, "steps": n, "success": ok, "sim_s": round(sim, 3)}
    if kind == "run":
        wall, ok, sim = runner_wall(gt / f"{a.run_task}.yaml")
        return {"value": wall, "success": ok, "sim_s": round(sim, 3)}
    if kind == "release":
        return release_run(a.dataset, a.workers)
    raise SystemExit(f"unknown measurement {kind!r}")


# ----------------------------------------------------------------------------------- side by side
def _tree(rev: str) -> tuple[Path, str | None]:
    """The tree of ``rev`` (a folder as it is, else a temporary worktree of the commit) and the worktree to remove."""
    if Path(rev).is_dir():
        return Path(rev).resolve(), None
    where = tempfile.mkdtemp(prefix="wbm-baseline-")
    subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", where, rev], check=True,
                   stdout=subprocess.DEVNULL)
    return Path(where), where


def _in_tree(tree: Path, kind: str, a: argparse.Namespace) -> dict:
    """One measurement in a fresh interpreter with ``tree`` on ``PYTHONPATH`` (this script, ``--worker``)."""
    env = dict(os.environ, PYTHONPATH=str(tree), MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"))
    cmd = [sys.executable, str(Path(__file__).resolve()), "--worker", kind, "--dataset", str(a.dataset),
           "--steps", str(a.steps), "--rgb-steps", str(a.rgb_steps), "--size", str(a.size), "--task", a.task,
           "--run-task", a.run_task, "--workers", str(a.workers)]
    out = subprocess.run(cmd, env=env, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def side_by_side(a: argparse.Namespace) -> None:
    base, made = _tree(a.baseline)
    rev = subprocess.run(["git", "-C", str(base), "rev-parse", "--short", "HEAD"], capture_output=True,
                         text=True).stdout.strip() or a.baseline
    here = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                          text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
                           capture_output=True, text=True).stdout.strip()
    kinds = [k for k, *_ in MEASUREMENTS if (k != "release" or a.release) and (not a.only or k in a.only.split(","))]
    results: dict[tuple[str, str], list[dict]] = {}
    load0 = os.getloadavg()
    try:
        for r in range(a.repeat):
            for kind in kinds:
                trees = [("baseline", base), ("this", ROOT)]
                for who, tree in (trees if r % 2 == 0 else trees[::-1]):
                    res = _in_tree(tree, kind, a)
                    results.setdefault((kind, who), []).append(res)
                    print(f"  run {r + 1} {kind:8s} {who:8s} {res['value']:9.3f}  "
                          + " ".join(f"{k}={v}" for k, v in res.items() if k != "value"), file=sys.stderr, flush=True)
    finally:
        if made:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", made], check=False)
    load1 = os.getloadavg()
    print(f"baseline {rev} vs this tree {here}{' (with uncommitted changes)' if dirty else ''}; "
          f"{a.repeat} alternating runs each, medians; {os.cpu_count()} cores, load average "
          f"{load0[0]:.1f} / {load0[1]:.1f} / {load0[2]:.1f} before, {load1[0]:.1f} / {load1[1]:.1f} / {load1[2]:.1f} "
          f"after")
    print(f"{'measurement':58s} {'baseline':>10s} {'this tree':>10s} {'ratio':>7s}")
    for kind, label, unit, higher in MEASUREMENTS:
        if kind not in kinds:
            continue
        b = statistics.median(x["value"] for x in results[kind, "baseline"])
        t = statistics.median(x["value"] for x in results[kind, "this"])
        ratio = t / b if higher else b / t
        print(f"{label + ' [' + unit + ']':58s} {b:10.2f} {t:10.2f} {ratio:6.2f}x")
        same = {k for k in results[kind, "baseline"][0] if k != "value"
                and all(x.get(k) == results[kind, "baseline"][0][k] for x in results[kind, "baseline"] + results[kind, "this"])}
        for k in sorted(set(results[kind, "baseline"][0]) - {"value"}):
            vals = {who: results[kind, who][0][k] for who in ("baseline", "this")}
            print(f"    {k}: {vals['baseline']} | {vals['this']}{'' if k in same else '  (differ)'}")


# --------------------------------------------------------------------------------------- this tree alone
def alone(a: argparse.Namespace) -> None:
    gt = a.dataset / "ground_truth"
    t1 = gt / "tier1" / "task_001.yaml"
    for mode, steps in (("state", a.steps), ("rgb", a.rgb_steps)):
        sps = steps_per_second(t1, mode, steps, a.size)
        what = "nothing rendered" if mode == "state" else f"both cameras at {a.size} x {a.size}"
        print(f"{mode:5s} mode: {sps:7.1f} env steps/s ({what}; tier1/task_001, {steps} random steps)")
    t4 = gt / f"{a.task}.yaml"
    wall, n, ok, sim = scripted_episode(t4, "state", a.size)
    print(f"scripted {a.task}, state mode: {wall:.1f} s wall, {n} steps, {sim:.1f} s simulated, success {ok}")
    if a.skip_rgb_episode:
        w, k, _, _ = scripted_episode(t4, "rgb", a.size, limit=a.steps)
        print(f"scripted {a.task}, rgb mode: ~{w / k * n:.0f} s wall extrapolated from its first {k} steps "
              f"({w / k * 10:.2f} s per 10 steps)")
    else:
        wall, n, ok, sim = scripted_episode(t4, "rgb", a.size)
        print(f"scripted {a.task}, rgb mode: {wall:.1f} s wall, {n} steps, {sim:.1f} s simulated, success {ok}")
    wall, ok, sim = runner_wall(gt / f"{a.run_task}.yaml")
    print(f"runner on the Panda, {a.run_task}: {wall:.1f} s wall, {sim:.1f} s simulated, success {ok}")
    if a.release:
        res = release_run(a.dataset, a.workers)
        print(f"whole release on the Panda, {a.workers} workers: {res['value']:.1f} min wall, success {res['success']}")


def main() -> None:
    from wbm_gen.model.dataset import default_dataset

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataset", type=Path, default=default_dataset())
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--rgb-steps", type=int, default=100)
    ap.add_argument("--size", type=int, default=128)
    ap.add_argument("--task", default="tier4/task_002", help="the scripted episode's task")
    ap.add_argument("--run-task", default="tier1/task_001", help="the runner's task")
    ap.add_argument("--release", action="store_true", help="also run the whole release on the Panda")
    ap.add_argument("--workers", type=int, default=2, help="processes of the release run")
    ap.add_argument("--baseline", metavar="REV", help="measure REV (a git revision or a tree) side by side")
    ap.add_argument("--repeat", type=int, default=3, help="alternating runs per tree (with --baseline)")
    ap.add_argument("--only", help="with --baseline: these measurements only, comma-separated (state,rgb,...)")
    ap.add_argument("--skip-rgb-episode", action="store_true",
                    help="extrapolate the rgb episode from --steps of it instead of running it to the end")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.worker:
        print(json.dumps(measure(a.worker, a)))
    elif a.baseline:
        side_by_side(a)
    else:
        alone(a)


if __name__ == "__main__":
    main()
