"""Rotations in the conventions the data uses, in one place.

Conventions
-----------
- ``rotation = [roll, pitch, yaw]`` in degrees means R = Rz(yaw) Ry(pitch) Rx(roll):
  fixed-axis x-y-z, scipy's ``Rotation.from_euler("xyz", ...)`` (lower case =
  extrinsic).
- Quaternions are MuJoCo's, scalar first: ``(w, x, y, z)``.
- A positive yaw turns x towards y (counter-clockwise seen from above).

The general conversions (:func:`rpy_to_quat`, :func:`quat_to_rpy`) go through
:class:`scipy.spatial.transform.Rotation`. The planar ones (:func:`rotate_xy`,
:func:`yaw_quat`, :func:`yaw_of_quat`, :func:`tilt_of_quat`, :func:`tilt_heading`) are closed forms:
they run per brick pair in the validators and per physics command in the
executor, where one scipy object per scalar would cost ~20 us each;
``tests/model/test_rotation.py`` holds them equal to scipy.
"""

from __future__ import annotations

import math
from typing import Iterable, Sequence

import numpy as np

Quat = tuple[float, float, float, float]
Vec3 = tuple[float, float, float]


def _scipy_rotation():
    from scipy.spatial.transform import Rotation  # scipy stays out of `import wbm_gen.model`

    return Rotation


def yaw_cos_sin(yaw_deg: float) -> tuple[float, float]:
    """(cos, sin) of a yaw given in degrees."""
    a = math.radians(yaw_deg)
    return math.cos(a), math.sin(a)


def rotate_xy(x: float, y: float, yaw_deg: float) -> tuple[float, float]:
    """The planar vector (x, y) turned by ``yaw_deg`` about z.

    ``rotate_xy(x, y, -yaw)`` expresses a world vector in the frame of a body at ``yaw``.
    """
    c, s = yaw_cos_sin(yaw_deg)
    return x * c - y * s, x * s + y * c


def yaw_quat(yaw_deg: float) -> Quat:
    """Quaternion (w, x, y, z) of a rotation by ``yaw_deg`` about z."""
    h = math.radians(yaw_deg) / 2
    return (math.cos(h), 0.0, 0.0, math.sin(h))


def yaw_of_quat(q: Sequence[float]) -> float:
    """Heading (deg, in (-180, 180]) of the body x axis of a unit quaternion (w, x, y, z).

    This is the yaw of :func:`quat_to_rpy` (atan2 of the rotation matrix entries
    R[1][0] and R[0][0]).
    """
    w, x, y, z = (float(c) for c in q)
    return math.degrees(math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)))


def tilt_of_quat(q: Sequence[float]) -> float:
    """Angle (deg) between the body's up axis and world z, for a unit quaternion (w, x, y, z).

    R[2][2] = 1 - 2 (x^2 + y^2) = cos(tilt), so sin(tilt / 2) = sqrt(x^2 + y^2).
    """
    return math.degrees(2 * math.asin(min(1.0, math.hypot(float(q[1]), float(q[2])))))


def tilt_heading(rpy_deg: Sequence[float]) -> tuple[float, float]:
    """(tilt, heading) in degrees of a body at ``[roll, pitch, yaw]``.

    The tilt is the angle between the body's up axis and world z (acos R[2][2]);
    the heading is that of the body's x axis projected on the plane
    (atan2(R[1][0], R[0][0])), or the yaw itself where the x axis stands vertical.
    """
    # R = Rz(yaw) Ry(pitch) Rx(roll): R[2][2] = cos(p) cos(r); R[0][0], R[1][0] = cos(y) cos(p), sin(y) cos(p)
    r, p, y = (math.radians(a) for a in rpy_deg)
    cz = max(-1.0, min(1.0, math.cos(p) * math.cos(r)))
    tilt = math.degrees(math.acos(cz))
    r00, r10 = math.cos(y) * math.cos(p), math.sin(y) * math.cos(p)
    heading = math.degrees(math.atan2(r10, r00)) if abs(math.cos(p)) > 1e-9 else math.degrees(y)
    return tilt, heading


def rotation_angle(R: Sequence[Sequence[float]], target: Sequence[Sequence[float]]) -> float:
    """Angle (rad) of the rotation taking rotation matrix ``target`` to ``R`` (acos((tr(target^T R) - 1) / 2))."""
    # tr(target^T R) is the sum of the elementwise product (np.add.reduce is np.sum's reduction without its
    # Python-level dispatch: the arm's IK calls this at every step of every solve)
    tr = float(np.add.reduce(np.asarray(target, dtype=float) * np.asarray(R, dtype=float), axis=None))
    return math.acos(max(-1.0, min(1.0, (tr - 1.0) / 2.0)))


def rpy_to_quat(rpy_deg: Sequence[float]) -> Quat:
    """[roll, pitch, yaw] degrees -> quaternion (w, x, y, z)."""
    x, y, z, w = _scipy_rotation().from_euler("xyz", list(rpy_deg), degrees=True).as_quat()
    return (float(w), float(x), float(y), float(z))


def quat_to_rpy(q: Iterable[float]) -> Vec3:
    """Quaternion (w, x, y, z), any non-zero finite magnitude -> (roll, pitch, yaw) degrees,
    R = Rz(yaw) Ry(pitch) Rx(roll).

    The components (ints of any size or finite floats) are first divided by the largest
    magnitude among them, exactly (as fractions, then rounded once), so neither a huge
    quaternion (``w * w`` overflows to inf) nor a tiny or subnormal one (the squares vanish)
    loses its rotation. Roll and yaw lie in [-180, 180], pitch in [-90, 90]. At pitch +-90
    (gimbal lock) only roll - yaw (or roll + yaw) is determined; scipy then sets the yaw to 0.

    Raises:
        ValueError: every component is zero, or one is not finite.
    """
    import warnings
    from fractions import Fraction

    try:
        fr = [Fraction(c) for c in q]
    except (ValueError, OverflowError, TypeError):
        raise ValueError("quaternion components must be finite numbers") from None
    m = max((abs(c) for c in fr), default=0)
    if m == 0:
        raise ValueError("quaternion has zero norm")
    w, x, y, z = (float(c / m) for c in fr)  # the largest is now +-1: no square overflows or vanishes
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # scipy's gimbal-lock warning: the result is still a valid R
        roll, pitch, yaw = _scipy_rotation().from_quat([x, y, z, w]).as_euler("xyz", degrees=True)
    return (float(roll), float(pitch), float(yaw))


__all__ = ["quat_to_rpy", "rotate_xy", "rotation_angle", "rpy_to_quat", "tilt_heading", "tilt_of_quat", "yaw_cos_sin", "yaw_of_quat", "yaw_quat"]
