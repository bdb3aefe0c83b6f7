"""Solve a task set: parallel solving in task order, plan files named by task key, per-tier summaries."""

from __future__ import annotations

import statistics
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Sequence

from ..model.errors import WbmError
from ..model.io import refuse_overwrite, write_atomic
from ..model.plan import CERTIFIED, Plan
from ..model.profile import load_profile
from ..model.taskset import TaskRef, TaskSet, load_taskset
from ..runtime.pool import check_backend, map_jobs
from ..validators.precheck import load_checked_task
from .checks import DEFAULT_PRESS_MODEL, check_press_model
from .search import MAX_COUNT_BRICKS, solve

#: File name endings taken as task files when walking folders.
#: Plan files are written as ``<task stem>.plan.yaml``; folder walks skip them.
PLAN_SUFFIX = ".plan.yaml"


@dataclass
class TaskOutcome:
    """The result for one task: a plan, or the error that kept it from being solved."""

    input: TaskRef
    plan: Plan | None = None
    error: str | None = None
    plan_file: Path | None = None

    @property
    def status(self) -> str:
        return "error" if self.plan is None else self.plan.status

    def to_dict(self) -> dict[str, Any]:
        p = self.plan
        d: dict[str, Any] = {"task": self.input.key, "path": str(self.input.solver_input), "tier": self.input.tier,
                             "status": self.status,
                             "error": self.error, "plan_file": None if self.plan_file is None else str(self.plan_file)}
        if p is not None:
            d.update({"bricks": p.n_bricks, "steps": len(p.steps), "planning_ms": p.planning_ms,
                      "orders": p.stats.orders, "orders_log10": p.stats.orders_log10,
                      "mean_branching": p.stats.mean_branching, "orders_per_brick": p.stats.orders_per_brick,
                      "states_explored": p.stats.states_explored, "note": p.stats.note,
                      "reason": None if p.reason is None else p.reason.to_dict()})
        return d


@dataclass
class BatchResult:
    """All outcomes, in input order, with the settings used."""

    press_model: str
    count_orders: bool
    outcomes: list[TaskOutcome] = field(default_factory=list)

    @property
    def all_certified(self) -> bool:
        return all(o.status == CERTIFIED for o in self.outcomes)

    def summary(self) -> list[dict[str, Any]]:
        """Per tier (None = untiered) and a final ``total`` row: counts and medians."""
        groups: dict[Any, list[TaskOutcome]] = {}
        for o in self.outcomes:
            groups.setdefault(o.input.tier, []).append(o)
        keys = sorted((k for k in groups if k is not None)) + ([None] if None in groups else [])
        rows = [_row(k, groups[k]) for k in keys]
        rows.append(_row("total", self.outcomes))
        return rows

    def to_dict(self) -> dict[str, Any]:
        return {"press_model": self.press_model, "count_orders": self.count_orders,
                "tasks": [o.to_dict() for o in self.outcomes], "tiers": self.summary()}


def _median(values: Iterable[float]) -> float | None:
    v = list(values)
    return statistics.median(v) if v else None


def _row(tier: Any, outs: Sequence[TaskOutcome]) -> dict[str, Any]:
    plans = [o.plan for o in outs if o.plan is not None]
    return {"tier": tier, "tasks": len(outs), "certified": sum(p.status == CERTIFIED for p in plans),
            "infeasible": sum(p.status != CERTIFIED for p in plans), "errors": len(outs) - len(plans),
            "median_orders": _median(p.stats.orders for p in plans if p.stats.orders is not None),
            "median_planning_ms": _median(p.planning_ms for p in plans if p.planning_ms is not None),
            "median_steps": _median(len(p.steps) for p in plans if p.status == CERTIFIED)}


def plan_path_for(ref: TaskRef, out_dir: Path) -> Path:
    """Where the plan of a task goes: ``out_dir/<task key>.plan.yaml`` (``P/tier1/task_001.plan.yaml``)."""
    return out_dir / (ref.key + PLAN_SUFFIX)


_PROFILES: dict[str | None, Any] = {}


def _solve_file(job: tuple[str, str | None, str, bool, int]) -> tuple[Plan | None, str | None]:
    """Worker: load and solve one file; user errors come back as text, never as exceptions."""
    path, profile_path, press_model, count, max_count = job
    try:
        prof = _PROFILES.get(profile_path)
        if prof is None:
            prof = _PROFILES[profile_path] = load_profile(profile_path)
        task = load_checked_task(path, prof)
        return solve(task, prof, press_model, count_orders=count, max_count_bricks=max_count,
                     task_path=path), None
    except WbmError as exc:
        return None, str(exc)


def solve_files(paths: Sequence[str | Path], out_dir: str | Path | None = None,
                press_model: str = DEFAULT_PRESS_MODEL, count_orders: bool = False, workers: int = 1,
                force: bool = False, profile_path: str | None = None,
                max_count_bricks: int = MAX_COUNT_BRICKS, backend: str = "local",
                ray_address: str | None = None) -> BatchResult:
    """Solve every task under ``paths`` and optionally write the plans.

    Each task is solved once (a release root's ``benchmark_tasks`` / ``ground_truth`` twins are
    one task), after the checks a verdict presupposes (:func:`wbm_gen.validators.load_checked_task`:
    a task that fails them is an ``error`` outcome, not a certificate). Results come back in task
    order (tier, then key) and do not depend on ``workers``.

    Args:
        paths: Task files, folders, release roots or globs, or a :class:`TaskSet`
            (see :func:`wbm_gen.model.taskset.load_taskset`).
        out_dir: Folder for plan files, ``out_dir/<task key>.plan.yaml``; None writes nothing.
        press_model: ``center`` | ``supported`` | ``none``.
        count_orders: Count feasible orders (tasks up to ``max_count_bricks`` bricks).
        workers: Worker processes (1 = in this process), or the CPUs of a Ray cluster started here.
        force: Overwrite existing plan files.
        profile_path: Workspace profile file (None: the shipped one).
        max_count_bricks: Order-counting limit.
        backend, ray_address: ``local`` processes (forked) or ``ray`` (:mod:`wbm_gen.runtime.pool`); the
            plans do not depend on it.

    Raises:
        UsageError: bad arguments, missing paths, or two inputs that are the same task.
        OutputExistsError: a plan file exists and ``force`` is False (checked before solving).
        ProfileError, LoadError: the profile cannot be used.
    """
    check_press_model(press_model)
    check_backend(backend, workers, ray_address)
    load_profile(profile_path)  # fail once, up front, on a bad profile
    inputs = list(paths if isinstance(paths, TaskSet) else load_taskset(paths))
    targets: list[Path | None] = [None] * len(inputs)
    if out_dir is not None:
        for k, inp in enumerate(inputs):
            targets[k] = plan_path_for(inp, Path(out_dir))
            refuse_overwrite(targets[k], force)
    jobs = [(str(i.solver_input), profile_path, press_model, count_orders, max_count_bricks) for i in inputs]
    results = list(map_jobs(_solve_file, jobs, workers=workers, backend=backend, ray_address=ray_address,
                            start_method="fork"))
    batch = BatchResult(press_model, count_orders)
    for inp, target, (plan, error) in zip(inputs, targets, results):
        o = TaskOutcome(inp, plan, error)
        if plan is not None and target is not None:
            write_atomic(target, plan.dumps(), force=force)
            o.plan_file = target
        batch.outcomes.append(o)
    return batch
