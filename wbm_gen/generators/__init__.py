"""Tier generators: sample, validate and certify new tasks, and write them in the released layout.

Every task is drawn from its own ``numpy.random.Generator`` seeded with
``SeedSequence([seed, tier, index])``, so a task depends only on (seed, tier,
index): the same command writes byte-identical files whatever the worker
count, and task 7 of a 100-task run equals task 7 of a 10-task run.
A draw is kept only if it passes every validator (with the ``released`` tier
rules) and the ABD solver certifies it; otherwise the same generator draws again.
"""

from __future__ import annotations

import hashlib
import json
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from .. import __version__
from ..model.errors import UsageError
from ..model.findings import ERROR
from ..model.io import dump_json, write_atomic
from ..model.profile import WorkspaceProfile, load_profile, load_tier_profile
from ..model.task import Task
from .params import GeneratorParams, load_generator_params
from .pick import pick_layout
from .structure import draw_shape, sample_structure

__all__ = ["GeneratedTask", "GenerationResult", "generate", "generate_task", "load_generator_params"]

#: Draws per task before giving up (the release's tiers need a handful at most).
MAX_ATTEMPTS = 2000
#: Draws with one (bricks, layers, ground bricks) shape before another shape is drawn.
SHAPE_ATTEMPTS = 40


@lru_cache(maxsize=1)
def _default_params() -> GeneratorParams:
    return load_generator_params()


@lru_cache(maxsize=1)
def _released_tiers():
    return load_tier_profile("released")


@dataclass(frozen=True)
class GeneratedTask:
    """One generated task and how it was obtained.

    Attributes:
        index: 1-based task index.
        task: The ground-truth task (``blocks`` and ``initial_blocks``).
        attempts: Draws needed (rejected ones failed a validator or the solver).
        orders: Feasible assembly orders (None when not counted).
    """

    tier: int
    index: int
    task: Task
    attempts: int
    orders: int | None = None


def generate_task(tier: int, seed: int, index: int, profile: WorkspaceProfile | None = None,
                  params: GeneratorParams | None = None, press_model: str | None = None,
                  count_orders: bool = False) -> GeneratedTask:
    """Generate task ``index`` (1-based) of ``tier`` for ``seed``; deterministic.

    Raises:
        UsageError: unknown tier, or no valid task within :data:`MAX_ATTEMPTS` draws.
    """
    from ..planner import solve  # the solver pulls in shapely; keep `import wbm_gen.generators` light
    from ..validators import validate_task

    profile = profile or load_profile()
    params = params or _default_params()
    if tier not in params.tiers:
        raise UsageError(f"no generator for tier {tier}; known tiers: {', '.join(map(str, sorted(params.tiers)))}")
    tiers = _released_tiers()
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), int(tier), int(index)]))
    kwargs = {} if press_model is None else {"press_model": press_model}
    shape = draw_shape(rng, params.tiers[tier])
    for attempt in range(1, MAX_ATTEMPTS + 1):
        if attempt % SHAPE_ATTEMPTS == 0:  # this shape seems too hard to realise: draw another
            shape = draw_shape(rng, params.tiers[tier])
        grid = sample_structure(rng, params.tiers[tier], profile, params, shape)
        if grid is None:
            continue
        blocks = grid.bricks(rng, profile.colors, params.decimals)
        initial = pick_layout(rng, blocks, params.pick, profile.pick_z)
        task = Task(tuple(blocks), tuple(initial))
        if any(f.severity == ERROR for f in validate_task(task, profile, tier=tier, tier_profile=tiers)):
            continue
        # only the verdict matters for a draw; explaining a rejected one would be wasted work
        plan = solve(task.target_only(), profile, count_orders=count_orders, witness_budget=0, **kwargs)
        if not plan.certified:
            continue
        return GeneratedTask(tier, index, task, attempt, plan.stats.orders if count_orders else None)
    raise UsageError(f"tier {tier}, seed {seed}, task {index}: no valid, certified task in {MAX_ATTEMPTS} draws; "
                     "check the generator parameters against the profile")


@dataclass
class GenerationResult:
    """What :func:`generate` wrote."""

    out_dir: Path
    tasks: list[GeneratedTask] = field(default_factory=list)
    files: list[Path] = field(default_factory=list)
    manifest: dict[str, Any] = field(default_factory=dict)


def _job(args: tuple) -> GeneratedTask:
    tier, seed, index, profile_path, count_orders = args
    return generate_task(tier, seed, index, load_profile(profile_path), count_orders=count_orders)


def task_paths(out_dir: Path, tier: int, index: int, width: int) -> tuple[Path, Path]:
    """(benchmark_tasks file, ground_truth file) of a task, as in the release."""
    name = f"task_{index:0{width}d}.yaml"
    return out_dir / "benchmark_tasks" / f"tier{tier}" / name, out_dir / "ground_truth" / f"tier{tier}" / name


def generate(tier: int, n: int, seed: int, out_dir: str | Path, *, profile_path: str | None = None,
             workers: int = 1, force: bool = False, count_orders: bool = False, start: int = 1) -> GenerationResult:
    """Generate ``n`` tasks of ``tier`` and write them in the released layout under ``out_dir``.

    Writes ``benchmark_tasks/tierN/task_NNN.yaml`` (target only),
    ``ground_truth/tierN/task_NNN.yaml`` (target and pick layout) and
    ``manifest.json`` (parameters and each file's sha256). Nothing is written
    if any output file exists and ``force`` is False.

    Args:
        tier: 1-4.
        n: Number of tasks.
        seed: Any integer >= 0.
        out_dir: Output folder.
        profile_path: Workspace profile YAML (default: shipped).
        workers: Processes; the files do not depend on it.
        force: Overwrite existing files.
        count_orders: Record each task's number of feasible assembly orders in the manifest.
        start: Index of the first task (to extend a set).

    Raises:
        UsageError: bad arguments; OutputExistsError: a file exists and not ``force``.
    """
    from ..model.errors import OutputExistsError

    if n < 1 or seed < 0 or workers < 1 or start < 1:
        raise UsageError("need -n >= 1, --seed >= 0, --workers >= 1")
    profile = load_profile(profile_path)
    params = load_generator_params()
    if tier not in params.tiers:
        raise UsageError(f"no generator for tier {tier}; known tiers: {', '.join(map(str, sorted(params.tiers)))}")
    out = Path(out_dir)
    width = max(3, len(str(start + n - 1)))
    indices = list(range(start, start + n))
    targets = [p for i in indices for p in task_paths(out, tier, i, width)]
    manifest_path = out / f"manifest_tier{tier}.json"
    if not force:
        existing = [p for p in [*targets, manifest_path] if p.exists()]
        if existing:
            raise OutputExistsError(f"{len(existing)} output file(s) exist, e.g. {existing[0]}; nothing written",
                                    hint="pass --force to overwrite, or choose another -o")
    jobs = [(tier, seed, i, profile_path, count_orders) for i in indices]
    if workers == 1:
        tasks = [_job(j) for j in jobs]
    else:
        with ProcessPoolExecutor(max_workers=workers) as ex:
            tasks = list(ex.map(_job, jobs, chunksize=max(1, n // (4 * workers))))
    result = GenerationResult(out)
    entries = []
    for gt in tasks:
        bench, truth = task_paths(out, tier, gt.index, width)
        texts = ((bench, gt.task.target_only().dumps()), (truth, gt.task.dumps()))
        for path, text in texts:
            write_atomic(path, text, force=True)
            result.files.append(path)
        entries.append({"index": gt.index, "bricks": len(gt.task.blocks), "attempts": gt.attempts,
                        "orders": gt.orders,
                        "benchmark_task": bench.relative_to(out).as_posix(),
                        "ground_truth": truth.relative_to(out).as_posix(),
                        "sha256": hashlib.sha256(texts[1][1].encode()).hexdigest()})
    result.tasks = tasks
    result.manifest = {"generator": "wbm-gen", "version": __version__, "tier": tier, "seed": seed, "n": n,
                       "start": start, "profile": profile.name, "tasks": entries}
    write_atomic(manifest_path, dump_json(result.manifest), force=True)
    result.files.append(manifest_path)
    return result
