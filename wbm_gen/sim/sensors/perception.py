"""Perception: the only way an executor learns where bricks are.

``observe(names | None) -> {name: Observed(pos, yaw, tilt, confidence)}``, in the perception's own terms:
``pos`` the footprint centre on the bottom face (m), ``yaw`` the heading of the brick's x axis (deg), ``tilt``
the angle of its up axis from vertical (deg). A brick the perception cannot see is left out. Kinds:

- ``oracle``: the simulator's exact pose (and the run output says so);
- ``noisy``: a pose estimator's errors (:class:`NoisyPerception`): a **bias per brick** drawn when the brick comes
  to rest in a new place and kept until it moves again (so many looks at a still brick give the biased pose, as
  a real estimator's do), plus a smaller **jitter** drawn afresh per look. A brick in the closed hand is not seen
  by the fixed cameras, only by the wrist camera, with a bias of its own drawn at the grasp. Height and tilt stay
  exact. Its numpy Generator is the episode seed's perception stream
  (:func:`wbm_gen.runtime.seeds.perception_generator`), so a run is reproducible, tasks draw apart, and
  ``wbm-gen run --seed S`` draws what episode 0 of ``wbm-gen eval --seed S`` draws;
- ``camera``: poses estimated from rendered RGB-D images (:mod:`.camera_perception`).

Every perception also keeps, as a labelled diagnostic never used to decide, the error of each pose it reported
against the truth (:attr:`Perception.errors`), and its first full report (:attr:`Perception.first`: the
perceived initial layout, which the scorer measures). Only this package (and the runner's event monitor) reads
brick poses from the simulator.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Iterable, NamedTuple

import numpy as np

from ...model.errors import UsageError
from ...model.rotation import tilt_of_quat, yaw_of_quat
from ...runtime.seeds import perception_generator

ORACLE, NOISY, CAMERA = "oracle", "noisy", "camera"
KINDS = (ORACLE, NOISY, CAMERA)
#: The noisy perception's defaults (mm, deg): a 6D pose estimator's error is mostly a bias per object and
#: viewpoint (FoundationPose-class estimators: about a millimetre and a degree on table-top objects), plus a
#: smaller per-frame jitter. Issue 19's figures; ``--pose-bias-mm`` etc. set them.
NOISY_DEFAULTS = {"bias_mm": 1.0, "yaw_bias_deg": 1.0, "jitter_mm": 0.3, "yaw_jitter_deg": 0.3}
#: A brick whose true pose moved this far (m, 3D; deg of yaw) from where its bias was drawn is somewhere new:
#: the estimator sees it afresh and its bias is drawn again (a seated brick went down a stud height).
MOVED_M, MOVED_DEG = 0.001, 1.0


class Observed(NamedTuple):
    """One brick as perceived: position (m), yaw (deg), tilt from vertical (deg), confidence in [0, 1]."""

    pos: np.ndarray
    yaw: float
    tilt: float
    confidence: float = 1.0


@dataclass(frozen=True)
class PerceptionSpec:
    """Which perception, and its error model (mm per planar axis, deg of yaw; all 0 for ``oracle``).

    Build it with :func:`perception_spec`, which checks the values and fills the noisy defaults.
    """

    kind: str = ORACLE
    bias_mm: float = 0.0
    yaw_bias_deg: float = 0.0
    jitter_mm: float = 0.0
    yaw_jitter_deg: float = 0.0

    def to_dict(self) -> dict:
        """The spec as the run record and the results keep it (``name`` for the kind)."""
        d = asdict(self)
        d["name"] = d.pop("kind")
        return d


def _number(label: str, v, flag: str) -> float:
    if not (isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and 0 <= v <= 100):
        raise UsageError(f"the {label} must be a finite number in [0, 100], got {v!r}", hint=f"set {flag}")
    return float(v)


def perception_spec(kind: str | PerceptionSpec = ORACLE, *, bias_mm: float | None = None,
                    yaw_bias_deg: float | None = None, jitter_mm: float | None = None,
                    yaw_jitter_deg: float | None = None) -> PerceptionSpec:
    """A checked :class:`PerceptionSpec`: ``noisy`` takes :data:`NOISY_DEFAULTS` for what is not given.

    Args:
        kind: ``oracle`` | ``noisy`` | ``camera``, or a spec (returned as it is when nothing else is given).
        bias_mm, yaw_bias_deg: The noisy perception's per-brick bias, standard deviation per planar axis (mm)
            and of the yaw (deg).
        jitter_mm, yaw_jitter_deg: Its per-look jitter, likewise.

    Raises:
        UsageError: an unknown kind, an error given for a perception without that model, a value that is not a
            finite number in [0, 100].
    """
    given = {"bias_mm": bias_mm, "yaw_bias_deg": yaw_bias_deg, "jitter_mm": jitter_mm,
             "yaw_jitter_deg": yaw_jitter_deg}
    if isinstance(kind, PerceptionSpec):
        if any(v is not None for v in given.values()):
            raise UsageError("give either a perception spec or its errors, not both")
        return perception_spec(kind.kind, **{k: getattr(kind, k) for k in given})
    if kind not in KINDS:
        raise UsageError(f"perception must be one of {', '.join(KINDS)}, not {kind!r}")
    if kind != NOISY:
        if any(v for v in given.values()):
            raise UsageError(f"a bias or jitter sets the noisy perception's errors, not the {kind} one's: add "
                             "--perception noisy (perception='noisy')")
        return PerceptionSpec(kind)
    flags = {"bias_mm": "--pose-bias-mm", "yaw_bias_deg": "--yaw-bias-deg", "jitter_mm": "--pose-jitter-mm",
             "yaw_jitter_deg": "--yaw-jitter-deg"}
    values = {k: _number(k.replace("_", " "), NOISY_DEFAULTS[k] if v is None else v, flags[k])
              for k, v in given.items()}
    return PerceptionSpec(NOISY, **values)


class Perception:
    """Exact brick poses read from the simulator (``oracle``).

    Args:
        scene: The simulated scene (a :class:`wbm_gen.sim.world.scene.Scene`).
    """

    name = ORACLE

    def __init__(self, scene):
        self._scene = scene
        #: Observations made so far (one per ``observe`` call).
        self.count = 0
        #: Diagnostic only, never used to decide: (planar error m, yaw error deg) of every pose reported.
        self.errors: list[tuple[float, float]] = []
        #: The first report of every brick in view (the perceived initial layout), None before it.
        self.first: dict[str, Observed] | None = None

    @property
    def names(self) -> list[str]:
        """The bricks the perception knows of (every brick of the scene)."""
        return list(self._scene.bricks)

    def _true(self, name: str) -> Observed:
        pos, q = self._scene.brick_pose(name)
        return Observed(np.asarray(pos, float), float(yaw_of_quat(q)), float(tilt_of_quat(q)))

    def observe(self, names: Iterable[str] | None = None) -> dict[str, Observed]:
        """Observe ``names`` (default every brick) now; a brick out of sight is left out.

        Raises:
            UsageError: a name is not a brick of the scene.
        """
        want = self.names if names is None else list(names)
        unknown = [n for n in want if n not in self._scene.bricks]
        if unknown:
            raise UsageError(f"no brick named {', '.join(map(repr, unknown))} in view")
        self.count += 1
        seen = self._estimate(want)
        self._diagnose(seen)
        if names is None and self.first is None:
            self.first = dict(seen)
        return seen

    def _estimate(self, names: list[str]) -> dict[str, Observed]:
        return {n: self._true(n) for n in names}

    def _diagnose(self, seen: dict[str, Observed]) -> None:
        """Record each report's error against the truth (a diagnostic: nothing decides from it)."""
        for n, o in seen.items():
            t = self._true(n)
            dyaw = abs((o.yaw - t.yaw + 45.0) % 90.0 - 45.0)  # modulo a quarter turn: every brick's symmetry divides it
            self.errors.append((float(np.hypot(*(o.pos[:2] - t.pos[:2]))), float(dyaw)))

    def describe(self) -> dict:
        """What the run record says about this perception."""
        return {**PerceptionSpec(ORACLE).to_dict(), "note": "oracle: exact brick poses read from the simulator"}


class NoisyPerception(Perception):
    """A pose estimator's errors: a per-brick bias held while the brick stays put, plus per-look jitter.

    Args:
        scene: The simulated scene.
        rng: The numpy Generator all draws come from.
        spec: The errors (:class:`PerceptionSpec`, kind ``noisy``).
    """

    name = NOISY

    def __init__(self, scene, rng: np.random.Generator, spec: PerceptionSpec):
        super().__init__(scene)
        self.rng = rng
        self.spec = spec
        self._bias_sd = np.array([spec.bias_mm / 1000.0, spec.bias_mm / 1000.0, spec.yaw_bias_deg])
        self._jitter_sd = np.array([spec.jitter_mm / 1000.0, spec.jitter_mm / 1000.0, spec.yaw_jitter_deg])
        #: name -> (the true (x, y, z, yaw) its bias was drawn at, the bias (dx, dy, dyaw)), per camera kind
        self._fixed: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        self._wrist: dict[str, np.ndarray] = {}

    def _draw(self, sd: np.ndarray) -> np.ndarray:
        return self.rng.normal(0.0, 1.0, 3) * sd

    def _bias(self, name: str, true: Observed, held: bool) -> np.ndarray:
        """The bias of the camera that sees ``name`` now: the wrist camera's while it is held, drawn at the grasp;
        else the fixed cameras', drawn again when the brick is somewhere new."""
        if held:
            if name not in self._wrist:
                self._wrist[name] = self._draw(self._bias_sd)
            return self._wrist[name]
        self._wrist.pop(name, None)
        here = np.array([*true.pos, true.yaw])
        anchor = self._fixed.get(name)
        if (anchor is None or np.linalg.norm(here[:3] - anchor[0][:3]) > MOVED_M
                or abs(here[3] - anchor[0][3]) > MOVED_DEG):
            anchor = self._fixed[name] = (here, self._draw(self._bias_sd))
        return anchor[1]

    def _estimate(self, names: list[str]) -> dict[str, Observed]:
        held = set(self._scene.held_bricks())
        out = {}
        for n in names:
            true = self._true(n)
            e = self._bias(n, true, n in held) + self._draw(self._jitter_sd)
            out[n] = Observed(true.pos + np.array([e[0], e[1], 0.0]), true.yaw + float(e[2]), true.tilt)
        return out

    def describe(self) -> dict:
        s = self.spec
        return {**s.to_dict(),
                "note": (f"noisy: a per-brick bias ({s.bias_mm:g} mm per axis, {s.yaw_bias_deg:g} deg) held while a "
                         f"brick stays put, plus per-look jitter ({s.jitter_mm:g} mm, {s.yaw_jitter_deg:g} deg); a "
                         "held brick seen by the wrist camera only, with its own bias")}


class AssumedNoise(NamedTuple):
    """The perception errors an executor is told to assume (m per planar axis): a bias that does not average
    away and a per-look jitter that does. Never the perception's true ones: a robot knows only what its camera
    was calibrated to do."""

    bias: float = 0.0
    jitter: float = 0.0

    @property
    def exact(self) -> bool:
        """Whether the looks are taken as exact (then one look is as good as many)."""
        return self.bias == 0.0 and self.jitter == 0.0

    def of_mean(self, looks: int) -> float:
        """Standard deviation (m, per axis) of the mean of ``looks`` looks at a still brick."""
        return math.hypot(self.bias, self.jitter / math.sqrt(max(1, looks)))


def assumed_noise(params, bias_mm: float | None = None, jitter_mm: float | None = None) -> AssumedNoise:
    """The :class:`AssumedNoise` an executor is configured with: ``bias_mm`` / ``jitter_mm`` (mm), else the
    parameters' ``executor.assumed_pose_bias`` / ``assumed_pose_jitter`` (m).

    Raises:
        UsageError: not a finite number in [0, 100] mm.
    """
    e = params.executor_params
    bias = e.assumed_pose_bias if bias_mm is None else _number("assumed pose bias (mm)", bias_mm,
                                                               "--assumed-bias-mm") / 1000.0
    jitter = e.assumed_pose_jitter if jitter_mm is None else _number("assumed pose jitter (mm)", jitter_mm,
                                                                     "--assumed-jitter-mm") / 1000.0
    return AssumedNoise(float(bias), float(jitter))


def make_perception(spec: str | PerceptionSpec, scene, *, seed: int | None = None) -> Perception:
    """The perception ``spec`` describes (a kind name takes its defaults) on ``scene``; a noisy or camera one
    draws from the episode seed ``seed``'s perception stream (:func:`wbm_gen.runtime.seeds.perception_generator`;
    None counts as 0).

    Raises:
        UsageError: an unknown kind or a bad error value (:func:`perception_spec`).
    """
    spec = perception_spec(spec)
    if spec.kind == ORACLE:
        return Perception(scene)
    rng = perception_generator(0 if seed is None else seed)
    if spec.kind == NOISY:
        return NoisyPerception(scene, rng, spec)
    from .camera_perception import make_camera_perception

    return make_camera_perception(scene, rng, spec)
