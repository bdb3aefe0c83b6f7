"""Scoring tolerances: loaded from ``wbm_gen/data/scoring.yaml`` (defaults documented there)."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

from ..model.errors import ProfileError
from ..model.io import load_yaml_file, load_yaml_text


@dataclass(frozen=True)
class ScoringTolerances:
    """Limits a realised pose may differ from the target by (see scoring.yaml for each reason).

    Attributes:
        planar: Planar centre / relative-offset error (m).
        yaw: Yaw error modulo the brick's symmetry (deg).
        seat_z: Bottom-face height / press-in depth error (m); below the 4.5 mm stud height.
        tilt: Tilt of the brick's up axis from world z (deg).
        perception_match: Planar radius within which a perceived initial brick detects a true one (m).
    """

    planar: float = 0.004
    yaw: float = 5.0
    seat_z: float = 0.002
    tilt: float = 3.0
    perception_match: float = 0.03

    def to_dict(self) -> dict[str, float]:
        return asdict(self)


def tolerances_from_mapping(data: Mapping[str, Any], source: str | None = None) -> ScoringTolerances:
    """Build tolerances from a ``{tolerances: {...}}`` mapping; missing keys keep their defaults.

    Raises:
        ProfileError: an unknown key, or a value that is not a finite positive number.
    """
    raw = data.get("tolerances") if isinstance(data, Mapping) else None
    if not isinstance(raw, Mapping):
        raise ProfileError("a scoring file needs a 'tolerances' mapping", file=source, path="$.tolerances")
    known = {f.name for f in fields(ScoringTolerances)}
    unknown = sorted(set(raw) - known)
    if unknown:
        raise ProfileError(f"unknown tolerance(s) {unknown}", file=source, path="$.tolerances",
                           hint=f"known: {sorted(known)}")
    kw = {}
    for key, value in raw.items():
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
            raise ProfileError("must be a finite positive number", file=source, path=f"$.tolerances.{key}")
        kw[key] = float(value)
    return ScoringTolerances(**kw)


_DEFAULT: ScoringTolerances | None = None


def load_tolerances(path: str | Path | None = None) -> ScoringTolerances:
    """Load scoring tolerances from a YAML file, or the shipped ``wbm_gen/data/scoring.yaml``.

    Raises:
        LoadError: the file cannot be read or parsed.
        ProfileError: the file is malformed.
    """
    global _DEFAULT
    if path is None:
        if _DEFAULT is None:
            text = resources.files("wbm_gen.data").joinpath("scoring.yaml").read_text(encoding="utf-8")
            _DEFAULT = tolerances_from_mapping(load_yaml_text(text, "<wbm_gen/data/scoring.yaml>").data,
                                               "wbm_gen/data/scoring.yaml")
        return _DEFAULT
    doc = load_yaml_file(path)
    return tolerances_from_mapping(doc.data, doc.path)
