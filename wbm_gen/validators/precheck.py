"""Loading a task for the solver, runner and scorer: refuse input that would make their verdict meaningless."""

from __future__ import annotations

from pathlib import Path

from ..model.errors import TaskError
from ..model.findings import ERROR, Finding
from ..model.io import load_yaml_file
from ..model.profile import WorkspaceProfile, load_profile
from ..model.task import INITIAL, TARGET, Task, task_from_document
from .base import error
from .bounds import check_bounds
from .scene_goal import duplicate_names
from .schema import check_schema

#: What a certificate or a score presupposes: a well-formed file (schema: an empty target is
#: a schema error), every target brick on the plate and the lattice (bounds), and names that
#: identify one brick each (plans and scores refer to bricks by name). The other checks
#: (support, overlap, access, ...) are what the solver and scorer themselves judge.
PRECHECKS = ("schema", "bounds", "scene_goal: unique names")


def precheck(task: Task, profile: WorkspaceProfile) -> list[Finding]:
    """The errors of :data:`PRECHECKS` on a built task: an empty target (the schema's rule, for
    tasks made in code), bounds and duplicate names."""
    if not task.blocks:
        return [error("schema", "the target is empty: nothing to build or score", location="$.blocks")]
    out = [f for f in check_bounds(task, profile, profile.limits) if f.severity == ERROR]
    out += duplicate_names(task, TARGET)
    if task.initial_blocks is not None:
        out += duplicate_names(task, INITIAL)
    return out


def load_checked_task(path: str | Path, profile: WorkspaceProfile | None = None) -> Task:
    """Load a task file and refuse it if a :data:`PRECHECKS` check fails.

    Args:
        path: A task file.
        profile: Workspace profile (plate, lattice); default the shipped one.

    Returns:
        The task.

    Raises:
        LoadError: the file cannot be read or parsed.
        TaskError: the first failing check, located (file, line, JSON path), with how many more there are.
    """
    prof = profile or load_profile()
    doc = load_yaml_file(path)
    errors = [f for f in check_schema(doc, prof) if f.severity == ERROR]
    task = None
    if not errors:
        task = task_from_document(doc)
        errors = precheck(task, prof)
    _refuse(errors, str(path), doc.line_of)
    assert task is not None
    return task


def check_task(task: Task, profile: WorkspaceProfile | None = None) -> Task:
    """Refuse a task built in code if a :data:`PRECHECKS` check fails (what :func:`load_checked_task`
    does for a file).

    Raises:
        TaskError: the first failing check, located, with how many more there are.
    """
    doc = task.document
    _refuse(precheck(task, profile or load_profile()), task.path, doc.line_of if doc is not None else lambda _: None)
    return task


def _refuse(errors: list[Finding], path: str | None, line_of) -> None:
    if not errors:
        return
    first = errors[0]
    more = f" (+{len(errors) - 1} more; run 'wbm-gen validate {path}')" if len(errors) > 1 and path else ""
    raise TaskError(f"{first.check}: {first.message}{more}", file=path, path=first.location,
                    line=line_of(first.location), hint="fix the task; a verdict on it would mean nothing")
