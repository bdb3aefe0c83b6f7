"""Check ``schema``: the JSON Schema verdict on a document, each error located.

The document is first checked for values JSON cannot hold (NaN, infinities,
dates, non-string keys), then validated against ``task.schema.json`` or, when
it has ``initial_blocks`` or lies under a ``ground_truth`` folder,
``ground_truth.schema.json``. The shipped schemas forbid unknown keys; wbm-gen
reports those as warnings (other tools will treat them as errors).
"""

from __future__ import annotations

import copy
import json
import math
import re
from functools import lru_cache
from importlib import resources
from pathlib import PurePath
from typing import Any, Iterator

from ..model.io import Document, child_path
from ..model.profile import WorkspaceProfile
from .base import Finding, error, warning

CHECK = "schema"


@lru_cache(maxsize=None)
def load_schema(name: str) -> dict:
    """The shipped JSON Schema ``name`` (``task``, ``ground_truth``, ``plan``, ...)."""
    text = resources.files("wbm_gen.schema").joinpath(f"{name}.schema.json").read_text(encoding="utf-8")
    return json.loads(text)


@lru_cache(maxsize=32)
def _validator(name: str, types: tuple[str, ...], colors: tuple[str, ...]):
    from jsonschema import Draft202012Validator

    schema = copy.deepcopy(load_schema(name))
    # the profile's catalog is the vocabulary, so a custom profile with more brick types still validates
    schema["$defs"]["brick"]["properties"]["type"]["enum"] = list(types)
    schema["$defs"]["brick"]["properties"]["color"]["enum"] = list(colors)
    return Draft202012Validator(schema)


def schema_name_for(doc: Document) -> str:
    """``ground_truth`` for a file with ``initial_blocks`` or under a ``ground_truth`` folder, else ``task``."""
    data = doc.data
    if isinstance(data, dict) and "initial_blocks" in data:
        return "ground_truth"
    if "ground_truth" in PurePath(doc.path).parts:
        return "ground_truth"
    return "task"


def _non_json(value: Any, path: str) -> Iterator[tuple[str, str]]:
    stack = [(value, path)]
    while stack:
        v, p = stack.pop()
        if isinstance(v, dict):
            for k, item in v.items():
                if not isinstance(k, str):
                    yield p, f"key {k!r} is a {type(k).__name__}; keys must be strings"
                    continue
                stack.append((item, child_path(p, k)))
        elif isinstance(v, list):
            stack.extend((item, child_path(p, i)) for i, item in enumerate(v))
        elif isinstance(v, float) and not math.isfinite(v):
            yield p, f"{v} is not a finite number"
        elif v is not None and not isinstance(v, (str, int, float, bool)):
            yield p, f"a {type(v).__name__} value ({v!r}) is not allowed; quote it if it is text"


def _json_path(parts) -> str:
    p = "$"
    for part in parts:
        p = child_path(p, part)
    return p


def _brick_name(data: Any, parts: list) -> tuple[str, ...]:
    if len(parts) >= 2 and isinstance(data, dict) and parts[0] in ("blocks", "initial_blocks"):
        items = data.get(parts[0])
        if isinstance(items, list) and isinstance(parts[1], int) and parts[1] < len(items):
            b = items[parts[1]]
            if isinstance(b, dict) and isinstance(b.get("name"), str):
                return (b["name"],)
    return ()


_NAME = re.compile(load_schema("task")["$defs"]["brick"]["properties"]["name"]["pattern"])
_BRICK_KEYS = frozenset(load_schema("task")["$defs"]["brick"]["required"])
_SECTIONS = {"task": (frozenset({"blocks"}), frozenset({"blocks"})),
             "ground_truth": (frozenset({"blocks", "initial_blocks"}), frozenset({"blocks", "initial_blocks"}))}


_BRICK_PROPS = load_schema("task")["$defs"]["brick"]["properties"]
_POS_MAX = _BRICK_PROPS["pos"]["items"]["maximum"]
_ROT_MAX = _BRICK_PROPS["rotation"]["items"]["maximum"]


def _in_range(v: Any, bound: float) -> bool:
    # ints are compared exactly (a 400-digit int never becomes a float)
    return (type(v) is float or type(v) is int) and -bound <= v <= bound


def conforms(data: Any, name: str, types: frozenset[str] | set[str], colors: frozenset[str] | set[str]) -> bool:
    """Fast exact test of "no schema error and no unknown key" for the shipped schemas.

    Validating the 800 released files with jsonschema costs more than every
    geometric check together; this plain-Python walk answers the common case
    (a conforming file) and jsonschema runs only to locate what is wrong.
    A property test holds it equal to jsonschema's verdict.
    """
    required, allowed = _SECTIONS[name]
    if type(data) is not dict or not required <= data.keys() or not data.keys() <= allowed:
        return False
    for section in data:
        items = data[section]
        if type(items) is not list or not 1 <= len(items) <= 1000:
            return False
        for b in items:
            if type(b) is not dict or b.keys() != _BRICK_KEYS:
                return False
            n, t, c, pos, rot = b["name"], b["type"], b["color"], b["pos"], b["rotation"]
            if type(n) is not str or not _NAME.search(n):
                return False
            if type(t) is not str or t not in types or type(c) is not str or c not in colors:
                return False
            if type(pos) is not list or len(pos) != 3 or not all(_in_range(v, _POS_MAX) for v in pos):
                return False
            if type(rot) is not list or len(rot) != 3 or not all(_in_range(v, _ROT_MAX) for v in rot):
                return False
    return True


def check_schema(doc: Document, profile: WorkspaceProfile) -> list[Finding]:
    """Validate a parsed document against the task or ground-truth JSON Schema.

    Args:
        doc: The parsed file.
        profile: Supplies the brick-type and colour vocabulary.

    Returns:
        Findings: errors for schema violations and non-JSON values, warnings for unknown keys.
    """
    name = schema_name_for(doc)
    if conforms(doc.data, name, profile.brick_types.keys(), set(profile.colors)):
        return []
    findings = [error(CHECK, msg, location=p) for p, msg in _non_json(doc.data, "$")]
    if findings:
        return findings
    validator = _validator(name, tuple(profile.brick_types), tuple(profile.colors))
    for e in sorted(validator.iter_errors(doc.data), key=lambda e: (list(map(str, e.absolute_path)), e.message)):
        parts = list(e.absolute_path)
        loc = _json_path(parts)
        bricks = _brick_name(doc.data, parts)
        if e.validator == "additionalProperties" and isinstance(e.instance, dict):
            allowed = set(e.schema.get("properties", {}))
            for key in sorted(k for k in e.instance if k not in allowed):
                findings.append(warning(CHECK, f"unknown key {key!r} (ignored; allowed here: {', '.join(sorted(allowed))})",
                                        bricks=bricks, location=child_path(loc, key)))
            continue
        msg = e.message
        if len(msg) > 200:  # e.g. a 400-digit number: keep the rule, shorten the value
            shown = repr(e.instance)
            shown = shown if len(shown) <= 40 else shown[:18] + "..." + shown[-18:]
            msg = f"{shown} fails {e.validator} {json.dumps(e.validator_value)[:80]}"
        if e.validator == "required" and name == "ground_truth" and "initial_blocks" in msg:
            msg += " (a ground_truth file needs the initial pick-area layout)"
        findings.append(error(CHECK, f"{msg} [{name}.schema.json: {e.validator}]", bricks=bricks, location=loc))
    return findings
