"""Policies: the scripted executor solves a release task through the environment alone; random and module:attr."""

from __future__ import annotations

import numpy as np
import pytest

from wbm_gen.env.assembly import AssemblyEnv
from wbm_gen.env.policies import CallablePolicy, RandomPolicy, ScriptedPolicy, resolve_policy
from wbm_gen.model.errors import UsageError


def test_scripted_policy_solves_a_tier1_release_task(tier1):
    env = AssemblyEnv(task=tier1, obs_mode="state")
    obs, _ = env.reset(seed=0)
    policy = ScriptedPolicy()
    policy.reset(env.task_spec())  # the task spec alone: the target, the bricks, the robot, the perception's rate
    for _ in range(env.max_steps):
        obs, reward, terminated, truncated, info = env.step(policy.act(obs))
        if terminated or truncated or (policy.done and not env.success_pending):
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


def _actions(policy, info, n):
    policy.reset(info)
    return np.array([policy.act({}) for _ in range(n)])


def test_random_policy_is_seeded_per_episode():
    p = RandomPolicy(seed=1)
    a = _actions(p, {"episode_seed": 7}, 5)
    assert a.shape == (5, 7) and a.dtype == np.float64
    # reset reseeds: the same episode seed, after other draws and from another object, gives the same actions
    p.act({})
    assert np.array_equal(_actions(p, {"episode_seed": 7}, 5), a)
    assert np.array_equal(_actions(RandomPolicy(seed=99), {"episode_seed": 7}, 5), a)
    # another episode seed, another sequence; successive actions of one episode differ too
    assert not np.array_equal(_actions(p, {"episode_seed": 8}, 5), a)
    assert len({tuple(x) for x in a}) == 5
    # without an episode seed the constructor's seed is used, so two policies of one seed agree and of two differ
    assert np.array_equal(_actions(RandomPolicy(seed=3), {}, 5), _actions(RandomPolicy(seed=3), {}, 5))
    assert not np.array_equal(_actions(RandomPolicy(seed=3), {}, 5), _actions(RandomPolicy(seed=4), {}, 5))


def test_random_policy_draws_uniformly_in_the_action_box():
    from scipy import stats

    a = _actions(RandomPolicy(), {"episode_seed": 11}, 4000)
    assert np.all(a >= -1) and np.all(a <= 1)
    # each of the 7 components, and all of them pooled, pass a Kolmogorov-Smirnov test against U(-1, 1);
    # with the fixed seed this is deterministic, and a shifted or narrowed range fails it by far
    for column in (*a.T, a.ravel()):
        assert stats.kstest(column, stats.uniform(loc=-1, scale=2).cdf).pvalue > 0.001
    # the components are drawn independently: no correlation between any two beyond sampling noise (|r| ~ 1/sqrt(n))
    r = np.corrcoef(a.T)
    assert np.max(np.abs(r - np.eye(7))) < 4 / np.sqrt(len(a))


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
