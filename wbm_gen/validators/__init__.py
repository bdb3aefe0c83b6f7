"""Validators: pure functions ``(task, profile, limits) -> findings``, and the pipeline that runs them.

Run order: ``schema`` on the parsed document (a file that fails it gets no
other check, since the geometry would be meaningless), then ``bounds``,
``scene_goal``, ``pick_clearance``, ``connectivity``, ``overlap``,
``support``, ``gripper_access`` and, when the tier is known, ``tier``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable

from ..model.errors import WbmError
from ..model.findings import CHECKS, ERROR, WARNING, FileReport, Finding
from ..model.geometry import GridLayout
from ..model.io import Document, load_yaml_file
from ..model.profile import Limits, TierProfile, WorkspaceProfile, load_profile, load_tier_profile
from ..model.task import Task, task_from_document
from ..model.taskset import discover_files, tier_from_path
from .base import error, warning
from .bounds import check_bounds
from .connectivity import check_connectivity
from .gripper_access import check_gripper_access
from .overlap import check_overlap, overlapping_pairs
from .pick_clearance import check_pick_clearance
from .scene_goal import check_scene_goal
from .schema import check_schema
from .support import check_support
from .precheck import PRECHECKS, check_task, load_checked_task, precheck
from .tier import check_tier

__all__ = ["CHECKS", "ValidationReport", "check_bounds", "check_connectivity", "check_gripper_access",
           "check_overlap", "check_pick_clearance", "check_scene_goal", "check_schema", "check_support",
           "check_tier", "expand_paths", "check_task", "load_checked_task", "PRECHECKS", "precheck", "overlapping_pairs", "tier_from_path", "validate", "validate_document",
           "validate_file", "validate_task"]

def validate_task(task: Task, profile: WorkspaceProfile | None = None, limits: Limits | None = None, *,
                  tier: int | None = None, tier_profile: TierProfile | None = None) -> list[Finding]:
    """Run every geometric check on a well-formed task.

    Args:
        task: The task (``initial_blocks`` optional).
        profile: Workspace profile; default the shipped one.
        limits: Validator limits; default ``profile.limits``.
        tier: Tier to check the tier rules of; default from a ``tierN`` folder in ``task.path``.
        tier_profile: Tier rules; default ``released``.

    Returns:
        Findings in check order (no ``line``; see :func:`validate_document`).
    """
    profile = profile or load_profile()
    limits = limits or profile.limits
    layout = GridLayout.of(task.blocks, profile)
    out: list[Finding] = []
    out += check_bounds(task, profile, limits)
    out += check_scene_goal(task, profile, limits)
    out += check_pick_clearance(task, profile, limits)
    out += check_connectivity(task, profile, limits, layout=layout)
    out += check_overlap(task, profile, limits)
    out += check_support(task, profile, limits, layout=layout)
    out += check_gripper_access(task, profile, limits, layout=layout)
    tier = tier if tier is not None else tier_from_path(task.path)
    if tier is not None:
        tp = tier_profile or _released_tiers()
        rules = tp.tiers.get(tier)
        if rules is None:
            out.append(warning("tier", f"tier {tier} is not defined in the {tp.name} tier profile "
                                       f"(it defines {', '.join(map(str, sorted(tp.tiers)))}); tier rules not checked",
                               location="$"))
        else:
            out += check_tier(task, profile, limits, rules=rules, profile_name=tp.name, layout=layout)
    return out


def validate_document(doc: Document, profile: WorkspaceProfile | None = None, limits: Limits | None = None, *,
                      tier: int | None = None, tier_profile: TierProfile | None = None) -> FileReport:
    """Validate a parsed document: schema first, then (if it passes) every geometric check.

    Each finding gets the YAML line of its location.
    """
    profile = profile or load_profile()
    findings = check_schema(doc, profile)
    if not any(f.severity == ERROR for f in findings):
        try:
            task = task_from_document(doc)
        except WbmError as exc:  # the schema should have caught it; report rather than crash
            findings.append(error("schema", exc.message, location=exc.path))
        else:
            findings += validate_task(task, profile, limits, tier=tier, tier_profile=tier_profile)
    return FileReport(doc.path, [f.with_line(doc.line_of(f.location)) for f in findings])


def validate_file(path: str | Path, profile: WorkspaceProfile | None = None, limits: Limits | None = None, *,
                  tier: int | None = None, tier_profile: TierProfile | None = None) -> FileReport:
    """Load and validate one file; an unreadable or unparsable file is a ``schema`` error, never an exception."""
    try:
        doc = load_yaml_file(path)
    except WbmError as exc:
        msg = exc.message + (f" ({exc.hint})" if exc.hint else "")
        return FileReport(str(path), [Finding("schema", ERROR, msg, location=exc.path or "$", line=exc.line)])
    return validate_document(doc, profile, limits, tier=tier, tier_profile=tier_profile)


def expand_paths(paths: Iterable[str | Path]) -> list[Path]:
    """Files, folders and globs -> task files, by the task-set discovery rule
    (:func:`wbm_gen.model.taskset.discover_files`); per file, so a release root gives both
    its ``benchmark_tasks`` and ``ground_truth`` files. A path that does not exist is kept,
    so that validating it reports it."""
    return [f for f, _ in discover_files(paths, keep_missing=True)]


_RELEASED: list[TierProfile] = []


def _released_tiers() -> TierProfile:
    """The shipped ``released`` tier profile, parsed once per process (validate_task runs per file)."""
    if not _RELEASED:
        _RELEASED.append(load_tier_profile("released"))
    return _RELEASED[0]


@dataclass
class ValidationReport:
    """Reports of many files, with a summary."""

    files: list[FileReport] = field(default_factory=list)

    @property
    def n_errors(self) -> int:
        return sum(len(f.errors) for f in self.files)

    @property
    def valid(self) -> bool:
        return self.n_errors == 0

    def summary(self) -> dict:
        by_check: dict[str, dict[str, int]] = {}
        for fr in self.files:
            for f in fr.findings:
                c = by_check.setdefault(f.check, {ERROR: 0, WARNING: 0})
                c[f.severity] += 1
        return {"files": len(self.files), "valid_files": sum(1 for f in self.files if f.valid),
                "invalid_files": sum(1 for f in self.files if not f.valid), "errors": self.n_errors,
                "warnings": sum(1 for fr in self.files for f in fr.findings if f.severity == WARNING),
                "by_check": {k: by_check[k] for k in CHECKS if k in by_check}}

    def to_dict(self) -> dict:
        return {"files": [f.to_dict() for f in self.files], "summary": self.summary()}


def validate(paths: Iterable[str | Path], profile: WorkspaceProfile | None = None, limits: Limits | None = None, *,
             tier: int | None = None, tier_profile: TierProfile | str | None = None) -> ValidationReport:
    """Validate files and folders (a release root covers ``benchmark_tasks`` and ``ground_truth``).

    Args:
        paths: Files or folders.
        profile: Workspace profile; default the shipped one.
        limits: Validator limits; default ``profile.limits``.
        tier: Force this tier for every file (default: from ``tierN`` folders).
        tier_profile: A :class:`TierProfile`, or a name/path for :func:`load_tier_profile`.

    Returns:
        A :class:`ValidationReport`; never raises for bad files.
    """
    profile = profile or load_profile()
    if tier_profile is None or str(tier_profile) == "released":
        tier_profile = _released_tiers()
    elif isinstance(tier_profile, (str, Path)):
        tier_profile = load_tier_profile(tier_profile)
    return ValidationReport([validate_file(p, profile, limits, tier=tier, tier_profile=tier_profile)
                             for p in expand_paths(paths)])
