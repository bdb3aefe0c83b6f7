"""Policies: the scripted executor solves a release task through the environment alone; random and module:attr."""

from __future__ import annotations

import numpy as np
import pytest

from wbm_gen.env.assembly import AssemblyEnv
from wbm_gen.env.policies import CallablePolicy, RandomPolicy, ScriptedPolicy, resolve_policy
from wbm_gen.model.errors import UsageError


def test_scripted_policy_solves_a_tier1_release_task(tier1):
    env = AssemblyEnv(task=tier1, obs_mode="state")
    obs, info = env.reset(seed=0)
    policy = ScriptedPolicy()
    policy.reset(info)
    for _ in range(env.max_steps):
        obs, reward, terminated, truncated, info = env.step(policy.act(obs))
        if terminated or truncated or policy.done:
            break
    assert (reward, terminated, truncated) == (1.0, True, False)
    assert info["success"] and info["bricks_placed"] == 2
    # the executor ran both plan steps through the environment's actions (20 Hz: 25 physics steps of 2 ms each)
    assert info["sim_time"] == pytest.approx(info["step"] * 0.05)
    policy.close()


def test_scripted_policy_needs_brick_poses():
    from wbm_gen.env.policies import ObservedPerception

    seen = ObservedPerception(["a"], lambda: {"robot0_eef_pos": np.zeros(3)})
    with pytest.raises(UsageError, match="obs_mode='state'"):
        seen.observe()


def test_random_policy_is_seeded_per_episode():
    p = RandomPolicy(seed=1)
    p.reset({"episode_seed": 7})
    a = [p.act({}) for _ in range(3)]
    p.reset({"episode_seed": 7})
    assert np.array_equal(a, [p.act({}) for _ in range(3)])
    # numpy's own Generator with that seed draws the same uniform actions
    assert np.array_equal(a[0], np.random.default_rng(7).uniform(-1, 1, 7))
    assert all(np.all(np.abs(x) <= 1) for x in a)


class _Still:
    def act(self, obs):
        return np.zeros(7)


def _fn(obs):
    return np.ones(7)


def test_resolve_policy_by_name_and_object():
    assert isinstance(resolve_policy("scripted"), ScriptedPolicy)
    assert isinstance(resolve_policy("random"), RandomPolicy)
    # a class is instantiated; an object without reset gets a no-op one
    p = resolve_policy(f"{__name__}:_Still")
    assert isinstance(p, _Still)
    p.reset({})
    f = resolve_policy(f"{__name__}:_fn")
    assert isinstance(f, CallablePolicy) and np.array_equal(f.act({}), np.ones(7))


@pytest.mark.parametrize("spec, message", [
    ("greedy", "one of scripted, random or module:attribute"),
    ("no_such_module_xyz:P", "cannot import module 'no_such_module_xyz'"),
    (f"{__name__}:Missing", "has no attribute 'Missing'"),
    (f"{__name__}:np", "no act(obs) method and is not callable"),
])
def test_resolve_policy_refusals(spec, message):
    with pytest.raises(UsageError, match=message.replace("(", r"\(").replace(")", r"\)")):
        resolve_policy(spec)
