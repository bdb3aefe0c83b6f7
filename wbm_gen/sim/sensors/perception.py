"""Perception: the only way an executor learns where bricks are.

``observe(names | None) -> {name: Observed(pos, yaw, tilt)}``, in the perception's own terms:
``pos`` the footprint centre on the bottom face (m), ``yaw`` the heading of the brick's x axis
(deg), ``tilt`` the angle of its up axis from vertical (deg). Two implementations:

- ``oracle``: the simulator's exact pose (and the run output says so);
- ``noisy``: the exact pose with seeded Gaussian errors per observation, independent draws for
  x and y (``pose_noise_mm`` each) and yaw (``yaw_noise_deg``); height and tilt stay exact. It
  perturbs what it reports, never the simulation. Its numpy Generator is the episode seed's perception
  stream (:func:`wbm_gen.runtime.seeds.perception_generator`), so a run is reproducible, tasks draw apart,
  and ``wbm-gen run --seed S`` draws what episode 0 of ``wbm-gen eval --seed S`` draws.

Only this module (and the runner's event monitor) reads brick poses from the simulator.
"""

from __future__ import annotations

import math
from typing import Iterable, NamedTuple

import numpy as np

from ...model.errors import UsageError
from ...model.rotation import tilt_of_quat, yaw_of_quat
from ...runtime.seeds import perception_generator

ORACLE, NOISY = "oracle", "noisy"
KINDS = (ORACLE, NOISY)


class Observed(NamedTuple):
    """One brick as perceived: position (m), yaw (deg), tilt from vertical (deg)."""

    pos: np.ndarray
    yaw: float
    tilt: float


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

    @property
    def names(self) -> list[str]:
        """The bricks in view (every brick of the scene)."""
        return list(self._scene.bricks)

    def _true(self, name: str) -> Observed:
        pos, q = self._scene.brick_pose(name)
        return Observed(np.asarray(pos, float), float(yaw_of_quat(q)), float(tilt_of_quat(q)))

    def observe(self, names: Iterable[str] | None = None) -> dict[str, Observed]:
        """Observe ``names`` (default every brick in view) now.

        Raises:
            UsageError: a name is not in view.
        """
        want = self.names if names is None else list(names)
        unknown = [n for n in want if n not in self._scene.bricks]
        if unknown:
            raise UsageError(f"no brick named {', '.join(map(repr, unknown))} in view")
        self.count += 1
        return {n: self._report(self._true(n)) for n in want}

    def _report(self, true: Observed) -> Observed:
        return true

    def describe(self) -> dict:
        """What the run record says about this perception."""
        return {"name": self.name, "pose_noise_mm": 0.0, "yaw_noise_deg": 0.0,
                "note": "oracle: exact brick poses read from the simulator"}


class NoisyPerception(Perception):
    """The oracle's poses with seeded Gaussian planar and yaw errors, drawn afresh per observation.

    Args:
        scene: The simulated scene.
        rng: The numpy Generator all draws come from.
        pose_noise_mm: Standard deviation of the x and of the y error (mm, each axis).
        yaw_noise_deg: Standard deviation of the yaw error (deg).
    """

    name = NOISY

    def __init__(self, scene, rng: np.random.Generator, pose_noise_mm: float, yaw_noise_deg: float):
        super().__init__(scene)
        self.rng = rng
        self.pose_sigma = float(pose_noise_mm) / 1000.0
        self.yaw_sigma = float(yaw_noise_deg)

    def _report(self, true: Observed) -> Observed:
        dx, dy = self.rng.normal(0.0, self.pose_sigma, 2) if self.pose_sigma > 0 else (0.0, 0.0)
        dyaw = float(self.rng.normal(0.0, self.yaw_sigma)) if self.yaw_sigma > 0 else 0.0
        pos = true.pos + np.array([dx, dy, 0.0])
        return Observed(pos, true.yaw + dyaw, true.tilt)

    def describe(self) -> dict:
        return {"name": self.name, "pose_noise_mm": self.pose_sigma * 1000.0, "yaw_noise_deg": self.yaw_sigma,
                "note": "noisy: exact poses plus seeded Gaussian x, y and yaw errors, drawn per observation"}


def check_perception(perception: str, pose_noise_mm: float | None, yaw_noise_deg: float | None) -> tuple[float, float]:
    """The (pose mm, yaw deg) noise of a perception choice: 1 / 1 for ``noisy`` unless given, 0 / 0 for ``oracle``.

    Raises:
        UsageError: unknown perception, noise given for ``oracle``, or a noise that is not a finite number >= 0.
    """
    if perception not in KINDS:
        raise UsageError(f"perception must be one of {', '.join(KINDS)}, not {perception!r}")
    if perception == ORACLE:
        if pose_noise_mm or yaw_noise_deg:
            raise UsageError("a pose or yaw noise needs the noisy perception: add --perception noisy "
                             "(perception='noisy')")
        return 0.0, 0.0
    out = []
    for label, v in (("pose noise (mm)", pose_noise_mm), ("yaw noise (deg)", yaw_noise_deg)):
        v = 1.0 if v is None else v
        if not (isinstance(v, (int, float)) and math.isfinite(v) and 0 <= v <= 100):
            raise UsageError(f"{label} must be a finite number in [0, 100], got {v!r}")
        out.append(float(v))
    return out[0], out[1]


def assumed_sigma(assumed_noise_mm: float | None, params) -> float:
    """The planar perception noise (m per axis) an executor is told to assume: ``assumed_noise_mm`` (mm), or the
    parameters' ``executor.assumed_pose_sigma`` when None. Never the perception's true noise: a robot does not
    know its camera's error, only what it was calibrated to expect.

    Raises:
        UsageError: not a finite number in [0, 100] mm.
    """
    if assumed_noise_mm is None:
        return float(params.executor_params.assumed_pose_sigma)
    v = assumed_noise_mm
    if not (isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and 0 <= v <= 100):
        raise UsageError(f"the assumed pose noise (mm) must be a finite number in [0, 100], got {v!r}",
                         hint="--assumed-noise-mm takes the executor's assumed standard deviation per axis, in mm")
    return float(v) / 1000.0


def make_perception(kind: str, scene, *, seed: int | None = None, pose_noise_mm: float = 1.0,
                    yaw_noise_deg: float = 1.0) -> Perception:
    """A perception of ``kind`` (``oracle`` | ``noisy``) on ``scene``; a noisy one draws from the episode seed
    ``seed``'s perception stream (:func:`wbm_gen.runtime.seeds.perception_generator`; None counts as 0).

    Raises:
        UsageError: unknown kind, or a negative or non-finite noise.
    """
    if kind == ORACLE:
        return Perception(scene)
    if kind != NOISY:
        raise UsageError(f"perception must be one of {', '.join(KINDS)}, not {kind!r}")
    for label, v in (("pose_noise_mm", pose_noise_mm), ("yaw_noise_deg", yaw_noise_deg)):
        if not (np.isfinite(v) and v >= 0):
            raise UsageError(f"{label} must be a finite number >= 0, got {v!r}")
    return NoisyPerception(scene, perception_generator(0 if seed is None else seed), pose_noise_mm, yaw_noise_deg)
