"""Workspace and tier profiles: the physical constants and tier rules, as data."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

from .errors import ProfileError

_DATA = "wbm_gen.data"


@dataclass(frozen=True)
class BrickType:
    """A brick geometry from the catalog.

    Attributes:
        name: Catalog name, e.g. ``brick_4x2``.
        studs: Stud counts (nx, ny) along the brick's own x and y at yaw 0.
    """

    name: str
    studs: tuple[int, int]

    @property
    def dims(self) -> str:
        """The ``4x2`` style label used in released brick names."""
        return f"{self.studs[0]}x{self.studs[1]}"

    @property
    def n_studs(self) -> int:
        return self.studs[0] * self.studs[1]


@dataclass(frozen=True)
class Rect:
    """An axis-aligned rectangle in the plane (metres)."""

    xmin: float
    ymin: float
    xmax: float
    ymax: float

    def contains(self, other: "Rect", tol: float = 0.0) -> bool:
        return (other.xmin >= self.xmin - tol and other.xmax <= self.xmax + tol
                and other.ymin >= self.ymin - tol and other.ymax <= self.ymax + tol)


@dataclass(frozen=True)
class Gripper:
    """A parallel-jaw gripper (see workspace.yaml for the origin of the values)."""

    name: str
    max_opening: float
    finger_width: float
    finger_thickness: float
    clearance: float
    grip_depth: float


@dataclass(frozen=True)
class Limits:
    """Limits the validators enforce; every field is a parameter, not a constant."""

    min_pick_gap: float = 0.03
    min_support: float = 0.5


@dataclass(frozen=True)
class Tolerances:
    lattice: float = 1.6e-5
    layer: float = 1.0e-4
    angle: float = 1.0e-6
    contact: float = 1.0e-5
    pick_z: float = 1.0e-3


@dataclass(frozen=True)
class RobotMount:
    """Where the robot arm stands (see ``robot`` in workspace.yaml for the origin of the values).

    Attributes:
        name: The arm, e.g. ``franka-panda``.
        base_pos: Position (m) of the arm's base frame (link0's origin, on its mounting face).
        base_yaw: Rotation (deg) of the base frame about z: the arm's x axis points along this heading.
    """

    name: str
    base_pos: tuple[float, float, float]
    base_yaw: float


def _robot_mount(raw: Any, source: str | None) -> RobotMount | None:
    """The ``robot`` section, or None when the profile has none.

    Raises:
        ProfileError: a value is missing, not a number or not finite; located at its key.
    """
    if raw is None:
        return None
    if not isinstance(raw, Mapping):
        raise ProfileError("'robot' must be a mapping with name, base_pos and base_yaw", file=source,
                           path="$.robot")
    name = raw.get("name", "franka-panda")
    pos = raw.get("base_pos")
    if not (isinstance(pos, (list, tuple)) and len(pos) == 3
            and all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in pos)):
        raise ProfileError(f"robot.base_pos must be three finite numbers [x, y, z] in metres, got {pos!r}",
                           file=source, path="$.robot.base_pos", hint="e.g. base_pos: [0.35, 0.1, 0.0]")
    yaw = raw.get("base_yaw")
    if not (isinstance(yaw, (int, float)) and not isinstance(yaw, bool) and math.isfinite(yaw)):
        raise ProfileError(f"robot.base_yaw must be a finite number of degrees, got {yaw!r}", file=source,
                           path="$.robot.base_yaw", hint="e.g. base_yaw: 90")
    return RobotMount(str(name), (float(pos[0]), float(pos[1]), float(pos[2])), float(yaw))


@dataclass(frozen=True)
class WorkspaceProfile:
    """The workspace: frame, stud grid, brick catalog, plates, gripper, limits.

    Load it with :func:`load_profile`; the default is the shipped
    ``wbm_gen/data/workspace.yaml``.
    """

    name: str
    stud_pitch: float
    layer_height: float
    lattice_origin: tuple[float, float]
    body_gap: float
    stud_radius: float
    stud_height: float
    brick_types: Mapping[str, BrickType]
    colors: tuple[str, ...]
    assembly_plate: Rect
    assembly_z: float
    pick_plates: tuple[Rect, ...]
    pick_z: float
    gripper: Gripper
    limits: Limits
    tolerances: Tolerances
    robot: RobotMount | None = None
    source: str | None = field(default=None, compare=False)

    def brick_type(self, name: str) -> BrickType:
        return self.brick_types[name]


def _plate(spec: Mapping[str, Any], pitch: float) -> Rect:
    cx, cy = (float(v) for v in spec["center"])
    nx, ny = (int(v) for v in spec["studs"])
    return Rect(cx - nx * pitch / 2, cy - ny * pitch / 2, cx + nx * pitch / 2, cy + ny * pitch / 2)


def refuse_non_finite(data: Any, source: str | None, path: str = "$") -> None:
    """Raise :class:`ProfileError` at the first NaN or infinite number anywhere in a profile
    mapping: such a limit would silently disable its check (``min_support: .nan`` passes all)."""
    from .io import child_path

    if isinstance(data, float) and not math.isfinite(data):
        raise ProfileError(f"must be a finite number, got {data}", file=source, path=path,
                           hint="NaN and infinity would disable the check that uses it")
    if isinstance(data, Mapping):
        for k, v in data.items():
            refuse_non_finite(v, source, child_path(path, k))
    elif isinstance(data, (list, tuple)):
        for i, v in enumerate(data):
            refuse_non_finite(v, source, child_path(path, i))


def profile_from_mapping(data: Mapping[str, Any], source: str | None = None) -> WorkspaceProfile:
    """Build a :class:`WorkspaceProfile` from its YAML mapping.

    Raises:
        ProfileError: a key is missing or a value is not a finite positive number.
    """
    refuse_non_finite(data, source)
    try:
        grid = data["grid"]
        pitch = float(grid["stud_pitch"])
        bricks = data["bricks"]
        types = {name: BrickType(name, (int(s["studs"][0]), int(s["studs"][1])))
                 for name, s in bricks["types"].items()}
        g = data["gripper"]
        prof = WorkspaceProfile(
            name=str(data.get("name", "custom")),
            stud_pitch=pitch,
            layer_height=float(grid["layer_height"]),
            lattice_origin=(float(grid["lattice_origin"][0]), float(grid["lattice_origin"][1])),
            body_gap=float(bricks["body_gap"]),
            stud_radius=float(bricks["stud_radius"]),
            stud_height=float(bricks["stud_height"]),
            brick_types=types,
            colors=tuple(str(c) for c in bricks["colors"]),
            assembly_plate=_plate(data["assembly_plate"], pitch),
            assembly_z=float(data["assembly_plate"].get("z", 0.0)),
            pick_plates=tuple(_plate(p, pitch) for p in data["pick_area"]["plates"]),
            pick_z=float(data["pick_area"]["z"]),
            gripper=Gripper(name=str(g.get("name", "gripper")), max_opening=float(g["max_opening"]),
                            finger_width=float(g["finger_width"]),
                            finger_thickness=float(g["finger_thickness"]),
                            clearance=float(g["clearance"]), grip_depth=float(g["grip_depth"])),
            limits=Limits(**{k: float(v) for k, v in (data.get("limits") or {}).items()}),
            tolerances=Tolerances(**{k: float(v) for k, v in (data.get("tolerances") or {}).items()}),
            robot=_robot_mount(data.get("robot"), source),
            source=source,
        )
    except (KeyError, TypeError, ValueError, IndexError, AttributeError) as exc:
        raise ProfileError(f"malformed workspace profile: {exc!r}", file=source,
                           hint="start from the shipped wbm_gen/data/workspace.yaml") from None
    for label, value in (("grid.stud_pitch", prof.stud_pitch), ("grid.layer_height", prof.layer_height),
                         ("gripper.max_opening", prof.gripper.max_opening)):
        if not (math.isfinite(value) and value > 0):
            raise ProfileError(f"{label} must be a positive number, got {value}", file=source)
    return prof


def _read_yaml_mapping(path: str | Path | None, default: str, kind: type[ProfileError]) -> tuple[dict, str]:
    from .io import load_yaml_file, load_yaml_text  # local: io imports profile-free helpers only

    if path is None:
        text = resources.files(_DATA).joinpath(default).read_text(encoding="utf-8")
        doc = load_yaml_text(text, source=f"<wbm_gen/data/{default}>")
        src = f"wbm_gen/data/{default}"
    else:
        doc = load_yaml_file(path)
        src = str(path)
    if not isinstance(doc.data, dict):
        raise kind("a profile must be a YAML mapping", file=src)
    return doc.data, src


_DEFAULT_PROFILE: WorkspaceProfile | None = None


def load_profile(path: str | Path | None = None) -> WorkspaceProfile:
    """Load a workspace profile.

    Args:
        path: A YAML profile file; None for the shipped default.

    Raises:
        LoadError: the file cannot be read or parsed.
        ProfileError: the file is not a valid profile.
    """
    global _DEFAULT_PROFILE
    if path is None and _DEFAULT_PROFILE is not None:
        return _DEFAULT_PROFILE
    data, src = _read_yaml_mapping(path, "workspace.yaml", ProfileError)
    prof = profile_from_mapping(data, src)
    if path is None:
        _DEFAULT_PROFILE = prof
    return prof


@dataclass(frozen=True)
class TierRules:
    """What a tier requires of a task. Bounds are inclusive; None means unchecked."""

    tier: int
    bricks: tuple[int, int] | None = None
    layers: tuple[int, int] | None = None
    centered_at: tuple[float, float] | None = None
    same_type: bool = False
    same_yaw: bool = False
    single_column: bool = False
    max_center_offset: float | None = None
    centered_on: tuple[float, float] | None = None
    min_overhanging_bricks: int | None = None
    base_type: str | None = None
    within_base: bool = False


@dataclass(frozen=True)
class TierProfile:
    """A named set of tier rules (``released``, ``paper`` or a user's YAML)."""

    name: str
    tiers: Mapping[int, TierRules]
    source: str | None = field(default=None, compare=False)
    data: Mapping[str, Any] = field(default_factory=dict, compare=False, repr=False)


TIER_PROFILES = ("released", "paper")
_RULE_KEYS = {f for f in TierRules.__dataclass_fields__ if f != "tier"}


def load_tier_profile(name_or_path: str | Path = "released") -> TierProfile:
    """Load a tier profile by shipped name (``released``, ``paper``) or YAML path.

    Raises:
        LoadError, ProfileError: the file cannot be read or is malformed.
    """
    if str(name_or_path) in TIER_PROFILES:
        data, src = _read_yaml_mapping(None, f"tiers/{name_or_path}.yaml", ProfileError)
    else:
        data, src = _read_yaml_mapping(name_or_path, "", ProfileError)
    refuse_non_finite(data, src)
    tiers: dict[int, TierRules] = {}
    raw = data.get("tiers")
    if not isinstance(raw, dict):
        raise ProfileError("a tier profile needs a 'tiers' mapping of tier number to rules", file=src,
                           path="$.tiers")
    for key, rules in raw.items():
        where = f"$.tiers.{key}"
        if not isinstance(key, int) or not isinstance(rules, dict):
            raise ProfileError("tier keys must be integers mapping to rule mappings", file=src, path=where)
        # the generator's knobs and the environment's step budget share the file (wbm_gen.generators.params and
        # wbm_gen.env.assembly.step_budget read them)
        rules = {k: v for k, v in rules.items() if k not in ("generator", "env")}
        unknown = set(rules) - _RULE_KEYS
        if unknown:
            raise ProfileError(f"unknown tier rule(s) {sorted(unknown)}", file=src, path=where,
                               hint=f"known rules: {sorted(_RULE_KEYS)}")
        kw: dict[str, Any] = {}
        try:
            for k, v in rules.items():
                if k in ("bricks", "layers"):
                    kw[k] = (int(v[0]), int(v[1]))
                elif k in ("centered_at", "centered_on"):
                    kw[k] = (float(v[0]), float(v[1]))
                elif k == "base_type":
                    kw[k] = str(v)
                elif k in ("same_type", "same_yaw", "single_column", "within_base"):
                    kw[k] = bool(v)
                elif k == "max_center_offset":
                    kw[k] = float(v)
                else:
                    kw[k] = int(v)
        except (TypeError, ValueError, IndexError) as exc:
            raise ProfileError(f"malformed tier rule: {exc}", file=src, path=where) from None
        tiers[key] = TierRules(tier=key, **kw)
    return TierProfile(name=str(data.get("name", Path(str(name_or_path)).stem)), tiers=tiers, source=src,
                       data=data)
