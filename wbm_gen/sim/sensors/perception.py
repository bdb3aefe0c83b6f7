"""Perception: the only way an executor learns where bricks are.

``observe(names | None) -> {name: Observed(pos, yaw, tilt)}``, in the perception's own terms:
``pos`` the footprint centre on the bottom face (m), ``yaw`` the heading of the brick's x axis
(deg), ``tilt`` the angle of its up axis from vertical (deg). Two implementations:

- ``oracle``: the simulator's exact pose (and the run output says so);
- ``noisy``: the exact pose with seeded Gaussian errors per observation, independent draws for
  x and y (``pose_noise_mm`` each) and yaw (``yaw_noise_deg``); height and tilt stay exact. It
  perturbs what it reports, never the simulation. Its numpy Generator comes from
  ``SeedSequence([seed, crc32(task key)])``, so a run is reproducible and tasks draw apart.

Only this module (and the runner's event monitor) reads brick poses from the simulator.
"""

from __future__ import annotations

import zlib
from typing import Iterable, NamedTuple

import numpy as np

from ...model.errors import UsageError
from ...model.rotation import tilt_of_quat, yaw_of_quat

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


def perception_rng(seed: int | None, key: str) -> np.random.Generator:
    """The Generator of a task's perception: ``SeedSequence([seed or 0, crc32(key)])`` (crc32: str hashes vary by process)."""
    return np.random.default_rng(np.random.SeedSequence([0 if seed is None else int(seed),
                                                         zlib.crc32(key.encode("utf-8"))]))


def make_perception(kind: str, scene, *, seed: int | None = None, key: str = "", pose_noise_mm: float = 1.0,
                    yaw_noise_deg: float = 1.0) -> Perception:
    """A perception of ``kind`` (``oracle`` | ``noisy``) on ``scene``.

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
    return NoisyPerception(scene, perception_rng(seed, key), pose_noise_mm, yaw_noise_deg)
