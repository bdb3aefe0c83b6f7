"""Pose arithmetic of observed bricks: tilt, heading, yaw modulo symmetry."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..model.profile import WorkspaceProfile
from ..model.rotation import tilt_heading
from ..model.task import Brick


def symmetry(brick_type: str, profile: WorkspaceProfile) -> float:
    """Yaw period (deg) under which the brick looks the same: 90 for square bricks, else 180."""
    nx, ny = profile.brick_types[brick_type].studs
    return 90.0 if nx == ny else 180.0


def wrap(angle: float, period: float) -> float:
    """``angle`` reduced to [-period/2, period/2)."""
    return (angle + period / 2) % period - period / 2


@dataclass(frozen=True)
class Observed:
    """An observed brick with its orientation reduced to what scoring needs.

    Attributes:
        brick: The brick as reported.
        yaw: Heading (deg) of the brick's own x axis projected on the plane.
        tilt: Angle (deg) between the brick's up axis and world z.
        sym: Yaw symmetry period of its type (deg).
    """

    brick: Brick
    yaw: float
    tilt: float
    sym: float

    @property
    def pos(self):
        return self.brick.pos

    @classmethod
    def of(cls, brick: Brick, profile: WorkspaceProfile) -> "Observed":
        tilt, heading = tilt_heading([reduce_degrees(a) for a in brick.rotation])
        return cls(brick, heading, tilt, symmetry(brick.type, profile))


def reduce_degrees(angle: float) -> float:
    """``angle`` modulo 360, into [0, 360]: the same rotation for any magnitude, one rounding.

    ``math.radians(1e308)`` is finite, but its cosine is not the cosine of
    1e308 degrees (the conversion rounds away everything the period cares
    about). ``math.fmod`` is exact for floats and ``%`` for integers; the one
    addition (of 360 to a negative residue) rounds once, so every angle maps
    to the float nearest its true residue (which may round up to 360.0), and
    equivalent angles score identically.
    """
    if isinstance(angle, int) and not isinstance(angle, bool):
        return float(angle % 360)
    r = math.fmod(angle, 360.0)
    return (r + 360.0 if r < 0 else r) + 0.0  # + 0.0: -0.0 -> 0.0


def yaw_residual(observed_yaw: float, target_yaw: float, sym: float) -> float:
    """Signed yaw error (deg) of an observation against a target, modulo the symmetry period."""
    return wrap(observed_yaw - target_yaw, sym)


def planar_distance(a, b) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1])
