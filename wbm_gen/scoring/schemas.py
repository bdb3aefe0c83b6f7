"""JSON Schema checks of final-state and results documents (the contract with other tools)."""

from __future__ import annotations

import json
from functools import lru_cache
from importlib import resources
from typing import Any


@lru_cache(maxsize=None)
def _validator(name: str):
    from jsonschema import Draft202012Validator

    text = resources.files("wbm_gen.schema").joinpath(f"{name}.schema.json").read_text(encoding="utf-8")
    schema = json.loads(text)
    Draft202012Validator.check_schema(schema)
    return Draft202012Validator(schema)


def _errors(name: str, data: Any) -> list[str]:
    out = []
    for e in sorted(_validator(name).iter_errors(data), key=lambda e: list(e.absolute_path)):
        where = "$" + "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in e.absolute_path)
        out.append(f"{where}: {e.message}")
    return out


def validate_results(data: Any) -> list[str]:
    """Schema errors of a results document (``schema/results.schema.json``), each ``$.path: message``."""
    return _errors("results", data)


def validate_final_state(data: Any) -> list[str]:
    """Schema errors of a final-state document (``schema/final_state.schema.json``)."""
    return _errors("final_state", data)
