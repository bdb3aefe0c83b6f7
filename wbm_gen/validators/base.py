"""What every validator shares: the finding constructor and brick locations."""

from __future__ import annotations

from ..model.findings import ERROR, WARNING, Finding
from ..model.task import INITIAL, TARGET, Task

__all__ = ["ERROR", "WARNING", "Finding", "error", "warning", "where", "INITIAL", "TARGET"]


def error(check: str, message: str, *, bricks=(), value=None, limit=None, location=None) -> Finding:
    """An error finding (``value``/``limit`` rounded to 9 digits so JSON stays readable)."""
    return Finding(check, ERROR, message, tuple(bricks), _r(value), _r(limit), location)


def warning(check: str, message: str, *, bricks=(), value=None, limit=None, location=None) -> Finding:
    return Finding(check, WARNING, message, tuple(bricks), _r(value), _r(limit), location)


def _r(v):
    return None if v is None else round(float(v), 9)


def where(task: Task, index: int, section: str = TARGET, key: str | None = None) -> str:
    """JSON path of a brick (or one of its keys) in the task file."""
    return task.location(index, section, key)


def mm(v: float) -> str:
    """A length in metres, rendered in millimetres."""
    return f"{v * 1000:.1f} mm"
