"""The simulation does exactly what it did before the speed work: a fingerprint of every action, event and final
brick pose, compared with one recorded before the speed work (first at bb88a4e; recorded again at 33ae54a, whose
motion driver sends float32 actions, the action space's type, a deliberate change).

Covered: the runner (:func:`wbm_gen.sim.run_task`) on the Panda for tier1/task_001 and tier3/task_004 and on the
mocap hand for tier1/task_001, and the environment in state mode driven by the scripted policy on the same two
Panda tasks. Each trace keeps the number of 20 Hz actions, a sha256 of the first 300 and of all of them (rounded
to 9 decimals), a sha256 of the events and step outcomes, the simulated time and every brick's final free-joint
state (position and quaternion, compared to 1e-12).

A speed-up that changes the physics or the control by one bit somewhere shows here: an action drifts, an event
moves, a brick ends elsewhere. MuJoCo's arithmetic may differ on another CPU or MuJoCo build, so the recorded
values hold for this machine's build; after a deliberate change of behaviour, record them again with
``PYTHONPATH=. python tests/sim/test_same_behaviour.py --write`` (and say why in the commit).
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
from pathlib import Path
from typing import Any
from unittest import mock

import numpy as np
import pytest

os.environ.setdefault("MUJOCO_GL", "egl")

RECORD = Path(__file__).resolve().parents[1] / "data" / "behaviour_fingerprints.json"
#: (trace name, tier, task, how it is driven, robot)
CASES = [("run-panda-tier1-task_001", 1, "task_001", "run", "panda"),
         ("run-panda-tier3-task_004", 3, "task_004", "run", "panda"),
         ("run-hand-tier1-task_001", 1, "task_001", "run", "hand"),
         ("env-scripted-tier1-task_001", 1, "task_001", "env", "panda"),
         ("env-scripted-tier3-task_004", 3, "task_004", "env", "panda")]
#: Actions hashed on their own: where a divergence starts shows as this hash still matching or not.
FIRST = 300
#: Brick poses agree to this (m, and quaternion components).
POSE_TOL = 1e-12


def _sha(obj: Any) -> str:
    return hashlib.sha256(obj if isinstance(obj, bytes) else json.dumps(obj, sort_keys=True).encode()).hexdigest()


def _actions_sha(actions: list[np.ndarray]) -> str:
    a = np.round(np.asarray(actions, dtype=float).reshape(-1, 7), 9) + 0.0  # + 0.0: -0.0 hashes as 0.0
    return _sha(a.tobytes())


def _brick_states(scene) -> dict[str, list[float]]:
    m, d = scene.model, scene.data
    out = {}
    for name, body in scene.bricks.items():
        adr = int(m.jnt_qposadr[m.body_jntadr[body]])
        out[name] = [float(v) for v in d.qpos[adr:adr + 7]]
    return out


def _trace(actions, scene, events, outcomes, sim_s: float) -> dict[str, Any]:
    return {"actions": len(actions), "first_sha256": _actions_sha(actions[:FIRST]), "all_sha256": _actions_sha(actions),
            "events_sha256": _sha(events), "outcomes_sha256": _sha(outcomes), "sim_s": round(float(sim_s), 6),
            "bricks": _brick_states(scene)}


def run_trace(path: Path, robot: str) -> dict[str, Any]:
    """The runner's trace of one task: every action its motion driver made, its events, outcomes, final bricks."""
    from wbm_gen.sim import run_task
    from wbm_gen.sim.control.driver import MotionDriver
    from wbm_gen.sim.run import runner

    actions: list[np.ndarray] = []
    scenes: list[Any] = []
    next_action, make_scene = MotionDriver.next_action, runner.make_scene

    def recorded(self, obs):
        a = next_action(self, obs)
        if a is not None:
            actions.append(np.array(a, dtype=float))
        return a

    def kept(*args, **kwargs):
        scenes.append(make_scene(*args, **kwargs))
        return scenes[-1]

    with mock.patch.object(MotionDriver, "next_action", recorded), mock.patch.object(runner, "make_scene", kept):
        rec = run_task(path, robot=robot)
    assert rec.status == "ran", rec.error
    return _trace(actions, scenes[0], rec.events, [o.to_dict() for o in rec.steps], rec.sim_s)


def env_trace(path: Path) -> dict[str, Any]:
    """The environment's trace of one scripted-policy episode in state mode (seed 0)."""
    from wbm_gen.env import AssemblyEnv, ScriptedPolicy
    from wbm_gen.env.rollout import reset_policy, rollout

    env = AssemblyEnv(task=path, obs_mode="state")
    obs, _ = env.reset(seed=0)
    policy = ScriptedPolicy()
    reset_policy(env, policy, 0)
    actions, events = [], []

    def each(_seen, action, _reward, info):
        actions.append(np.array(action, dtype=float))
        events.append(info["events"])

    end = rollout(env, policy, obs, each)
    out = _trace(actions, env.episode.scene, events, [o.to_dict() for o in policy.outcomes], end.info["sim_time"])
    out["success"] = bool(end.info["success"])
    env.close()
    return out


def trace(dataset: Path, tier: int, task: str, how: str, robot: str) -> dict[str, Any]:
    path = dataset / "ground_truth" / f"tier{tier}" / f"{task}.yaml"
    return run_trace(path, robot) if how == "run" else env_trace(path)


@pytest.mark.parametrize("name, tier, task, how, robot", CASES, ids=[c[0] for c in CASES])
def test_the_simulation_is_what_it_was(dataset, name, tier, task, how, robot):
    want = json.loads(RECORD.read_text())[name]
    got = trace(dataset, tier, task, how, robot)
    assert got["actions"] == want["actions"]
    assert got["first_sha256"] == want["first_sha256"], f"the first {FIRST} actions changed"
    assert got["all_sha256"] == want["all_sha256"], "an action changed"
    assert got["events_sha256"] == want["events_sha256"], "the events changed"
    assert got["outcomes_sha256"] == want["outcomes_sha256"], "the step outcomes changed"
    assert got["sim_s"] == want["sim_s"]
    assert got.get("success") == want.get("success")
    assert got["bricks"].keys() == want["bricks"].keys()
    for brick, state in want["bricks"].items():
        np.testing.assert_allclose(got["bricks"][brick], state, rtol=0, atol=POSE_TOL, err_msg=brick)


if __name__ == "__main__":
    if sys.argv[1:] != ["--write"]:
        sys.exit("usage: PYTHONPATH=. python tests/sim/test_same_behaviour.py --write")
    from wbm_gen.model.dataset import default_dataset

    record = {c[0]: trace(default_dataset(), *c[1:]) for c in CASES}
    RECORD.write_text(json.dumps(record, indent=1, sort_keys=True) + "\n")
    print(f"wrote {RECORD}")
