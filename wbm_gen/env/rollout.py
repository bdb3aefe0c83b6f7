"""One episode of a policy on an :class:`~.assembly.AssemblyEnv`: what ``wbm-gen eval`` and ``wbm-gen demos`` both run.

The policy is reset with the task spec (:meth:`~.assembly.AssemblyEnv.task_spec`) and the episode's seed, never
with the environment's ``info`` (the simulator's truth, for logging), and acts on observations alone until the
episode terminates (a settled success), is truncated (the step budget), or the policy says it is ``done`` while
no success is settling. A success that is still settling when the policy is done is stepped on with the
policy's own (holding) actions until it settles or fails: a structure that topples right after the last brick
is let go is scored after it has toppled, not before.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass
class Ending:
    """How an episode ended.

    Attributes:
        terminated: A settled success ended it.
        truncated: The step budget ended it.
        policy_done: The policy said it was done.
        info: The last step's ``info`` (the caller's log; never the policy's).
    """

    terminated: bool
    truncated: bool
    policy_done: bool
    info: Mapping[str, Any]


def reset_policy(env, policy, episode_seed: int) -> None:
    """Reset ``policy`` for the episode ``env`` has just been reset to: its task spec and the episode's seed."""
    policy.reset({**env.task_spec(), "episode_seed": int(episode_seed)})


def rollout(env, policy, obs: Mapping[str, np.ndarray],
            each: Callable[[Mapping[str, np.ndarray], np.ndarray, float, Mapping[str, Any]], None] | None = None
            ) -> Ending:
    """Step ``env`` with ``policy.act(obs)`` (float32, the action space's type) until the episode ends.

    Args:
        env: An :class:`~.assembly.AssemblyEnv` just reset (and its policy reset with :func:`reset_policy`).
        policy: The policy.
        obs: The reset's observation.
        each: Called after every step with (the observation the action was chosen from, the action, the
            reward, the step's ``info``).

    Returns:
        How the episode ended.
    """
    while True:
        action = np.asarray(policy.act(obs), dtype=np.float32)
        seen = obs
        obs, reward, terminated, truncated, info = env.step(action)
        if each is not None:
            each(seen, action, float(reward), info)
        done = bool(getattr(policy, "done", False))
        if terminated or truncated or (done and not env.success_pending):
            return Ending(bool(terminated), bool(truncated), done, info)
