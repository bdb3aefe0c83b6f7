"""YAML and JSON load/dump in the released style, with line numbers and safe limits.

Loading returns a :class:`Document`: the plain data plus a map from JSON path
(``$.blocks[3].pos``) to 1-based YAML line, so every finding can point at a line.
Dumping uses PyYAML's ``safe_dump(sort_keys=False)``, the writer of the release:
loading then dumping a released file reproduces it byte for byte.
"""

from __future__ import annotations

import errno
import hashlib
import itertools
import json
import math
import os
import re
import signal
import stat
import threading
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator, Sequence

import yaml

from .errors import LoadError, OutputExistsError, UsageError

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


def os_reason(exc: OSError) -> tuple[str, str | None]:
    """What an operating-system error means for the user, and what to change (the one wording of
    errno for every reader and writer)."""
    code = exc.errno
    if code == errno.ENAMETOOLONG:
        return "the name is longer than the file system allows", "use a shorter file or folder name"
    if code == errno.ENOTDIR:
        return "a parent of this path is a file, not a folder", "choose a path whose folders are folders"
    if code == errno.EISDIR:
        return "is a folder, not a file", "give a file name"
    if code in (errno.ENOSPC, getattr(errno, "EDQUOT", errno.ENOSPC)):
        return "no space left on the device", "free some space or write somewhere else"
    if code == errno.EROFS:
        return "the file system is read-only", "write somewhere else"
    if code in (errno.EACCES, errno.EPERM):
        return "permission denied", "check the file's and its folder's permissions"
    if code == errno.ELOOP:
        return "too many levels of symbolic links", None
    return (exc.strerror or str(exc)).rstrip(".").lower() or "operating-system error", None


def _kind(mode: int) -> str:
    for test, name in ((stat.S_ISFIFO, "FIFO (named pipe)"), (stat.S_ISCHR, "character device"),
                       (stat.S_ISBLK, "block device"), (stat.S_ISSOCK, "socket")):
        if test(mode):
            return name
    return "special file"


def _refuse_special(st: os.stat_result, src: str) -> None:
    if stat.S_ISDIR(st.st_mode):
        raise LoadError("is a folder, not a file", file=src)
    if not stat.S_ISREG(st.st_mode):
        raise LoadError(f"is a {_kind(st.st_mode)}, not a regular file; refused unread", file=src,
                        hint="give the path of a regular file")


def read_text(path: str | Path, max_bytes: int = MAX_FILE_BYTES) -> str:
    """Read a UTF-8 file, refusing missing, unreadable, special (FIFO, device), binary or oversized files.

    At most ``max_bytes + 1`` bytes are ever read, whatever the file's reported size, and a FIFO is
    refused before it is opened (and opened non-blocking if it appears in between), so no input can
    make a reader block or fill memory.

    Raises:
        LoadError: with the file and what to change.
    """
    src = str(path)
    try:
        _refuse_special(os.stat(path), src)
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise LoadError("no such file", file=src) from None
    except OSError as exc:
        reason, hint = os_reason(exc)
        raise LoadError(f"cannot read: {reason}", file=src, hint=hint) from None
    try:
        st = os.fstat(fd)
        _refuse_special(st, src)  # swapped for a special file between the stat and the open
        if st.st_size > max_bytes:
            raise LoadError(f"file is {st.st_size / 1e6:.1f} MB, over the {max_bytes / 1e6:.0f} MB limit for task "
                            "files", file=src, hint="task files are a few kB; is this the right file?")
        chunks, total = [], 0
        while total <= max_bytes:
            chunk = os.read(fd, min(1 << 20, max_bytes + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
    except OSError as exc:
        reason, hint = os_reason(exc)
        raise LoadError(f"cannot read: {reason}", file=src, hint=hint) from None
    finally:
        os.close(fd)
    if total > max_bytes:
        raise LoadError(f"file is over the {max_bytes / 1e6:.0f} MB limit for task files", file=src)
    raw = b"".join(chunks)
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
    """Refuse an output path before any work is done (the one spelling of "never overwrite without
    --force"; every command calls it up front, and :func:`write_atomic` again).

    Raises:
        OutputExistsError: ``path`` exists and ``force`` is False.
        UsageError: ``path`` can never be written as a file, ``--force`` or not: it is a folder or a
            special file, a parent is a file, or a name is longer than the file system allows.
    """
    p = Path(path)
    try:
        st = os.stat(p)
    except FileNotFoundError:
        return
    except NotADirectoryError:
        parent = next((a for a in reversed(p.parents) if a.exists() and not a.is_dir()), p.parent)
        raise UsageError(f"cannot write: {parent} is a file, not a folder", file=str(p),
                         hint="choose an output path whose folders are folders") from None
    except OSError as exc:
        reason, hint = os_reason(exc)
        raise UsageError(f"cannot write: {reason}", file=str(p), hint=hint) from None
    if stat.S_ISDIR(st.st_mode):
        raise UsageError("is a folder; an output file cannot replace it", file=str(p),
                         hint="give a file name (inside it, if you like)")
    if not stat.S_ISREG(st.st_mode):
        raise UsageError(f"is a {_kind(st.st_mode)}; an output file cannot replace it", file=str(p),
                         hint="give the path of a regular file")
    if not force:
        raise OutputExistsError("exists; not overwritten", file=str(p), hint="pass --force to overwrite")


@contextmanager
def sigint_deferred() -> Iterator[None]:
    """Hold Ctrl-C (SIGINT) back while the block runs; it takes effect as soon as the block ends.

    For the few steps that must happen together or not at all (renaming a task's files and
    recording them), never for slow work. Nests; a no-op off the main thread. The Python-level
    handler is swapped (not the thread's signal mask), so a signal the kernel hands to another
    thread is held too, and a process forked inside the block holds it rather than raising.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[int] = []
    previous = signal.signal(signal.SIGINT, lambda signum, frame: caught.append(signum))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
        if caught:
            if callable(previous):
                previous(signal.SIGINT, None)  # Python's default handler raises KeyboardInterrupt here
            elif previous == signal.SIG_DFL:
                os.kill(os.getpid(), signal.SIGINT)


_TMP_COUNTER = itertools.count()


def _write_all(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view):]


def _write_temp(p: Path, data: bytes) -> Path:
    """``data`` in a new hidden temp file beside ``p``; removed again if writing fails."""
    # O_EXCL with mode 0666 lets the kernel apply the user's umask (mkstemp would force 0600); the
    # name's stem is cut so a target at the file system's name limit still gets a temp file
    while True:
        tmp = p.parent / f".{p.name[:80]}.{os.getpid()}.{next(_TMP_COUNTER)}.tmp"
        try:
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0), 0o666)
            break
        except FileExistsError:
            continue
    try:
        try:
            _write_all(fd, data)
        finally:
            os.close(fd)
    except BaseException:
        _unlink_quietly(tmp)
        raise
    return tmp


def _unlink_quietly(p: Path) -> None:
    try:
        os.unlink(p)
    except OSError:
        pass


def _write_error(p: Path, exc: OSError) -> LoadError:
    reason, hint = os_reason(exc)
    return LoadError(f"cannot write: {reason}", file=str(p), hint=hint)


def write_atomic(path: str | Path, text: str | bytes, *, force: bool = False) -> None:
    """Write ``text`` (str as UTF-8, or bytes) to ``path`` atomically: a temp file, then a rename.

    The file gets the user's umask (0644 under umask 022). Whatever fails or interrupts it, no
    temp file stays behind and an existing ``path`` keeps its old content.

    Raises:
        OutputExistsError: ``path`` exists and ``force`` is False.
        UsageError: ``path`` is a folder or special file, or a parent is a file (see :func:`refuse_overwrite`).
        LoadError: the folder cannot be created or the file written (full disk, name too long, ...).
    """
    write_atomic_many([(path, text)], force=force)


def write_atomic_many(items: Sequence[tuple[str | Path, str | bytes]], *, force: bool = False) -> None:
    """Write several files as one unit: every temp file first, then every rename with Ctrl-C held.

    Either all of ``items`` are written or (on an error before the renames) none is; a rename that
    fails removes the files of the unit already renamed, so no reader sees part of a unit.

    Raises:
        OutputExistsError, UsageError, LoadError: as :func:`write_atomic`, before anything is renamed.
    """
    paths = [Path(p) for p, _ in items]
    for p in paths:
        refuse_overwrite(p, force)
    temps: list[Path] = []
    try:
        for p, (_, data) in zip(paths, items):
            try:
                p.parent.mkdir(parents=True, exist_ok=True)
                temps.append(_write_temp(p, data.encode("utf-8") if isinstance(data, str) else data))
            except OSError as exc:
                raise _write_error(p, exc) from None
        with sigint_deferred():
            done: list[Path] = []
            for p, tmp in zip(paths, temps):
                try:
                    os.replace(tmp, p)
                except OSError as exc:
                    for q in done:
                        _unlink_quietly(q)
                    raise _write_error(p, exc) from None
                done.append(p)
            temps = []
    finally:
        for tmp in temps:
            _unlink_quietly(tmp)


def file_sha256(path: str | Path) -> str:
    """sha256 (hex) of a file's bytes, read in 1 MiB pieces."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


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
