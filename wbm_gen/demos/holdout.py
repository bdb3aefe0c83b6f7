"""Held-out discipline: no training task may have the target of a task in an evaluation set.

Two tasks overlap when their canonical target blocks hash alike (:meth:`wbm_gen.model.task.Task.blocks_sha256`:
the same bricks, names, colours and poses), whatever their pick layouts or file names. Tier 1 has only 64
possible target files, so a generated tier-1 set meets the release's often.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Sequence

from ..model.dataset import default_dataset
from ..model.errors import UsageError
from ..model.task import load_task
from ..model.taskset import TaskRef, TaskSet, load_taskset


@dataclass(frozen=True)
class Overlap:
    """A training task whose target is a held-out task's.

    Attributes:
        task: The training task's key.
        path: Its file.
        holdout: The held-out task's file.
        sha256: The shared canonical target hash.
    """

    task: str
    path: str
    holdout: str
    sha256: str

    def __str__(self) -> str:
        return f"{self.path} has the target of held-out {self.holdout} (blocks sha256 {self.sha256[:12]})"


def target_sha256(ref: TaskRef) -> str:
    """The canonical target hash of a task (its target-only file when it has one: the same ``blocks``)."""
    return load_task(ref.solver_input).blocks_sha256()


def default_holdout() -> list[Path]:
    """The evaluation set held out unless told otherwise: the release (``WBM_DATASET`` or the default
    dataset) when it exists, else none."""
    root = default_dataset()
    return [root] if root.is_dir() else []


def holdout_hashes(holdout_sets: Sequence[str | Path] | TaskSet) -> dict[str, str]:
    """Canonical target hash -> the first held-out task file with it, over every task of ``holdout_sets``.

    Raises:
        UsageError: a held-out path is missing or holds no task (see :func:`load_taskset`).
        LoadError, TaskError: a held-out file cannot be read as a task.
    """
    refs = holdout_sets if isinstance(holdout_sets, TaskSet) else load_taskset(holdout_sets)
    out: dict[str, str] = {}
    for ref in refs:
        out.setdefault(target_sha256(ref), str(ref.solver_input))
    return out


def overlaps(tasks: Iterable[TaskRef], holdout_sets: Sequence[str | Path] | TaskSet) -> list[Overlap]:
    """The tasks of ``tasks`` whose target is that of a task of ``holdout_sets``, in task order.

    Raises:
        UsageError, LoadError, TaskError: as :func:`holdout_hashes`, or for a task of ``tasks``.
    """
    if not isinstance(holdout_sets, TaskSet) and not holdout_sets:
        return []
    held = holdout_hashes(holdout_sets)
    out = []
    for ref in tasks:
        sha = target_sha256(ref)
        if sha in held:
            out.append(Overlap(ref.key, str(ref.path), held[sha], sha))
    return out


def refuse_overlaps(found: Sequence[Overlap], show: int = 10) -> None:
    """Raise the one refusal message of a task set that overlaps its held-out sets (nothing when empty).

    Raises:
        UsageError: listing up to ``show`` overlaps and how many more, with what to do.
    """
    if not found:
        return
    lines = "; ".join(str(o) for o in found[:show]) + (f"; and {len(found) - show} more" if len(found) > show else "")
    raise UsageError(f"{len(found)} task{'s' if len(found) > 1 else ''} overlap the held-out evaluation set: {lines}",
                     hint="drop them, generate other tasks (another --seed), or pass --allow-overlap")
