"""The runner and the environment's scripted policy are one executor path: the same actions, tick for tick."""

from __future__ import annotations

import numpy as np

from wbm_gen.sim.robots.panda import Panda


def test_the_runner_and_the_scripted_policy_send_the_same_actions(dataset, monkeypatch):
    """With exact perception reporting at every control tick both see the same states at the same ticks, so the
    one driver makes the same actions of them: the runner stepping the physics itself, the policy one
    ``act(obs)`` per env step. (At the env's default 5 Hz the policy waits for each report: a test below.)"""
    from wbm_gen.env.assembly import AssemblyEnv
    from wbm_gen.env.policies import ScriptedPolicy
    from wbm_gen.env.rollout import reset_policy, rollout
    from wbm_gen.sim import run_task, with_overrides
    from wbm_gen.sim.world.params import load_sim_params

    sent: list[np.ndarray] = []
    step = Panda.step

    def recording(self, action):
        sent.append(np.array(action, float))
        return step(self, action)

    monkeypatch.setattr(Panda, "step", recording)
    path = dataset / "ground_truth" / "tier1" / "task_001.yaml"
    rec = run_task(path, robot="panda")
    by_runner, sent[:] = list(sent), []
    every_tick = with_overrides(load_sim_params(), {"env": {"perception_hz": 20.0}})  # the controller's rate
    env = AssemblyEnv(task=path, obs_mode="state", sim_params=every_tick)
    obs, _ = env.reset(seed=0)
    policy = ScriptedPolicy(params=every_tick)
    reset_policy(env, policy, 0)
    end = rollout(env, policy, obs)
    by_policy = list(sent)
    assert rec.score["success"] and end.terminated and not end.policy_done
    # the policy's episode ends once the built target has stood for the settle time with the hand clear, the
    # runner's after parking and settling
    assert 500 < len(by_policy) < len(by_runner)
    assert np.array_equal(np.array(by_policy), np.array(by_runner[:len(by_policy)]))
