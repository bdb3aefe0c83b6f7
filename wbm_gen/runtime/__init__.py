"""Where and how commands run: the worker pool, the output lock, the Ctrl-C rule and the seed formulas."""

from __future__ import annotations

from .lock import LOCK, OutputLock
from .pool import BACKENDS, START_METHODS, check_backend, completed_jobs, map_jobs
from .seeds import episode_seed, layout_generator, perception_generator, task_generator, task_number
from .signals import ignore_sigint, sigint_deferred

__all__ = ["BACKENDS", "LOCK", "OutputLock", "START_METHODS", "check_backend", "completed_jobs", "episode_seed",
           "ignore_sigint", "layout_generator", "map_jobs", "perception_generator", "sigint_deferred",
           "task_generator", "task_number"]
