"""Simulation parameters: ``wbm_gen/data/sim.yaml`` (or a user's copy) as a typed mapping."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from functools import cached_property
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

from ...model.errors import ProfileError
from ...model.io import Document, child_path, is_finite_number, load_yaml_file, load_yaml_text

_SECTIONS = ("solver", "contact", "brick", "plate", "pick_plate", "table", "gripper", "executor", "events",
             "env", "controller", "arm", "render", "perception")

# What a value may be, beyond the kind of the shipped value (a user's file is checked against the
# shipped one). Counts are integers; divisors and masses must be > 0 (a zero speed or timestep
# divides by zero mid-run, a zero mass fails MuJoCo's compiler); a stud polygon needs 3 sides.
_INTEGER = {("solver", "iterations"), ("solver", "ls_iterations"), ("contact", "condim"),
            ("brick", "stud_segments"), ("plate", "collision_margin_studs"), ("executor", "straighten_rounds"),
            ("executor", "retries"), ("executor", "held_looks"), ("executor", "held_looks_between"), ("executor", "search_tries"), ("events", "check_every"), ("controller", "ik_iterations"), ("render", "width"),
            ("render", "height"), ("perception", "width"), ("perception", "height"),
            ("perception", "min_pixels")}
_POSITIVE = {("solver", "timestep"), ("arm", "limit_fraction"), ("arm", "friction_fit_speed"), ("executor", "speed"), ("executor", "vertical_speed"),
             ("events", "check_every"), ("events", "max_speed"), ("brick", "density"),
             ("controller", "control_hz"), ("controller", "max_dpos"), ("controller", "max_drot"),
             ("gripper", "hand_mass"), ("gripper", "finger_mass"), ("gripper", "flange_mass"), ("render", "width"), ("render", "height"),
             ("render", "fovy"), ("env", "perception_hz"),
             *((("perception", k) for k in ("width", "height", "vfov", "baseline", "subpixel", "depth_unit", "disparity_search",
                                            "max_range", "wrist_baseline", "wrist_max_range", "wrist_depth_unit",
                                            "mount_height")))}
_MINIMUM = {("brick", "stud_segments"): 3}
_CHOICES = {("solver", "cone"): ("elliptic", "pyramidal"), ("contact", "condim"): (1, 3, 4, 6)}  # MuJoCo's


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

    @cached_property
    def executor_params(self) -> "ExecutorParams":
        """The ``executor`` section, typed."""
        return _typed(ExecutorParams, self.data["executor"])

    @cached_property
    def controller_params(self) -> "ControllerParams":
        """The ``controller`` section, typed."""
        return _typed(ControllerParams, self.data["controller"])

    @cached_property
    def arm_params(self) -> "ArmParams":
        """The ``arm`` section, typed."""
        return _typed(ArmParams, self.data["arm"])

    @cached_property
    def gripper_params(self) -> "GripperParams":
        """The ``gripper`` section, typed."""
        return _typed(GripperParams, self.data["gripper"])

    @cached_property
    def events_params(self) -> "EventsParams":
        """The ``events`` section, typed."""
        return _typed(EventsParams, self.data["events"])

    @cached_property
    def env_params(self) -> "EnvParams":
        """The ``env`` section, typed."""
        return _typed(EnvParams, self.data["env"])

    @cached_property
    def perception_params(self) -> "PerceptionParams":
        """The ``perception`` section, typed."""
        return _typed(PerceptionParams, self.data["perception"])


def _typed(cls: type, section: Mapping[str, Any]):
    """``cls`` built from a checked section: integers stay integers, numbers become floats."""
    kinds = {f.name: f.type for f in dataclasses.fields(cls)}
    conv = {"int": int, "float": float, "bool": bool, "tuple[float, ...]": lambda v: tuple(float(c) for c in v)}
    # every key of the (checked) section is a field and every field a key: a key left untyped is a bug here
    return cls(**{k: conv[kinds[k]](v) for k, v in section.items()})


@dataclass(frozen=True)
class ExecutorParams:
    """The plan executor's settings (``executor`` in ``sim.yaml``; each key's origin is commented there).

    Speeds are m/s, distances m, forces N, times s, angles deg.
    """

    speed: float
    vertical_speed: float
    clearance_z: float
    pregrasp_z: float
    press_depth: float
    press_time: float
    seat_check_tol: float
    straighten_tilt: float
    support_shift_max: float
    straighten_rounds: int
    grip_time: float
    settle_time: float
    retries: int
    grasp_check_lift: float
    grasp_check_tol: float
    seated_tol: float
    seat_force: float
    press_force_max: float
    engage_force: float
    grasp_width_tol: float
    press_centre_tol: float
    centre_squeeze: bool
    centre_force: float
    pick_margin: float
    held_creep: float
    held_looks: int
    held_looks_between: int
    held_look_dt: float
    neighbour_clearance: float
    moved_tol: float
    search_high: float
    search_step: float
    search_fine: float
    search_tries: int
    assumed_pose_bias: float
    assumed_pose_jitter: float


_DEFAULT: SimParams | None = None


def load_sim_params(path: str | Path | None = None) -> SimParams:
    """Load simulation parameters.

    Args:
        path: A YAML file shaped like ``wbm_gen/data/sim.yaml``; None for the shipped one.

    Raises:
        LoadError: the file cannot be read.
        ProfileError: a section or key is missing or unknown, or a value is not of the shipped
            kind (a finite number, >= 0 for scalars; a bool; a string; a list of as many finite
            numbers; a per-type mapping of them), located by file, line and ``$.section.key``.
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
    if path is not None:
        _check_values(doc, src, load_sim_params().data)
    params = SimParams(data, src)
    if path is None:
        _DEFAULT = params
    return params


def _check_values(doc: Document, src: str, shipped: Mapping[str, Mapping[str, Any]]) -> None:
    """Check a user's file against the shipped parameters, so a bad value fails here, not mid-simulation."""

    def fail(message: str, where: str, hint: str | None = None) -> ProfileError:
        return ProfileError(message, file=src, path=where, line=doc.line_of(where), hint=hint)

    unknown = sorted(set(doc.data) - set(_SECTIONS), key=str)
    if unknown:
        raise fail(f"unknown section(s) {', '.join(map(str, unknown))}", "$", hint=f"known: {', '.join(_SECTIONS)}")
    for section in _SECTIONS:
        ref, mine, sec_where = shipped[section], doc.data[section], child_path("$", section)
        extra = sorted(set(mine) - set(ref), key=str)
        if extra:
            raise fail(f"unknown key(s) {', '.join(map(str, extra))}", sec_where, hint=f"known: {', '.join(ref)}")
        lacking = [k for k in ref if k not in mine]
        if lacking:
            raise fail(f"missing key(s) {', '.join(lacking)}", sec_where, hint="start from the shipped wbm_gen/data/sim.yaml")
        for key, want in ref.items():
            _check_value((section, key), want, mine[key], child_path(sec_where, key), fail)


def _check_value(name: tuple[str, str], want: Any, v: Any, where: str, fail) -> None:
    if isinstance(want, bool):
        if not isinstance(v, bool):
            raise fail("must be true or false", where)
    elif isinstance(want, str):
        if not isinstance(v, str):
            raise fail("must be a string", where)
    elif isinstance(want, list):
        if not (isinstance(v, list) and len(v) == len(want) and all(is_finite_number(c) for c in v)):
            raise fail(f"must be a list of {len(want)} finite numbers", where)
    elif isinstance(want, dict):  # one number, or per brick type (and 'default'): a profile may name other types
        if not isinstance(v, dict):
            v = {None: v}
        if not v:
            raise fail("must be a number or a mapping of brick type to a number", where)
        for k, c in v.items():
            if not (is_finite_number(c) and c >= 0):
                raise fail("must be a finite number >= 0", where if k is None else child_path(where, k))
    elif not is_finite_number(v) or v < 0:
        raise fail("must be a finite number >= 0", where)
    elif name in _INTEGER and not isinstance(v, int):
        raise fail("must be an integer", where)
    elif name in _POSITIVE and v <= 0:
        raise fail("must be > 0", where)
    elif v < _MINIMUM.get(name, 0):
        raise fail(f"must be >= {_MINIMUM[name]}", where)
    if name in _CHOICES and v not in _CHOICES[name]:
        raise fail(f"must be one of {', '.join(map(str, _CHOICES[name]))}", where)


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


@dataclass(frozen=True)
class ControllerParams:
    """The arm's 20 Hz delta-pose controller (``controller`` in ``sim.yaml``): robosuite's OSC_POSE scales and rate,
    the IK's settings, the move tolerances. Lengths m, angles rad, gains N m/rad."""

    control_hz: float
    max_dpos: float
    max_drot: float
    ik_iterations: int
    ik_pos_tol: float
    ik_rot_tol: float
    ik_damping: float
    posture_cost: float
    limit_margin: float
    reach_tol: float
    reach_rot_tol: float
    move_pos_tol: float
    move_rot_tol: float
    move_accel: float
    move_settle: float


@dataclass(frozen=True)
class ArmParams:
    """The Panda as the real robot is (``arm`` in ``sim.yaml``): the interface's limits per joint (rad, s, N m) and in
    Cartesian space (velocity, acceleration, jerk), the grasp force (continuous, peak N), the joint impedance (N m/rad)
    and damping ratio, the identified joint friction (Gaz et al. 2019), the drives' reflected inertia (kg m^2)."""

    max_joint_velocity: tuple[float, ...]
    max_joint_acceleration: tuple[float, ...]
    max_joint_jerk: tuple[float, ...]
    max_joint_torque: tuple[float, ...]
    max_torque_rate: float
    max_translation: tuple[float, ...]
    max_rotation: tuple[float, ...]
    max_grasp_force: tuple[float, ...]
    limit_fraction: float
    joint_stiffness: tuple[float, ...]
    damping_ratio: float
    friction_p1: tuple[float, ...]
    friction_p2: tuple[float, ...]
    friction_p3: tuple[float, ...]
    friction_fit_speed: float
    armature: tuple[float, ...]


@dataclass(frozen=True)
class GripperParams:
    """The hand and its fingers (``gripper`` in ``sim.yaml``): masses kg, lengths m, forces N, spring N/m."""

    hand_mass: float
    flange_mass: float
    finger_mass: float
    finger_length: float
    grip_force: float
    finger_kp: float
    close_speed: float
    finger_damping: float
    finger_armature: float
    pad_friction: tuple[float, ...]
    pad_solimp: tuple[float, ...]
    pad_solref: tuple[float, ...]
    weld_solref: tuple[float, ...]
    palm_height: float


@dataclass(frozen=True)
class EventsParams:
    """The runner's event monitor (``events`` in ``sim.yaml``)."""

    max_speed: float
    check_every: int
    merge_gap: float


@dataclass(frozen=True)
class EnvParams:
    """The Gymnasium environment (``env`` in ``sim.yaml``).

    Attributes:
        perception_hz: Rate (Hz) of the state observation's brick poses.
        success_settle: Time (s) the target must stay built, the robot clear, before an episode ends as a success.
    """

    perception_hz: float
    success_settle: float


@dataclass(frozen=True)
class PerceptionParams:
    """The camera perception's sensors and segmentation (``perception`` in ``sim.yaml``; origins commented there).

    Lengths m, angles deg; ``width``, ``height`` and ``min_pixels`` in pixels.
    """

    width: int
    height: int
    vfov: float
    baseline: float
    subpixel: float
    depth_unit: float
    disparity_search: float
    max_range: float
    wrist_baseline: float
    wrist_max_range: float
    wrist_depth_unit: float
    edge_jump: float
    mount_height: float
    mount_xy: tuple[float, ...]
    calibration_mm: float
    calibration_deg: float
    min_pixels: int
    min_saturation: float
    hue_tolerance: float
    above_support: float
