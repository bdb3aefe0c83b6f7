"""The tasks an :class:`~.assembly.AssemblyEnv` lays out: step budgets, entries of a task set, image sizes."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Sequence

import numpy as np

from ..model.errors import UsageError
from ..model.profile import WorkspaceProfile, load_tier_profile
from ..model.task import Task
from ..model.taskset import TaskRef, TaskSet, load_taskset, task_key, tier_from_path


def step_budget(tier: int | None, tier_profile: str | Path = "released") -> int:
    """The tier's episode step budget (``tiers.N.env.max_steps`` of the tier profile); an untiered task gets
    the largest budget of the profile.

    Raises:
        ProfileError: the profile has no budget for that tier.
    """
    from ..model.errors import ProfileError

    prof = load_tier_profile(tier_profile)
    budgets = {k: (v.get("env") or {}).get("max_steps") for k, v in (prof.data.get("tiers") or {}).items()}
    budgets = {k: int(v) for k, v in budgets.items() if v is not None}
    if tier is None and budgets:
        return max(budgets.values())
    if tier not in budgets:
        raise ProfileError(f"no step budget for tier {tier}", file=prof.source, path=f"$.tiers.{tier}.env.max_steps",
                           hint="add 'env: {max_steps: N}' to the tier, or pass max_steps=")
    return budgets[tier]


class Entry:
    """One task the environment can lay out: key, tier, and the task (loaded and checked on first use)."""

    def __init__(self, key: str, tier: int | None, path: str | None, task: Task | None = None):
        self.key, self.tier, self.path, self._task = key, tier, path, task

    def task(self, profile: WorkspaceProfile) -> Task:
        if self._task is None:
            from ..validators.precheck import load_checked_task

            self._task = load_checked_task(self.path, profile)
        if self._task.initial_blocks is None:
            from ..model.errors import TaskError

            raise TaskError("has no initial_blocks (a target-only solver input): give its ground_truth twin",
                            file=self.path, path="$")
        return self._task


def entries(task: Any, tasks: Any, profile: WorkspaceProfile) -> list[Entry]:
    if (task is None) == (tasks is None):
        raise UsageError("give exactly one of task= (a task file or Task) and tasks= (a task set or paths)")
    if task is not None:
        if isinstance(task, Task):
            from ..validators.precheck import check_task

            key = task_key(task.path) if task.path else "task"
            return [Entry(key, tier_from_path(task.path) if task.path else None, task.path,
                           check_task(task, profile))]
        if isinstance(task, TaskRef):
            return [Entry(task.key, task.tier, str(task.path))]
        tasks = [task]
    ts = tasks if isinstance(tasks, TaskSet) else load_taskset(tasks)
    if len(ts) == 0:
        raise UsageError("the task set is empty")
    return [Entry(t.key, t.tier, str(t.path)) for t in ts]


def image_size(image_size: int | Sequence[int]) -> tuple[int, int]:
    hw = (image_size, image_size) if isinstance(image_size, int) else tuple(image_size)
    if len(hw) != 2 or not all(isinstance(v, (int, np.integer)) and 8 <= v <= 4096 for v in hw):
        raise UsageError(f"image_size must be an int or (height, width), each 8..4096 pixels, got {image_size!r}")
    return int(hw[0]), int(hw[1])
