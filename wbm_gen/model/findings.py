"""Findings and reports: validator output as plain data."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

ERROR = "error"
WARNING = "warning"

#: The public check names, in the order they run.
CHECKS = ("schema", "bounds", "scene_goal", "pick_clearance", "connectivity", "overlap", "support",
          "gripper_access", "tier")


@dataclass(frozen=True)
class Finding:
    """One thing a validator found.

    Attributes:
        check: Stable check name (one of :data:`CHECKS`).
        severity: ``error`` or ``warning``.
        message: What is wrong and what the limit is.
        bricks: Names of the bricks involved.
        value: The measured number, where numeric.
        limit: The limit it was compared with, where numeric.
        location: JSON path inside the file, e.g. ``$.blocks[3].pos``.
        line: 1-based YAML line, where known.
    """

    check: str
    severity: str
    message: str
    bricks: tuple[str, ...] = ()
    value: float | None = None
    limit: float | None = None
    location: str | None = None
    line: int | None = None

    def with_line(self, line: int | None) -> "Finding":
        return replace(self, line=line)

    def to_dict(self) -> dict[str, Any]:
        return {"check": self.check, "severity": self.severity, "message": self.message,
                "bricks": list(self.bricks), "value": self.value, "limit": self.limit,
                "location": self.location, "line": self.line}


@dataclass
class FileReport:
    """All findings for one file."""

    path: str
    findings: list[Finding] = field(default_factory=list)

    @property
    def errors(self) -> list[Finding]:
        return [f for f in self.findings if f.severity == ERROR]

    @property
    def valid(self) -> bool:
        return not self.errors

    def to_dict(self) -> dict[str, Any]:
        return {"path": self.path, "valid": self.valid, "findings": [f.to_dict() for f in self.findings]}
