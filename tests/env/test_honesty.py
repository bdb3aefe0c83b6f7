"""The environment gives a policy nothing a robot lacks (issue 18, deliverable 6).

- no ground-truth path or pick layout reaches a policy: everything ``reset`` / ``step`` return and everything
  ``wbm-gen eval`` hands a policy is walked for the task file's path and the file's initial poses;
- a success counts only once the robot has let go and the structure has stood for ``env.success_settle``; a
  structure knocked over right after the last brick is let go is no success;
- brick poses come at the perception's rate (5 Hz), the held brick's too, not at every 20 Hz step;
- the executor and the scripted policy are told assumed errors, never the perception's true ones.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest
import yaml

from wbm_gen.env.assembly import AssemblyEnv
from wbm_gen.env.policies import ScriptedPolicy
from wbm_gen.env.rollout import reset_policy, rollout
from wbm_gen.sim import with_overrides
from wbm_gen.sim.sensors.perception import perception_spec
from wbm_gen.sim.world.params import load_sim_params

#: sim.yaml's documented defaults, stated here on their own: 5 Hz perception, 1 s settle, the 20 Hz controller,
#: the assumed 1 mm bias and 0.3 mm jitter
PERCEPTION_HZ, SETTLE_S, CONTROL_HZ, ASSUMED_M = 5.0, 1.0, 20.0, (0.001, 0.0003)


def _leaves(obj: Any) -> Iterator[Any]:
    """Every string and every numeric vector in ``obj`` (dicts, lists, tuples and arrays walked through)."""
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield str(k)
            yield from _leaves(v)
    elif isinstance(obj, (list, tuple)) and not all(isinstance(v, (int, float)) for v in obj):
        for v in obj:
            yield from _leaves(v)
    elif isinstance(obj, np.ndarray) and obj.ndim > 1:
        for row in obj:
            yield from _leaves(row)
    else:
        yield obj


def _leaks(obj: Any, path: str, layout: list[tuple[float, float]]) -> list[str]:
    """What of the ground truth ``obj`` holds: the file's path or name, or a vector starting at an initial (x, y)."""
    found = []
    for leaf in _leaves(obj):
        if isinstance(leaf, str):
            if path in leaf or "task_001.yaml" in leaf or "ground_truth" in leaf:
                found.append(f"path {leaf!r}")
            continue
        v = np.asarray(leaf, dtype=object).reshape(-1)
        if len(v) >= 2 and all(isinstance(c, (int, float, np.floating, np.integer)) for c in v[:2]):
            xy = np.asarray(v[:2], float)
            found += [f"initial pose {tuple(xy)}" for p in layout if np.allclose(xy, p, atol=1e-6, rtol=0)]
    return found


@pytest.fixture(scope="module")
def ground_truth(tier1):
    """(the task file's path, its initial (x, y) per brick), read from the file with yaml alone."""
    doc = yaml.safe_load(tier1.read_text())
    return str(tier1), [tuple(b["pos"][:2]) for b in doc["initial_blocks"]]


def test_the_walker_finds_what_it_looks_for(tier1, ground_truth):
    # the check below is not one that cannot fail: the file's own initial_blocks and the env's task entry hold them
    path, layout = ground_truth
    doc = yaml.safe_load(tier1.read_text())
    assert len(_leaks(doc["initial_blocks"], path, layout)) == len(layout) == 2
    env = AssemblyEnv(task=tier1, obs_mode="state")
    env.reset(seed=0)
    assert _leaks(list(env.task_entry), path, layout)
    env.close()


def test_no_ground_truth_path_or_pick_layout_in_what_reset_and_step_return(tier1, ground_truth):
    path, layout = ground_truth
    # noisy perception: the observation's perceived poses are not the layout to the micrometre (the oracle's are,
    # and are allowed to be: the cameras see the pick area)
    env = AssemblyEnv(task=tier1, obs_mode="state", perception="noisy")
    obs, info = env.reset(seed=0)
    seen = [obs, info, env.task_spec()]
    for a in np.random.default_rng(0).uniform(-1, 1, (6, 7)):
        seen += list(env.step(a))
    assert _leaks(seen, path, layout) == []
    # nor the perception's error: a robot does not know it
    assert info["perception"] == env.task_spec()["perception"] == {"rate_hz": PERCEPTION_HZ}
    assert "path" not in info["task"] and "key" not in env.task_spec()["task"]
    # the true success is there for logging, under both names
    assert info["is_success"] is info["success"] is False
    env.close()


class Recorder:
    """A policy that keeps what it is handed: the reset's argument and every act's."""

    name = "recorder"

    def __init__(self):
        self.specs: list[Any] = []
        self.observations: list[Any] = []

    def reset(self, spec):
        self.specs.append(spec)

    def act(self, obs):
        self.observations.append(obs)
        return np.zeros(7)


def test_wbm_gen_eval_hands_a_policy_the_spec_and_observations_only(tier1, ground_truth):
    from wbm_gen.env.evaluate import evaluate

    path, layout = ground_truth
    policy = Recorder()
    [rec] = evaluate(str(tier1), policy, max_steps=5, perception=perception_spec("noisy", bias_mm=3.0))
    assert rec.status == "ran" and rec.steps == 5
    [spec] = policy.specs
    assert set(spec) == {"instruction", "task", "bricks", "robot", "perception", "max_steps", "episode_seed"}
    assert _leaks(spec, path, layout) == [] and _leaks(policy.observations, path, layout) == []
    # the observations are the observation space's keys, nothing of info (success, accuracy, events ...)
    space = set(AssemblyEnv(task=tier1, obs_mode="state").observation_space)
    assert len(policy.observations) == 5 and all(set(o) == space for o in policy.observations)
    # the true 3 mm is nowhere in what the policy got
    assert 3.0 not in [v for v in _leaves(spec) if isinstance(v, float)]


def _awake():
    # island sleeping off: a brick moved by hand must be integrated at once, asleep or not (MuJoCo 4 has no wake call)
    return with_overrides(load_sim_params(), {"solver": {"sleep": False}})


def _scripted_run(tier1, knock: bool):
    """tier1/task_001 with the scripted policy; with ``knock``, the top brick is lifted 3 cm, moved 2 cm aside and
    tilted 30 deg at the first step the scorer passes the built target (the hand has just let go of it)."""
    prm = _awake() if knock else load_sim_params()
    env = AssemblyEnv(task=tier1, obs_mode="state", sim_params=prm)
    obs, _ = env.reset(seed=0)
    policy = ScriptedPolicy(params=prm)
    reset_policy(env, policy, 0)
    sc = env.episode.scene
    top = max(env.entries[0].task(env.profile).blocks, key=lambda b: b.pos[2]).name
    log = {"pending": [], "touching": [], "knocked": None}

    def each(_seen, _action, _reward, info):
        log["pending"].append(env.success_pending)
        log["touching"].append(bool(sc.hand_touches()))
        if knock and env.success_pending and log["knocked"] is None:
            m, d = sc.model, sc.data
            j = m.body_jntadr[sc.bricks[top]]
            q, v = m.jnt_qposadr[j], m.jnt_dofadr[j]
            d.qpos[q:q + 3] += (0.02, 0.0, 0.03)
            d.qpos[q + 3:q + 7] = (math.cos(math.radians(15)), math.sin(math.radians(15)), 0.0, 0.0)
            d.qvel[v:v + 6] = 0.0
            log["knocked"] = info["step"]

    end = rollout(env, policy, obs, each)
    from wbm_gen.scoring import score_task

    score = score_task(env.entries[0].task(env.profile), env.final_state(), env.profile, task="tier1/task_001", tier=1)
    env.close()
    return end, log, score


def test_success_ends_an_episode_only_after_the_settle_time_with_the_hand_clear(tier1):
    end, log, score = _scripted_run(tier1, knock=False)
    assert end.terminated and not end.truncated and end.info["success"] and end.info["is_success"] and score.success
    first = log["pending"].index(True)  # the first step after which the scorer passed the state (0-based)
    # it has then passed at every step for 1 s: 20 steps at 20 Hz, and the episode ends at that step
    assert all(log["pending"][first:-1]) and len(log["pending"]) - 1 - first == SETTLE_S * CONTROL_HZ
    # the robot had let go: no step with the hand touching a brick counted towards the success
    assert not any(p and t for p, t in zip(log["pending"], log["touching"]))
    assert any(log["touching"][:first])  # it did hold the bricks before: the check above could fail


def test_a_structure_knocked_over_right_after_the_last_brick_is_let_go_is_no_success(tier1):
    end, log, score = _scripted_run(tier1, knock=True)
    assert log["knocked"] is not None
    # no termination: the success never stood for the settle time; the policy parked and said it was done
    assert not end.terminated and end.policy_done and not end.info["success"] and not end.info["is_success"]
    assert not score.success and score.bricks_ok < 2


def test_brick_poses_come_at_the_perceptions_rate(tier1):
    env = AssemblyEnv(task=tier1, obs_mode="state", perception="noisy")
    obs, _ = env.reset(seed=1)
    t0, count0 = env.episode.time, env.episode.perception.count
    rows = [obs]
    for _ in range(12):
        rows.append(env.step(np.zeros(7))[0])
    period = round(CONTROL_HZ / PERCEPTION_HZ)  # a report every 4th step
    ages = [round(float(o["bricks_age"][0]), 6) for o in rows]
    assert t0 == 0.0 and ages == [0.0, 0.05, 0.1, 0.15] * 3 + [0.0]
    for k in range(1, len(rows)):
        same = np.array_equal(rows[k]["bricks_pos"], rows[k - 1]["bricks_pos"])
        # between reports the last one is repeated; a new report draws new noise
        assert same is (k % period != 0), k
    assert env.episode.perception.count - count0 == 12 // period
    env.close()


def test_the_held_brick_is_reported_as_stale_as_the_others(tier1):
    """The scripted policy's episode (oracle): every observed pose is the true pose at the last report, the held
    brick's too, so a brick carried at up to 0.4 m/s is seen centimetres behind."""
    env = AssemblyEnv(task=tier1, obs_mode="state")
    obs, _ = env.reset(seed=0)
    policy = ScriptedPolicy()
    reset_policy(env, policy, 0)
    sc = env.episode.scene
    truth = [np.array([sc.brick_pose(n)[0] for n in sc.bricks])]
    lags = []

    def each(seen, _action, _reward, _info):
        now = np.array([sc.brick_pose(n)[0] for n in sc.bricks])
        truth.append(now)
        o = env._observe()
        back = round(float(o["bricks_age"][0]) * CONTROL_HZ)
        assert np.array_equal(o["bricks_pos"], truth[-1 - back]), len(truth)
        lags.append(float(np.max(np.linalg.norm(o["bricks_pos"] - now, axis=1))))

    end = rollout(env, policy, obs, each)
    assert end.terminated
    assert max(lags) > 0.01  # the held brick, moving, was seen more than 1 cm behind where it was
    env.close()


def _sigmas(monkeypatch) -> list[tuple[float, float]]:
    """The assumed (bias, jitter) every Executor is made with (the real constructor runs)."""
    from wbm_gen.sim.executor.process import Executor

    got: list[tuple[float, float]] = []
    init = Executor.__init__

    def spy(self, *args, noise=(0.0, 0.0), **kwargs):
        got.append(tuple(noise))
        init(self, *args, noise=noise, **kwargs)

    monkeypatch.setattr(Executor, "__init__", spy)
    return got


class _Stop(Exception):
    pass


def test_the_runner_tells_the_executor_the_assumed_noise_not_the_true_one(tier1, monkeypatch):
    from wbm_gen.cli.main import main
    from wbm_gen.sim import run_task
    from wbm_gen.sim.control import driver

    got = _sigmas(monkeypatch)

    def stop(*_args, **_kwargs):  # the run's motion after the executor is made is not what is tested here
        raise _Stop

    monkeypatch.setattr(driver, "drive", stop)
    with pytest.raises(_Stop):
        run_task(tier1, robot="hand", perception=perception_spec("noisy", bias_mm=3.0, jitter_mm=2.0))
    with pytest.raises(_Stop):
        run_task(tier1, robot="hand", perception="oracle")
    with pytest.raises(_Stop):
        main(["run", str(tier1), "--robot", "hand", "--perception", "noisy", "--pose-bias-mm", "3",
              "--assumed-bias-mm", "2.5", "-q"])
    with pytest.raises(_Stop):
        main(["run", str(tier1), "--robot", "hand", "--assumed-jitter-mm", "0.5", "-q"])
    assert got == [ASSUMED_M, ASSUMED_M, (0.0025, ASSUMED_M[1]), (ASSUMED_M[0], 0.0005)]
    assert main(["run", str(tier1), "--assumed-bias-mm", "-1", "-q"]) == 2


def test_the_scripted_policy_assumes_the_setting_not_the_perceptions_noise(tier1, monkeypatch, capsys):
    from wbm_gen.cli.main import main

    got = _sigmas(monkeypatch)
    env = AssemblyEnv(task=tier1, obs_mode="state", perception=perception_spec("noisy", bias_mm=3.0))
    env.reset(seed=0)
    ScriptedPolicy().reset({**env.task_spec(), "episode_seed": 0})
    ScriptedPolicy(assumed=(0.0025, 0.001)).reset({**env.task_spec(), "episode_seed": 0})
    env.close()
    # wbm-gen eval's flags reach the policy it runs
    assert main(["eval", str(tier1), "--perception", "noisy", "--pose-bias-mm", "3", "--assumed-bias-mm", "0.5",
                 "--max-steps", "2", "-q"]) == 0
    capsys.readouterr()
    assert got == [ASSUMED_M, (0.0025, 0.001), (0.0005, ASSUMED_M[1])]
