"""Simulation parameters: ``wbm_gen/data/sim.yaml`` (or a user's copy) as a typed mapping."""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

from ..model.errors import ProfileError
from ..model.io import load_yaml_file, load_yaml_text

_SECTIONS = ("solver", "contact", "brick", "plate", "pick_plate", "table", "gripper", "executor", "render")


@dataclass(frozen=True)
class SimParams:
    """Every physical parameter of the simulation, grouped as in ``sim.yaml``.

    Attributes:
        data: Section name -> {key: value}, exactly as in the file.
        source: The file it came from.
    """

    data: Mapping[str, Mapping[str, Any]]
    source: str

    def __getattr__(self, section: str) -> Mapping[str, Any]:
        try:
            return self.__dict__["data"][section]
        except KeyError:
            raise AttributeError(section) from None


_DEFAULT: SimParams | None = None


def load_sim_params(path: str | Path | None = None) -> SimParams:
    """Load simulation parameters.

    Args:
        path: A YAML file shaped like ``wbm_gen/data/sim.yaml``; None for the shipped one.

    Raises:
        LoadError: the file cannot be read.
        ProfileError: a section is missing.
    """
    global _DEFAULT
    if path is None and _DEFAULT is not None:
        return _DEFAULT
    if path is None:
        text = resources.files("wbm_gen.data").joinpath("sim.yaml").read_text(encoding="utf-8")
        doc, src = load_yaml_text(text, "<wbm_gen/data/sim.yaml>"), "wbm_gen/data/sim.yaml"
    else:
        doc, src = load_yaml_file(path), str(path)
    data = doc.data
    if not isinstance(data, dict):
        raise ProfileError("simulation parameters must be a YAML mapping", file=src)
    missing = [s for s in _SECTIONS if not isinstance(data.get(s), dict)]
    if missing:
        raise ProfileError(f"missing section(s) {', '.join(missing)}", file=src,
                           hint="start from the shipped wbm_gen/data/sim.yaml")
    params = SimParams(data, src)
    if path is None:
        _DEFAULT = params
    return params


def with_overrides(params: SimParams, changes: Mapping[str, Mapping[str, Any]]) -> SimParams:
    """A copy of ``params`` with ``changes`` ({section: {key: value}}) applied; ``params`` is left as it was.

    Example:
        >>> awake = with_overrides(load_sim_params(), {"solver": {"sleep": False}})
        >>> awake.solver["sleep"]
        False
    """
    data = {k: dict(v) for k, v in params.data.items()}
    for section, values in changes.items():
        if section not in data:
            raise ProfileError(f"unknown section {section!r}", file=params.source)
        data[section].update(values)
    return SimParams(data, params.source)

