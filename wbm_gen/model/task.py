"""Brick and Task: the typed model of a WorkBenchMark task file."""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable

from .errors import TaskError
from .io import Document, child_path, dump_yaml, is_finite_number, load_yaml_file, load_yaml_text

#: Sections of a task document, in released key order.
TARGET = "blocks"
INITIAL = "initial_blocks"
BRICK_KEYS = ("name", "type", "color", "pos", "rotation")


@dataclass(frozen=True)
class Brick:
    """One brick of a task.

    Attributes:
        name: Unique label in its section, e.g. ``4x2_brick_1``.
        type: Catalog type, e.g. ``brick_4x2``.
        color: Catalog colour.
        pos: (x, y, z) metres: footprint centre in x, y; bottom face in z.
        rotation: (roll, pitch, yaw) degrees.
    """

    name: str
    type: str
    color: str
    pos: tuple[float, float, float]
    rotation: tuple[float, float, float] = (0, 0, 0)

    @property
    def yaw(self) -> float:
        return self.rotation[2]

    def to_dict(self) -> dict[str, Any]:
        """The released mapping (key order name, type, color, pos, rotation)."""
        return {"name": self.name, "type": self.type, "color": self.color,
                "pos": list(self.pos), "rotation": list(self.rotation)}

    def moved(self, dx: float = 0.0, dy: float = 0.0, dz: float = 0.0) -> "Brick":
        """A copy translated by (dx, dy, dz)."""
        x, y, z = self.pos
        return Brick(self.name, self.type, self.color, (x + dx, y + dy, z + dz), self.rotation)


@dataclass(frozen=True)
class Task:
    """A task: a target structure and optionally the initial pick-area layout.

    Attributes:
        blocks: Target bricks, in file order.
        initial_blocks: Initial pick-area bricks, or None for a solver-input file.
        path: Source file, if loaded from one.
        document: The parsed document it came from (lines, extra keys), if any.
    """

    blocks: tuple[Brick, ...]
    initial_blocks: tuple[Brick, ...] | None = None
    path: str | None = None
    document: Document | None = field(default=None, compare=False, repr=False)

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {TARGET: [b.to_dict() for b in self.blocks]}
        if self.initial_blocks is not None:
            out[INITIAL] = [b.to_dict() for b in self.initial_blocks]
        return out

    def dumps(self) -> str:
        """The task as YAML in the released style."""
        return dump_yaml(self.to_dict())

    def target_only(self) -> "Task":
        """The solver-input view: ``blocks`` only."""
        return Task(self.blocks, None, self.path)

    def location(self, index: int, section: str = TARGET, key: str | None = None) -> str:
        """JSON path of brick ``index`` of ``section`` (and of one of its keys)."""
        p = child_path(child_path("$", section), index)
        return child_path(p, key) if key else p

    def blocks_sha256(self) -> str:
        """sha256 of the canonical JSON of ``blocks`` (identifies the target a plan solves)."""
        canon = json.dumps([b.to_dict() for b in self.blocks], sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(canon.encode("utf-8")).hexdigest()


def _brick(raw: Any, where: str, source: str | None) -> Brick:
    if not isinstance(raw, dict):
        raise TaskError("a brick must be a mapping", file=source, path=where)
    for key in BRICK_KEYS:
        if key not in raw:
            raise TaskError(f"brick lacks '{key}'", file=source, path=where)
    for key in ("name", "type", "color"):
        if not isinstance(raw[key], str):
            raise TaskError(f"'{key}' must be a string", file=source, path=child_path(where, key))
    vecs = []
    for key in ("pos", "rotation"):
        v = raw[key]
        if not (isinstance(v, list) and len(v) == 3 and all(is_finite_number(c) for c in v)):
            raise TaskError(f"'{key}' must be a list of 3 finite numbers", file=source,
                            path=child_path(where, key))
        vecs.append(tuple(v))
    return Brick(raw["name"], raw["type"], raw["color"], vecs[0], vecs[1])


def task_from_document(doc: Document) -> Task:
    """Build a :class:`Task` from a parsed document.

    Checks only what the model needs to exist (mapping, brick keys, 3-number
    vectors); vocabularies and geometry are the validators' job.

    Raises:
        TaskError: the document is not shaped like a task.
    """
    data = doc.data
    if not isinstance(data, dict):
        raise TaskError("a task file must be a mapping with a 'blocks' list", file=doc.path, path="$")
    sections: dict[str, tuple[Brick, ...] | None] = {}
    for section in (TARGET, INITIAL):
        if section not in data:
            if section == TARGET:
                raise TaskError("missing 'blocks'", file=doc.path, path="$")
            sections[section] = None
            continue
        items = data[section]
        where = child_path("$", section)
        if not isinstance(items, list):
            raise TaskError(f"'{section}' must be a list of bricks", file=doc.path, path=where)
        sections[section] = tuple(_brick(b, child_path(where, i), doc.path) for i, b in enumerate(items))
    return Task(sections[TARGET] or (), sections[INITIAL], doc.path, doc)


def load_task(path: str | Path) -> Task:
    """Load a task file (YAML, or JSON by suffix).

    Args:
        path: A ``benchmark_tasks`` or ``ground_truth`` style file.

    Raises:
        LoadError: unreadable or not YAML/JSON.
        TaskError: not shaped like a task.
    """
    return task_from_document(load_yaml_file(path))


def loads_task(text: str, source: str = "<text>") -> Task:
    """Parse a task from YAML text (see :func:`load_task`)."""
    return task_from_document(load_yaml_text(text, source))


def make_task(blocks: Iterable[Brick], initial_blocks: Iterable[Brick] | None = None,
              path: str | None = None) -> Task:
    """Build a task from bricks (convenience for scripts and tests)."""
    return Task(tuple(blocks), None if initial_blocks is None else tuple(initial_blocks), path)
