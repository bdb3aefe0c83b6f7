"""The one exception hierarchy of wbm-gen: every error a user can cause."""

from __future__ import annotations


class WbmError(Exception):
    """A user-caused failure, located in a file.

    Attributes:
        file: The file the error is about, or None.
        path: JSON path inside the file (e.g. ``$.blocks[3].pos``), or None.
        line: 1-based line in the file where known.
        hint: What to change to fix it.
    """

    def __init__(self, message: str, *, file: str | None = None, path: str | None = None,
                 line: int | None = None, hint: str | None = None):
        super().__init__(message)
        self.message = message
        self.file = file
        self.path = path
        self.line = line
        self.hint = hint

    def __str__(self) -> str:
        where = self.file or ""
        if self.line is not None and where:
            where += f":{self.line}"
        if self.path:
            where = f"{where} {self.path}" if where else self.path
        text = f"{where}: {self.message}" if where else self.message
        if self.hint:
            text += f" ({self.hint})"
        return text


class LoadError(WbmError):
    """A file cannot be read or parsed (missing, unreadable, not YAML, too big, aliases)."""


class TaskError(WbmError):
    """A document parses but is not a well-formed task."""


class ProfileError(WbmError):
    """A workspace or tier profile is malformed."""


class PlanError(WbmError):
    """A plan file is malformed."""


class FinalStateError(WbmError):
    """A final-state (or results) document is malformed; names the file and the field."""


class UsageError(WbmError):
    """The command line or API was called wrongly (exit code 2)."""


class OutputExistsError(WbmError):
    """An output file exists and overwriting was not allowed (use --force)."""


class SimError(WbmError):
    """The simulator cannot do what was asked (no OpenGL context for pictures, a scene it cannot build)."""
