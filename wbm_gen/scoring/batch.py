"""Scoring a set: pair ground-truth and final-state files, score each task, summarise per tier.

Pairing is by task key (:mod:`wbm_gen.model.taskset`): ``tierN/task_NNN``, from the innermost
``tierN`` folder, so ``ground_truth/tier1/task_001.yaml`` pairs with
``final_states/tier1/task_001.yaml`` (or ``.yml`` / ``.json``, or ``task_001.final.yaml`` as
``wbm-gen run -o DIR`` writes them). The ground-truth side is a task set (a release root's
twins are one task, read from its ``ground_truth`` file); a final-states folder that holds
``final_states/`` is read from there. Two files that are the same task on either side are a
usage error naming both. A task without a final state is scored as a failure (success 0,
accuracy 0, violation rate 1) and listed; a malformed file, or a ground truth that fails the
checks a score presupposes (:func:`wbm_gen.validators.load_checked_task`), is one error on its
task (scored like a missing one) and the rest of the set is still scored.
"""

from __future__ import annotations

from pathlib import Path
from statistics import fmean
from typing import Iterable, Sequence

from .. import __version__
from ..model.errors import UsageError, WbmError
from ..model.final_state import (ERROR, MISSING, SCORED, SUMMARY_METRICS, MetricSummary, Results, TaskScore,
                                 load_final_state)
from ..model.profile import WorkspaceProfile
from ..model.taskset import key_tier, keyed_files, load_taskset, require_paths, task_key
from ..validators.precheck import load_checked_task
from .metrics import score_task
from .tolerances import ScoringTolerances, load_tolerances

#: Tier number of a task key (``tier3/task_001`` -> 3), else None: the task-set rule.
tier_of = key_tier


def pair_paths(ground_truth: str | Path, final_states: str | Path) -> tuple[list[tuple[str, Path, Path | None]], list[Path]]:
    """Pair ground-truth files with final-state files.

    Returns:
        ``[(task key, ground-truth file, final-state file or None)]`` in task order, and the
        final-state files with no ground truth.

    Raises:
        UsageError: a path does not exist, a folder is paired with a file, or two files on one
            side are the same task.
    """
    gt, fs = Path(ground_truth), Path(final_states)
    require_paths([gt, fs])
    # "not a folder" rather than "a file": a FIFO or device is then refused by the reader, by name
    if not gt.is_dir():
        if fs.is_dir():
            raise UsageError(f"{fs}: a single ground-truth file needs a single final-state file")
        return [(task_key(gt), gt, fs)], []
    if not fs.is_dir():
        raise UsageError(f"{gt} is a folder: pass a final-states folder too (or a single ground-truth file)")
    tasks = load_taskset(gt)
    fss = keyed_files([fs / "final_states" if (fs / "final_states").is_dir() else fs], "final state")
    pairs = [(t.key, t.path, fss.get(t.key)) for t in tasks]
    keys = {t.key for t in tasks}
    unpaired = [p for k, p in sorted(fss.items()) if k not in keys]
    return pairs, unpaired


def _failed(key: str, gt: Path, fs: Path | None, status: str, error: str | None = None) -> TaskScore:
    why = "no final state" if status == MISSING else f"error: {error}"
    # counted as a failure in every metric; a missing state cannot lower the violation rate
    return TaskScore(task=key, tier=tier_of(key), status=status, success=False, accuracy=0.0,
                     stability_violation_rate=1.0, failures=(why,), ground_truth=str(gt),
                     final_state=None if fs is None else str(fs), error=error)


def score_pair(key: str, gt: Path, fs: Path | None, profile: WorkspaceProfile,
               tolerances: ScoringTolerances) -> TaskScore:
    """Score one paired task; a missing or malformed file yields a failed row, never an exception."""
    if fs is None:
        return _failed(key, gt, None, MISSING)
    try:
        truth = load_checked_task(gt, profile)
    except WbmError as exc:
        return _failed(key, gt, fs, ERROR, str(exc))
    try:
        final = load_final_state(fs)
        return score_task(truth, final, profile, tolerances, task=key, tier=tier_of(key))
    except WbmError as exc:
        return _failed(key, gt, fs, ERROR, str(exc))


def _mean(values: Iterable[float | None]) -> float | None:
    vals = [float(v) for v in values if v is not None]
    return fmean(vals) if vals else None


def _task_metrics(t: TaskScore) -> dict[str, float | None]:
    p = t.perception
    return {"success": 1.0 if t.success else 0.0, "accuracy": t.accuracy, "planning_s": t.planning_s,
            "wall_s": t.wall_s, "stability_violation_rate": t.stability_violation_rate,
            "perception_recall": None if p is None else p.recall,
            "perception_position_error_m": None if p is None else p.position_error_m,
            "perception_yaw_error_deg": None if p is None else p.yaw_error_deg}


def summarise(tasks: Sequence[TaskScore]) -> tuple[tuple[MetricSummary, ...], MetricSummary]:
    """Per-tier means over tasks, and Overall = unweighted mean of the tier means."""
    groups: dict[int | None, list[TaskScore]] = {}
    for t in tasks:
        groups.setdefault(t.tier, []).append(t)
    tiers = []
    for tier in sorted(groups, key=lambda k: (k is None, k or 0)):
        ts = groups[tier]
        rows = [_task_metrics(t) for t in ts]
        tiers.append(MetricSummary(
            label=f"Tier {tier}" if tier is not None else "untiered", tier=tier, tasks=len(ts),
            scored=sum(t.status == SCORED for t in ts), missing=sum(t.status == MISSING for t in ts),
            errors=sum(t.status == ERROR for t in ts),
            metrics={m: _mean(r[m] for r in rows) for m in SUMMARY_METRICS}))
    overall = MetricSummary(
        label="Overall", tier=None, tasks=len(tasks), scored=sum(s.scored for s in tiers),
        missing=sum(s.missing for s in tiers), errors=sum(s.errors for s in tiers),
        metrics={m: _mean(s.metrics[m] for s in tiers) for m in SUMMARY_METRICS})
    return tuple(tiers), overall


def results_of(tasks: Sequence[TaskScore], profile: WorkspaceProfile, tolerances: ScoringTolerances, *,
               ground_truth: str | None = None, final_states: str | None = None,
               unpaired: Sequence[str] = ()) -> Results:
    """Wrap task scores (from :func:`score_task` calls, e.g. a runner's) into :class:`Results`."""
    tasks = tuple(sorted(tasks, key=lambda t: t.task))
    tiers, overall = summarise(tasks)
    return Results(tasks=tasks, tiers=tiers, overall=overall, tolerances=tolerances.to_dict(), profile=profile.name,
                   ground_truth=ground_truth, final_states=final_states, unpaired=tuple(unpaired),
                   version=__version__)


def score_paths(ground_truth: str | Path, final_states: str | Path, profile: WorkspaceProfile,
                tolerances: ScoringTolerances | None = None) -> Results:
    """Score a final-state file or folder against a ground-truth file, folder or release root.

    Raises:
        UsageError: a path is missing, or the two paths cannot be paired (see :func:`pair_paths`).
    """
    tol = tolerances or load_tolerances()
    pairs, unpaired = pair_paths(ground_truth, final_states)
    tasks = [score_pair(k, g, f, profile, tol) for k, g, f in pairs]
    return results_of(tasks, profile, tol, ground_truth=str(ground_truth), final_states=str(final_states),
                      unpaired=[str(p) for p in unpaired])
