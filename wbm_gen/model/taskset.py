"""Task sets: any paths (release roots, ``tierN`` folders, files, globs) -> tasks, with one tier and key rule.

Every per-task command (solve, run, score, stats, eval, demos) counts tasks, not files:

- **Discovery** (:func:`discover_files`): a file is taken as given; a folder is walked
  recursively for ``*.yaml`` / ``*.yml`` / ``*.json`` (hidden entries and wbm-gen's own
  artefacts, plans, manifests and run records, skipped; a task set also skips final states,
  ``*.final.yaml`` and ``final_states/``); a path with ``*``, ``?`` or ``[`` that does not
  exist literally is a glob (``**`` recurses).
- **Tier** (:func:`tier_from_path`): the N of the innermost ``tierN`` folder (also ``TierN``,
  ``tier_N``, ``tier-N``) in the file's absolute path, else None.
- **Key** (:func:`task_key`): ``tierN/<path under that folder without suffix>``
  (``tier1/task_001``), else the path under the folder the walk started from (or the
  file's stem for a single file). A ``.final`` before the suffix is dropped, so
  ``task_001.final.yaml`` (what ``wbm-gen run`` writes) keys like ``task_001.yaml``.
- **Twins** (:func:`load_taskset`): the release writes each task twice, a target-only
  file under ``benchmark_tasks/`` and the same target with its pick layout under
  ``ground_truth/``. Two files with one key, one under each, are one task. Any other two
  inputs with one key are a usage error naming both paths, because every output is named
  by the key and one of them would be lost.
"""

from __future__ import annotations

import glob
import os
import re
from dataclasses import dataclass
from pathlib import Path, PurePath
from typing import Iterable, Iterator, Sequence

from .errors import UsageError
from .io import TASK_SUFFIXES, os_reason, walk_task_files

#: Folder names that carry a tier number, e.g. ``tier3``, ``Tier3``, ``tier_3``.
TIER_DIR = re.compile(r"^tier[_-]?(\d+)$", re.IGNORECASE)
#: The release's two folders of one task: target only (solver input) and target + pick layout.
TARGET_DIR, GROUND_TRUTH_DIR = "benchmark_tasks", "ground_truth"
#: Suffix ``wbm-gen run`` gives final-state files (``task_001.final.yaml``); dropped from keys.
FINAL_SUFFIX = ".final"
#: Folder of final states in a results root (``wbm-gen score`` reads it); never tasks.
FINAL_STATES_DIR = "final_states"
_GLOB_CHARS = re.compile(r"[*?[]")
_KEY_TIER = re.compile(r"^tier(\d+)/")


def tier_from_path(path: str | PurePath | None) -> int | None:
    """The N of the innermost ``tierN`` folder of ``path`` (made absolute, symlinks not followed), or None.

    ``tier3``, ``Tier3``, ``tier_3`` and ``tier-3`` all give 3; the file name itself is not looked at.
    """
    if not path:
        return None
    _, n = _tier_part(_absolute(path))
    return n


def _absolute(path: str | PurePath) -> PurePath:
    # lexical (os.path.abspath), not resolve(): a symlinked file keeps the folders it is listed in
    return PurePath(os.path.abspath(path))


def _tier_part(path: PurePath) -> tuple[int, int | None]:
    """(index of the innermost tier folder in ``path.parts``, its N), or (-1, None)."""
    parts = path.parts[:-1]
    for i in range(len(parts) - 1, -1, -1):
        m = TIER_DIR.match(parts[i])
        if m:
            return i, int(m.group(1))
    return -1, None


def _strip_suffix(name: str) -> str:
    for suffix in TASK_SUFFIXES:
        if name.lower().endswith(suffix):
            return name[: -len(suffix)]
    return name


def _stem(name: str) -> str:
    name = _strip_suffix(name)
    return name[: -len(FINAL_SUFFIX)] if name.endswith(FINAL_SUFFIX) else name


def task_key(path: str | PurePath, root: str | PurePath | None = None) -> str:
    """The task key of a file: ``tierN/<rest>`` under its innermost tier folder, else its path under
    ``root`` (the folder a walk started from) without suffix, else its stem.

    Examples:
        ``ground_truth/tier1/task_001.yaml`` -> ``tier1/task_001``;
        ``out/Tier_2/task_007.final.yaml`` -> ``tier2/task_007``;
        ``mine/a.yaml`` with root ``mine`` -> ``a``.
    """
    p = _absolute(path)
    i, n = _tier_part(p)
    if n is not None:
        rest = list(p.parts[i + 1:])
        rest[-1] = _stem(rest[-1])
        return "/".join([f"tier{n}", *rest])
    if root is not None:
        r = _absolute(root)
        try:
            rel = p.relative_to(r)
        except ValueError:
            rel = PurePath(p.name)
        parts = list(rel.parts) or [p.name]
        parts[-1] = _stem(parts[-1])
        return "/".join(parts)
    return _stem(p.name)


def key_tier(key: str) -> int | None:
    """The tier of a task key (``tier3/task_001`` -> 3; an untiered key -> None)."""
    m = _KEY_TIER.match(key)
    return int(m.group(1)) if m else None


def role_of(path: str | PurePath) -> str | None:
    """``"target"`` for a file under a ``benchmark_tasks`` folder, ``"ground_truth"`` under a
    ``ground_truth`` folder (the innermost wins), else None (the file's content decides)."""
    for part in reversed(_absolute(path).parts[:-1]):
        if part == TARGET_DIR:
            return "target"
        if part == GROUND_TRUTH_DIR:
            return "ground_truth"
    return None


def path_exists(raw: str | Path) -> bool:
    """Whether a path (or a dangling symlink) exists; a path the system cannot even look up
    (a name longer than the file system allows) is a UsageError naming it."""
    p = Path(raw)
    try:
        return p.exists() or p.is_symlink()
    except OSError as exc:
        reason, hint = os_reason(exc)
        raise UsageError(f"{raw}: {reason}", hint=hint) from None


def require_paths(paths: Iterable[str | Path]) -> list[Path]:
    """The given paths, or a UsageError naming the first that does not exist."""
    out = []
    for raw in paths:
        if not path_exists(raw):
            raise UsageError(f"{raw}: no such file or folder")
        out.append(Path(raw))
    return out


def _expand(raw: str | Path) -> list[Path]:
    """One PATH argument -> existing paths (a glob when it does not exist literally)."""
    p = Path(raw)
    if path_exists(p):
        return [p]
    if _GLOB_CHARS.search(str(raw)):
        hits = sorted(Path(h) for h in glob.glob(str(raw), recursive=True))
        if not hits:
            raise UsageError(f"{raw}: no file or folder matches this pattern")
        return hits
    raise UsageError(f"{raw}: no such file or folder")


def discover_files(paths: Iterable[str | Path], *, keep_missing: bool = False,
                   tasks_only: bool = False) -> list[tuple[Path, Path | None]]:
    """Task files under ``paths``, in argument order (each folder's files sorted), each once.

    Args:
        paths: Files, folders or glob patterns.
        keep_missing: Keep a path that does not exist (as a file), so a per-file report can
            say so (``validate``), instead of raising.
        tasks_only: Inside folders, skip final states (``*.final.yaml``, ``final_states/``), as
            a task set does; a file given by name is always taken.

    Returns:
        ``[(file, root)]``: ``root`` is the folder a walk started from, None for a file given as is.

    Raises:
        UsageError: a path does not exist (unless ``keep_missing``) or a pattern matches nothing.
    """
    out: list[tuple[Path, Path | None]] = []
    seen: set[PurePath] = set()

    def add(f: Path, root: Path | None) -> None:
        key = _absolute(f)
        if key not in seen:
            seen.add(key)
            out.append((f, root))

    for raw in paths:
        try:
            found = _expand(raw)
        except UsageError:
            if not keep_missing:
                raise
            add(Path(raw), None)
            continue
        for p in found:
            if p.is_dir():
                for f in walk_task_files(p):
                    if not (tasks_only and _is_final_state(f, p)):
                        add(f, p)
            else:
                add(p, None)
    return out


def _is_final_state(path: Path, root: Path) -> bool:
    """A final state (``wbm-gen run``'s ``*.final.yaml``, or a file under a ``final_states``
    folder) found while walking ``root``: scoring input kept beside tasks, not a task."""
    rel = path.relative_to(root).parts
    return FINAL_STATES_DIR in rel[:-1] or _strip_suffix(path.name).endswith(FINAL_SUFFIX)


@dataclass(frozen=True)
class TaskRef:
    """One task of a set: its key and the file(s) that hold it.

    Attributes:
        key: ``tierN/task_NNN`` (see :func:`task_key`); outputs are named by it.
        tier: Tier number, or None.
        target: The target-only file (``benchmark_tasks/``), if any.
        ground_truth: The file with the pick layout (``ground_truth/``, or a file of unknown
            role, whose content decides), if any.
    """

    key: str
    tier: int | None
    target: Path | None = None
    ground_truth: Path | None = None

    @property
    def path(self) -> Path:
        """The file to read the task from: the ground truth when there is one, else the target."""
        return self.ground_truth if self.ground_truth is not None else self.target  # type: ignore[return-value]

    @property
    def solver_input(self) -> Path:
        """The file the solver reads: the target-only file when there is one (that is what it
        is for), else the ground truth (same ``blocks``)."""
        return self.target if self.target is not None else self.ground_truth  # type: ignore[return-value]

    @property
    def target_only(self) -> bool:
        """True when the task is known only from a ``benchmark_tasks`` file (it has no pick layout)."""
        return self.ground_truth is None

    @property
    def files(self) -> tuple[Path, ...]:
        return tuple(p for p in (self.target, self.ground_truth) if p is not None)


@dataclass(frozen=True)
class TaskSet(Sequence[TaskRef]):
    """Tasks in a stable order (as they first appear in the arguments), each once.

    Attributes:
        tasks: The tasks.
        sources: The PATH arguments they came from.
    """

    tasks: tuple[TaskRef, ...]
    sources: tuple[str, ...] = ()

    def __len__(self) -> int:
        return len(self.tasks)

    def __getitem__(self, i):  # type: ignore[override]
        return self.tasks[i]

    def __iter__(self) -> Iterator[TaskRef]:
        return iter(self.tasks)

    def by_key(self) -> dict[str, TaskRef]:
        return {t.key: t for t in self.tasks}

    def tiers(self) -> list[int | None]:
        """The tiers present, ascending, None (untiered) last."""
        return sorted({t.tier for t in self.tasks}, key=_tier_order)

    def filter(self, tiers: Iterable[int] | None = None) -> "TaskSet":
        """The tasks of the given tiers (all when None)."""
        if tiers is None:
            return self
        want = set(tiers)
        return TaskSet(tuple(t for t in self.tasks if t.tier in want), self.sources)


def refuse_target_only(tasks: Iterable[TaskRef], what: str = "run") -> None:
    """Refuse tasks known only from a target-only file: a command that needs the pick layout cannot ``what`` them.

    Raises:
        UsageError: naming up to three such files and how many more.
    """
    bare = [t for t in tasks if t.target_only]
    if bare:
        shown = ", ".join(str(t.target) for t in bare[:3]) + (f" and {len(bare) - 3} more" if len(bare) > 3 else "")
        raise UsageError(f"{shown}: target-only task file{'s' if len(bare) > 1 else ''} (benchmark_tasks, no pick "
                         f"layout) cannot be {what}; pass the ground_truth files or the release root that holds both")


def _tier_order(tier: int | None) -> tuple[int, int]:
    return (1, 0) if tier is None else (0, tier)


def keyed_files(paths: Iterable[str | Path], what: str = "file") -> dict[str, Path]:
    """Files under ``paths`` by task key, for sets that are not tasks (final states, plans).

    Raises:
        UsageError: a path is missing, or two files map to one key (naming both).
    """
    out: dict[str, Path] = {}
    for f, root in discover_files(paths):
        k = task_key(f, root)
        if k in out:
            raise UsageError(f"{out[k]} and {f} are both the {what} of task {k}; keep one of them "
                             "(or pass them in separate runs)")
        out[k] = f
    return out


def load_taskset(*paths: str | Path | Iterable[str | Path]) -> TaskSet:
    """The tasks under ``paths``: release roots (twins paired), ``tierN`` folders, files, globs.

    Files are not read: a file's role comes from its folder (``benchmark_tasks`` / ``ground_truth``);
    a file under neither is taken as a ground truth (its content decides what a command can do with it).

    Args:
        paths: Any mix of files, folders and glob patterns (or one iterable of them).

    Returns:
        A :class:`TaskSet` in the order the tasks first appear (arguments in order, each
        folder's files sorted, so a release root comes tier by tier).

    Raises:
        UsageError: a path is missing, a pattern matches nothing, no task is found, or two inputs
            map to one task key and are not a ``benchmark_tasks`` / ``ground_truth`` pair.
    """
    flat: list[str | Path] = []
    for p in paths:
        if isinstance(p, (str, Path)):
            flat.append(p)
        else:
            flat.extend(p)
    if not flat:
        raise UsageError("no task paths given")
    slots: dict[str, dict[str, Path]] = {}
    for f, root in discover_files(flat, tasks_only=True):
        k = task_key(f, root)
        role = role_of(f) or "ground_truth"
        have = slots.setdefault(k, {})
        if role in have:
            raise UsageError(f"{have[role]} and {f} are the same task {k}; outputs are named by the task, so one "
                             "would be lost: pass only one of them (or run them into separate folders)")
        have[role] = f
    if not slots:
        raise UsageError(f"no task files (*.yaml, *.yml, *.json) under {', '.join(map(str, flat))}")
    # first-appearance order: the arguments' order, each folder's files sorted (a release root: tier by tier)
    tasks = [TaskRef(k, key_tier(k), s.get("target"), s.get("ground_truth")) for k, s in slots.items()]
    return TaskSet(tuple(tasks), tuple(map(str, flat)))
