"""YAML and JSON load/dump in the released style, with line numbers and safe limits.

Loading returns a :class:`Document`: the plain data plus a map from JSON path
(``$.blocks[3].pos``) to 1-based YAML line, so every finding can point at a line.
Dumping uses PyYAML's ``safe_dump(sort_keys=False)``, the writer of the release:
loading then dumping a released file reproduces it byte for byte.
"""

from __future__ import annotations

import json
import math
import os
import re
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from .errors import LoadError, OutputExistsError

#: Task files are a few kB; anything this large is not a task and is refused unread.
MAX_FILE_BYTES = 5 * 1024 * 1024
#: A document deeper or larger than this is refused (no released file has more than ~500 nodes).
MAX_NODES = 200_000
MAX_DEPTH = 64

try:  # the C parser is ~10x faster; construction stays in Python either way
    _BaseLoader = yaml.CSafeLoader
except AttributeError:  # pragma: no cover - PyYAML built without libyaml
    _BaseLoader = yaml.SafeLoader

_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


def child_path(parent: str, key: Any) -> str:
    """JSON path of ``key`` (a mapping key or a list index) under ``parent``."""
    if isinstance(key, int) and not isinstance(key, bool):
        return f"{parent}[{key}]"
    key = str(key)
    return f"{parent}.{key}" if _IDENT.match(key) else f"{parent}[{json.dumps(key)}]"


@dataclass
class Document:
    """A parsed YAML/JSON file.

    Attributes:
        data: The plain Python value (dicts, lists, scalars).
        path: The file it came from, or a ``<label>`` for text.
        lines: JSON path -> 1-based line of the node's start (YAML only).
        text: The raw text.
    """

    data: Any
    path: str
    lines: dict[str, int] = field(default_factory=dict)
    text: str = ""

    def line_of(self, json_path: str | None) -> int | None:
        """The line of ``json_path`` or of its nearest ancestor that has one."""
        p = json_path
        while p:
            if p in self.lines:
                return self.lines[p]
            cut = max(p.rfind("."), p.rfind("["))
            if cut <= 0:
                break
            p = p[:cut]
        return self.lines.get("$")


def _walk_nodes(root: yaml.Node, source: str) -> dict[str, int]:
    """Check the node graph (aliases, duplicates, size) and map JSON paths to lines."""
    lines: dict[str, int] = {}
    seen: set[int] = set()
    # for a mapping value the key's line is the one a reader looks for (``pos:``, not its first item)
    stack: list[tuple[yaml.Node, str, int, int]] = [(root, "$", 0, root.start_mark.line + 1)]
    count = 0
    while stack:
        node, path, depth, line = stack.pop()
        if id(node) in seen:
            raise LoadError("YAML anchors/aliases are not allowed in task files", file=source,
                            path=path, line=node.start_mark.line + 1,
                            hint="write each value out in full")
        seen.add(id(node))
        count += 1
        if count > MAX_NODES or depth > MAX_DEPTH:
            raise LoadError(f"document too large or too deeply nested (> {MAX_NODES} nodes or depth {MAX_DEPTH})",
                            file=source, path=path, line=node.start_mark.line + 1)
        lines[path] = line
        if isinstance(node, yaml.MappingNode):
            keys: dict[Any, int] = {}
            for knode, vnode in node.value:
                if isinstance(knode, yaml.ScalarNode):
                    key: Any = knode.value
                else:
                    raise LoadError("mapping keys must be plain scalars", file=source, path=path,
                                    line=knode.start_mark.line + 1)
                if key == "<<" and knode.tag == "tag:yaml.org,2002:merge":
                    raise LoadError("YAML merge keys ('<<') are not allowed in task files", file=source,
                                    path=path, line=knode.start_mark.line + 1)
                if key in keys:
                    raise LoadError(f"duplicate key {key!r} (first on line {keys[key]})", file=source,
                                    path=child_path(path, key), line=knode.start_mark.line + 1,
                                    hint="keep one of the two")
                keys[key] = knode.start_mark.line + 1
                stack.append((vnode, child_path(path, key), depth + 1, knode.start_mark.line + 1))
        elif isinstance(node, yaml.SequenceNode):
            for i, item in enumerate(node.value):
                stack.append((item, child_path(path, i), depth + 1, item.start_mark.line + 1))
    return lines


def load_yaml_text(text: str, source: str = "<text>") -> Document:
    """Parse YAML text safely into a :class:`Document`.

    Raises:
        LoadError: not YAML, several documents, aliases, duplicate keys, too large.
    """
    loader = _BaseLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            raise LoadError("the file is empty", file=source, line=1,
                            hint="a task needs at least a 'blocks' list")
        lines = _walk_nodes(node, source)
        data = loader.construct_document(node)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else None
        problem = exc.problem or exc.context or "invalid YAML"
        raise LoadError(f"not valid YAML: {problem}", file=source, line=line) from None
    except yaml.reader.ReaderError as exc:
        code = exc.character if isinstance(exc.character, int) else ord(str(exc.character)[:1] or "\0")
        raise LoadError(f"not valid YAML: character U+{code:04X} at offset {exc.position} is not allowed "
                        "(control characters and NUL bytes cannot appear in YAML)", file=source) from None
    except yaml.YAMLError as exc:
        raise LoadError(f"not valid YAML: {' '.join(str(exc).split())}", file=source) from None
    except (ValueError, TypeError, OverflowError, RecursionError) as exc:
        # e.g. a timestamp like 2024-13-45 or an unhashable key the constructor rejects
        raise LoadError(f"not valid YAML: {exc}", file=source) from None
    finally:
        loader.dispose()
    return Document(data=data, path=source, lines=lines, text=text)


def _json_constant(name: str) -> float:
    raise ValueError(f"{name} is not a number JSON allows")


def load_json_text(text: str, source: str = "<text>") -> Document:
    """Parse JSON text into a :class:`Document` (no line map; duplicates refused)."""

    def pairs(items: list[tuple[str, Any]]) -> dict:
        out: dict = {}
        for k, v in items:
            if k in out:
                raise ValueError(f"duplicate key {k!r}")
            out[k] = v
        return out

    if not text.strip():
        raise LoadError("the file is empty", file=source, line=1)
    try:
        data = json.loads(text, object_pairs_hook=pairs, parse_constant=_json_constant)
    except json.JSONDecodeError as exc:
        raise LoadError(f"not valid JSON: {exc.msg}", file=source, line=exc.lineno) from None
    except (ValueError, RecursionError) as exc:
        raise LoadError(f"not valid JSON: {exc}", file=source) from None
    return Document(data=data, path=source, text=text)


def read_text(path: str | Path, max_bytes: int = MAX_FILE_BYTES) -> str:
    """Read a UTF-8 file, refusing missing, unreadable, binary or oversized files.

    Raises:
        LoadError: with the file and what to change.
    """
    p = Path(path)
    src = str(path)
    try:
        st = p.stat()
    except FileNotFoundError:
        raise LoadError("no such file", file=src) from None
    except OSError as exc:
        raise LoadError(f"cannot read: {exc.strerror}", file=src) from None
    if p.is_dir():
        raise LoadError("is a folder, not a file", file=src)
    if st.st_size > max_bytes:
        raise LoadError(f"file is {st.st_size / 1e6:.1f} MB, over the {max_bytes / 1e6:.0f} MB limit for task files",
                        file=src, hint="task files are a few kB; is this the right file?")
    try:
        raw = p.read_bytes()
    except OSError as exc:
        raise LoadError(f"cannot read: {exc.strerror}", file=src) from None
    if len(raw) > max_bytes:
        raise LoadError(f"file is over the {max_bytes / 1e6:.0f} MB limit for task files", file=src)
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise LoadError(f"not UTF-8 text (byte {exc.start})", file=src) from None


def load_yaml_file(path: str | Path) -> Document:
    """Load a YAML (or, by ``.json`` suffix, JSON) file into a :class:`Document`.

    Raises:
        LoadError: the file cannot be read or parsed.
    """
    text = read_text(path)
    if str(path).lower().endswith(".json"):
        return load_json_text(text, str(path))
    return load_yaml_text(text, str(path))


#: libyaml's emitter writes the same bytes as PyYAML's (a test checks it on the release) 3x faster.
_Dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


def dump_yaml(data: Any) -> str:
    """Dump plain data in the release's style (PyYAML ``safe_dump``, keys in order)."""
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, allow_unicode=True)


def dump_json(data: Any) -> str:
    """Dump plain data as indented JSON (NaN refused) with a trailing newline."""
    return json.dumps(data, indent=2, allow_nan=False) + "\n"


def dump_for_path(data: Any, path: str | Path) -> str:
    """Dump ``data`` as JSON if ``path`` ends in ``.json``, else as YAML."""
    return dump_json(data) if str(path).lower().endswith(".json") else dump_yaml(data)


def refuse_overwrite(path: str | Path, force: bool = False) -> None:
    """Raise :class:`OutputExistsError` when ``path`` exists and ``force`` is False (the one
    spelling of "never overwrite without --force"; call it before expensive work, too)."""
    if not force and Path(path).exists():
        raise OutputExistsError("exists; not overwritten", file=str(path), hint="pass --force to overwrite")


def write_atomic(path: str | Path, text: str, *, force: bool = False) -> None:
    """Write ``text`` to ``path`` atomically (temp file + rename).

    Raises:
        OutputExistsError: ``path`` exists and ``force`` is False.
        LoadError: the folder cannot be created or written.
    """
    p = Path(path)
    refuse_overwrite(p, force)
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=str(p.parent))
        try:
            with os.fdopen(fd, "w", encoding="utf-8", newline="") as fh:
                fh.write(text)
            os.replace(tmp, p)
        except BaseException:
            try:
                os.unlink(tmp)
            except OSError:
                pass
            raise
    except OSError as exc:
        raise LoadError(f"cannot write: {exc.strerror}", file=str(p)) from None


#: Suffixes of files that may hold a task.
TASK_SUFFIXES = (".yaml", ".yml", ".json")


def is_artefact(path: Path) -> bool:
    """Files wbm-gen writes beside tasks that are not tasks: plans, generation manifests, run records."""
    name = path.name.lower()
    return (".plan." in name or name.endswith(".run.json")
            or (name.startswith("manifest") and path.suffix.lower() in TASK_SUFFIXES))


def walk_task_files(folder: Path) -> list[Path]:
    """Task files in ``folder``, recursively and sorted: ``*.yaml``, ``*.yml``, ``*.json``, skipping
    hidden entries and wbm-gen's own artefacts (plans, manifests, run records)."""
    return sorted(q for q in folder.rglob("*") if q.suffix.lower() in TASK_SUFFIXES and q.is_file()
                  and not is_artefact(q) and not any(part.startswith(".") for part in q.relative_to(folder).parts))


def is_finite_number(v: Any) -> bool:
    """True for an int or float (not bool) that is finite and fits a float."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return False
    return math.isfinite(v) if isinstance(v, float) else abs(v) <= 1e300
