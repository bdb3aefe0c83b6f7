"""Gymnasium environments on the simulated Panda, policies, and ``evaluate`` (``wbm-gen eval``).

Importing this package registers ``wbm_gen/Assembly-v0`` (:class:`.assembly.AssemblyEnv`)::

    import gymnasium as gym
    import wbm_gen.env

    env = gym.make("wbm_gen/Assembly-v0", task="ground_truth/tier1/task_001.yaml", obs_mode="state")
    obs, info = env.reset(seed=0)
    print(info["instruction"])

mujoco is imported only by :mod:`wbm_gen.sim` when an environment is reset.
"""

from __future__ import annotations

import gymnasium as gym

from .assembly import ENV_ID, AssemblyEnv, step_budget
from .evaluate import EpisodeRecord, evaluate, render_report
from .policies import Policy, RandomPolicy, ScriptedPolicy, resolve_policy

if ENV_ID not in gym.registry:
    gym.register(id=ENV_ID, entry_point="wbm_gen.env.assembly:AssemblyEnv")

__all__ = ["ENV_ID", "AssemblyEnv", "EpisodeRecord", "Policy", "RandomPolicy", "ScriptedPolicy", "evaluate",
           "render_report", "resolve_policy", "step_budget"]
