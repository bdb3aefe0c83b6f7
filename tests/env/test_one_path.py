"""The runner and the environment's scripted policy are one executor path: the same actions, tick for tick."""

from __future__ import annotations

import numpy as np

from wbm_gen.sim.robots.panda import Panda


def test_the_runner_and_the_scripted_policy_send_the_same_actions(dataset, monkeypatch):
    """With exact perception both see the same states at the same ticks, so the one driver makes the same
    actions of them: the runner stepping the physics itself, the policy one ``act(obs)`` per env step."""
    import wbm_gen
    from wbm_gen.sim import run_task

    sent: list[np.ndarray] = []
    step = Panda.step

    def recording(self, action):
        sent.append(np.array(action, float))
        return step(self, action)

    monkeypatch.setattr(Panda, "step", recording)
    path = dataset / "ground_truth" / "tier1" / "task_001.yaml"
    rec = run_task(path, robot="panda")
    by_runner, sent[:] = list(sent), []
    (episode,) = wbm_gen.evaluate(path, "scripted", obs_mode="state")
    by_policy = list(sent)
    assert rec.score["success"] and episode.success
    # the policy's episode ends at success (the last brick pressed home), the runner's after parking and settling
    assert 500 < len(by_policy) < len(by_runner)
    assert np.array_equal(np.array(by_policy), np.array(by_runner[:len(by_policy)]))
