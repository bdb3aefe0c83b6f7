"""The seed formulas: one per generated task, one per episode (env resets, demos, perception)."""

from __future__ import annotations

import re
import zlib

import numpy as np

from ..model.taskset import key_tier

#: The trailing number of a key's last part (``tier1/task_007`` -> 7).
_NUMBER = re.compile(r"(\d+)$")
#: Where the perception's and the pick-layout jitter's draws part from the others of an episode (numpy
#: SeedSequence spawn keys; the episode's own ``SeedSequence(seed)`` is the environment's and the policy's).
_PERCEPTION_STREAM, _LAYOUT_STREAM = 1, 2


def task_number(key: str) -> int:
    """The NNN of a task key's ``task_NNN``, else the key's crc32 (a stable number for any other name).

    Args:
        key: A task key, ``tierN/task_NNN`` (:func:`wbm_gen.model.taskset.task_key`).
    """
    m = _NUMBER.search(key.rsplit("/", 1)[-1])
    # crc32, not hash(): str hashes change between processes
    return int(m.group(1)) if m else zlib.crc32(key.encode("utf-8"))


def episode_seed(seed: int | None, key: str, episode: int = 0) -> int:
    """The seed of episode ``episode`` of task ``key`` in a run seeded ``seed``: everything random in it.

    The first 32-bit word of ``SeedSequence([seed, tier, task number, episode])`` (seed None counts as 0,
    an untiered key as tier 0; :func:`task_number`), so it depends on the run seed, the task key and the
    episode only, never on the worker, the backend or the order episodes ran in. ``wbm-gen eval --seed S``
    resets its episode ``i`` of a task with it, and ``wbm-gen demos --seed S`` records its episode ``i``
    with it, so the two are the same episode. It is what ``gymnasium.Env.reset(seed=...)`` takes.

    Args:
        seed: The run seed (>= 0), or None.
        key: The task key (``tierN/task_NNN``).
        episode: Which episode of the task (0, 1, ...).

    Returns:
        An int in [0, 2**32).
    """
    ss = np.random.SeedSequence([0 if seed is None else int(seed), key_tier(key) or 0, task_number(key),
                                 int(episode)])
    return int(ss.generate_state(1, np.uint32)[0])


def _stream(seed: int, stream: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(stream,)))


def perception_generator(seed: int) -> np.random.Generator:
    """The numpy Generator of an episode's perception noise, from the episode's seed (:func:`episode_seed`).

    A stream of its own: the environment's generator (``reset(seed=...)``) and the random policy draw from
    ``SeedSequence(seed)`` itself, the perception from its child ``SeedSequence(seed, spawn_key=(1,))``.

    Args:
        seed: The episode's seed (for ``wbm-gen run --seed S``, ``episode_seed(S, key)``: episode 0).
    """
    return _stream(seed, _PERCEPTION_STREAM)


def layout_generator(seed: int) -> np.random.Generator:
    """The numpy Generator of an episode's pick-layout jitter, from the episode's seed (:func:`episode_seed`):
    ``SeedSequence(seed, spawn_key=(2,))``, apart from the perception's and the environment's draws, and
    free of the task file's path (the same task under another path jitters alike).

    Args:
        seed: The episode's seed (for ``wbm-gen run --seed S``, ``episode_seed(S, key)``: episode 0).
    """
    return _stream(seed, _LAYOUT_STREAM)


def task_generator(seed: int, tier: int, index: int) -> np.random.Generator:
    """The numpy Generator task ``index`` of ``tier`` is drawn from in a generate run seeded ``seed``:
    ``SeedSequence([seed, tier, index])``, so a task depends on these three numbers only."""
    return np.random.default_rng(np.random.SeedSequence([int(seed), int(tier), int(index)]))


__all__ = ["episode_seed", "layout_generator", "perception_generator", "task_generator", "task_number"]
