"""The public API: one function per ``wbm-gen`` command, each importing its layer only when called.

Every function follows the command line's rules: it never overwrites an existing output
unless ``force=True``, returns a typed record, and raises only :class:`wbm_gen.WbmError`
subclasses (``UsageError`` for a wrong call, ``LoadError``/``TaskError``/... for bad input,
``OutputExistsError`` for an existing output). ``import wbm_gen`` imports none of the heavy
parts; :func:`run` and :func:`evaluate` import MuJoCo when they are called.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Iterable, Sequence

if TYPE_CHECKING:  # the records each function returns
    import networkx

    from .demos.info import DemosInfo
    from .demos.produce import DemosResult
    from .generators.run import GenerationResult
    from .model.final_state import Results
    from .model.plan import Plan
    from .model.profile import WorkspaceProfile
    from .model.task import Task
    from .model.taskset import TaskSet
    from .planner.verify import PlanCheck
    from .env.evaluate import EpisodeRecord
    from .sim.run.runner import RunRecord
    from .validators import ValidationReport

PathLike = str | Path


def load_task(path: PathLike) -> "Task":
    """Load a task file (YAML, or JSON by suffix) as a :class:`wbm_gen.model.Task`.

    Raises:
        LoadError: unreadable or not YAML/JSON. TaskError: not shaped like a task.
    """
    from .model.task import load_task as _load

    return _load(path)


def load_taskset(*paths: PathLike | Iterable[PathLike]) -> "TaskSet":
    """The tasks under ``paths`` (release roots with their twins paired, ``tierN`` folders, files, globs).

    Raises:
        UsageError: a path is missing, nothing is found, or two inputs are the same task.
    """
    from .model.taskset import load_taskset as _load

    return _load(*paths)


def _task(task: "Task | PathLike", profile: "WorkspaceProfile | None") -> "Task":
    """A :class:`Task` as given, or loaded from a path after the checks a verdict presupposes."""
    from .model.task import Task

    if isinstance(task, Task):
        from .validators.precheck import check_task

        return check_task(task, profile)
    if not isinstance(task, (str, Path)):
        from .model.errors import UsageError

        raise UsageError(f"expected a Task or a path, got {type(task).__name__}")
    from .validators.precheck import load_checked_task

    return load_checked_task(task, profile)


def validate(paths: PathLike | Iterable[PathLike], profile: "WorkspaceProfile | None" = None, *,
             tier: int | None = None, tier_profile: Any = None) -> "ValidationReport":
    """Validate task files, folders or globs, per file (``wbm-gen validate``); never raises for bad files.

    Returns:
        A :class:`wbm_gen.validators.ValidationReport` (``.valid``, ``.files``, ``.summary()``).
    """
    from .validators import validate as _validate

    return _validate([paths] if isinstance(paths, (str, Path)) else paths, profile, tier=tier,
                     tier_profile=tier_profile)


def graph(task: "Task | PathLike", profile: "WorkspaceProfile | None" = None) -> "networkx.DiGraph":
    """The assembly graph G = (V, E) of a task (``wbm-gen graph``): edge (u, v) means v rests on u."""
    from .model.graph import assembly_graph
    from .model.profile import load_profile
    from .model.task import Task

    return assembly_graph(task if isinstance(task, Task) else load_task(task), profile or load_profile())


def solve(task: "Task | PathLike", profile: "WorkspaceProfile | None" = None, *, press_model: str | None = None,
          count_orders: bool = False) -> "Plan":
    """Certify one task with the ABD solver (``wbm-gen solve``), after the checks a certificate presupposes.

    Args:
        task: A :class:`Task` or a task file.
        profile: Workspace profile (default: the shipped one).
        press_model: ``supported`` (default), ``center`` or ``none``.
        count_orders: Also count the feasible assembly orders.

    Returns:
        A :class:`wbm_gen.model.Plan`, ``certified`` or ``infeasible`` with its reason. For many
        tasks and plan files, see :func:`wbm_gen.planner.batch.solve_files`.

    Raises:
        TaskError: the task is off the plate, has duplicate names, fails its schema, or is too large.
        UsageError: unknown press model.
    """
    from .planner import DEFAULT_PRESS_MODEL
    from .planner.search import solve as _solve

    t = _task(task, profile)
    return _solve(t, profile, press_model or DEFAULT_PRESS_MODEL, count_orders=count_orders,
                  task_path=None if t.path is None else str(t.path))


def check_plan(task: "Task | PathLike", plan: "Plan | PathLike",
               profile: "WorkspaceProfile | None" = None) -> "PlanCheck":
    """Replay a plan against its task independently of the solver (``wbm-gen check-plan``).

    Returns:
        A :class:`wbm_gen.planner.PlanCheck` (``.valid``, ``.violations`` by step).
    """
    from .model.plan import Plan, load_plan
    from .model.task import Task
    from .planner.verify import check_plan as _check

    return _check(task if isinstance(task, Task) else load_task(task),
                  plan if isinstance(plan, Plan) else load_plan(plan), profile)


def generate(tier: int, n: int, seed: int, out_dir: PathLike | None = None, *, force: bool = False,
             workers: int | None = None, **options: Any) -> "GenerationResult":
    """Generate ``n`` validated, certified tasks of ``tier`` in the release layout (``wbm-gen generate``).

    Args:
        tier, n, seed: What to draw; task i comes from ``SeedSequence([seed, tier, i])``.
        out_dir: Output folder (default ``generated/tier<N>-seed<S>``).
        force: Overwrite existing files.
        workers: Processes (the files do not depend on it).
        **options: Further keywords of :func:`wbm_gen.generators.run.generate` (``start``,
            ``resume``, ``tier_profile``, ``profile_path``, ``options``, ``backend``, ``ray_address``,
            ``progress``).

    Returns:
        A :class:`wbm_gen.generators.run.GenerationResult` (``.tasks``, ``.manifest``, ``.summary()``).
    """
    from .generators.run import generate as _generate

    return _generate(tier, n, seed, out_dir, force=force, workers=workers, **options)


def score(ground_truth: PathLike, final_states: PathLike, profile: "WorkspaceProfile | None" = None) -> "Results":
    """Score final states against the ground truth with the paper's metrics (``wbm-gen score``).

    Returns:
        :class:`wbm_gen.model.final_state.Results`: per task, per tier and Overall.
    """
    from .model.profile import load_profile
    from .scoring.batch import score_paths

    return score_paths(ground_truth, final_states, profile or load_profile())


def run(tasks: "PathLike | Sequence[PathLike] | TaskSet", plans: PathLike | None = None, *,
        out_dir: PathLike | None = None, workers: int = 1, force: bool = False, render: bool = False,
        seed: int | None = None, progress: Callable[[int, int], None] | None = None) -> "list[RunRecord]":
    """Execute tasks in the bundled MuJoCo runner and score them (``wbm-gen run``).

    Args:
        tasks: Task paths (a release root runs each task once, from its ground truth) or a TaskSet.
        plans: A ``wbm-gen solve -o`` folder (default: solve each task on the fly).
        out_dir: Write ``<key>.final.yaml`` and ``<key>.run.json`` here (None: write nothing).
        workers: Processes. force: Overwrite existing outputs. render: Also a before|after PNG.
        seed: Jitter the pick layout (None: none). progress: Called with (done, total).

    Returns:
        One :class:`wbm_gen.sim.RunRecord` per task, in task order.
    """
    from .sim.run.runner import run_files

    paths = tasks if not isinstance(tasks, (str, Path)) else [tasks]
    return run_files(paths, plans, workers=workers, out_dir=out_dir, render=render, seed=seed, force=force,
                     progress=progress)


def evaluate(tasks: "PathLike | Sequence[PathLike] | TaskSet", policy: Any = "scripted", *,
             episodes_per_task: int = 1, obs_mode: str = "state", out_dir: PathLike | None = None, workers: int = 1,
             video: bool = False, seed: int | None = None, force: bool = False, max_steps: int | None = None,
             progress: Callable[[int, int], None] | None = None) -> "list[EpisodeRecord]":
    """Run a policy in the Gymnasium environment on every task and score each episode (``wbm-gen eval``).

    Args:
        tasks: Task paths (a release root: each task once, from its ground truth) or a TaskSet.
        policy: ``scripted`` | ``random`` | ``module:attr`` | an object with ``reset(spec)`` (the task spec, never
            the env's ``info``) and ``act(obs)``, or a callable ``obs -> action`` (objects given in code need
            ``workers=1``).
        episodes_per_task: Episodes per task. obs_mode: ``state`` | ``rgb``.
        out_dir: Write ``<key>.final.yaml``, ``<key>.run.json`` (and with ``video`` ``<key>.mp4``) here.
        workers: Processes. seed: Jitter the layouts and seed every draw. force: Overwrite existing outputs.
        max_steps: Step budget per episode (default: the tier's). progress: Called with (done, total).

    Returns:
        One :class:`wbm_gen.env.evaluate.EpisodeRecord` per episode, in task order.
    """
    from .env.evaluate import evaluate as _evaluate

    return _evaluate(tasks, policy, episodes_per_task=episodes_per_task, obs_mode=obs_mode, workers=workers,
                     out_dir=out_dir, video=video, seed=seed, force=force, max_steps=max_steps, progress=progress)


def make_demos(tasks: "PathLike | Sequence[PathLike] | TaskSet", out_dir: PathLike,
          producer: "str | Callable[..., Any]" = "scripted", **options: Any) -> "DemosResult":
    """Demonstration episodes of tasks, written as a LeRobot v3.0 dataset (``wbm-gen demos``; not named
    ``demos``, which is the :mod:`wbm_gen.demos` package).

    Args:
        tasks: Task paths or a TaskSet (ground-truth files: the producer needs the pick layout).
        out_dir: The dataset folder.
        producer: ``scripted`` (the env's scripted policy), ``synthetic`` (the plan flown without physics),
            or a picklable top-level ``episode_fn(task_ref, episode_seed, cameras, size, fps) -> Episode``.
        options: Keyword arguments of :func:`wbm_gen.demos.produce.make_dataset` (``episodes_per_task``,
            ``cameras``, ``size``, ``fps``, ``seed``, ``backend``, ``workers``, ``ray_address``, ``resume``,
            ``force``, ``holdout``, ``allow_overlap``, ``progress``).

    Returns:
        :class:`wbm_gen.demos.produce.DemosResult`.
    """
    from .demos.produce import PRODUCERS, make_dataset
    from .model.errors import UsageError

    if isinstance(producer, str):
        if producer not in PRODUCERS:
            raise UsageError(f"producer must be one of {', '.join(PRODUCERS)} or a function, not {producer!r}")
        producer = PRODUCERS[producer]
    paths = tasks if not isinstance(tasks, (str, Path)) else [tasks]
    return make_dataset(paths, out_dir, producer, **options)


def demos_info(root: PathLike) -> "DemosInfo":
    """A demonstration dataset's summary, every file checked against ``meta/info.json`` (``wbm-gen demos-info``)."""
    from .demos.info import demos_info as _info

    return _info(root)
