"""An RGB-D sensor model (Intel RealSense D415 / D405): intrinsics, depth noise, back-projection, calibration error."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np


@dataclass(frozen=True)
class DepthSensor:
    """A stereo depth camera as its datasheet gives it (values in ``sim.yaml``'s ``perception`` section).

    Attributes:
        name: What it models, e.g. ``RealSense D415``.
        width, height: Image size (pixels).
        vfov: Vertical field of view (deg); pixels are square.
        baseline: Stereo baseline (m).
        subpixel: Subpixel RMS of the stereo match (the datasheet's RMS depth error formula).
        depth_unit: Depth quantisation step (m; z16 at 1 mm).
        min_range, max_range: Depth outside [min_range, max_range] is invalid (m).
        edge_jump: A depth step between neighbouring pixels larger than this (m) leaves both pixels invalid.
    """

    name: str
    width: int
    height: int
    vfov: float
    baseline: float
    subpixel: float
    depth_unit: float
    min_range: float
    max_range: float
    edge_jump: float

    @property
    def intrinsics(self) -> "Intrinsics":
        """The pinhole intrinsics of this sensor."""
        return intrinsics(self.width, self.height, self.vfov)

    def depth_sigma(self, z: np.ndarray | float) -> np.ndarray | float:
        """RMS depth error (m) at depth ``z`` (m): ``z^2 * subpixel / (f_px * baseline)`` (D400 datasheet)."""
        return np.square(z) * self.subpixel / (self.intrinsics.fx * self.baseline)


def min_z(width: int, height: int, vfov: float, baseline: float, disparity_search: float) -> float:
    """A stereo camera's minimum depth (m): ``f_px * baseline / disparity_search`` (D400 datasheet: the nearest
    depth the matcher's disparity search reaches, so it shrinks with the resolution)."""
    return intrinsics(width, height, vfov).fx * baseline / disparity_search


def overhead_sensor(pp) -> DepthSensor:
    """The overhead D415 of a :class:`wbm_gen.sim.world.params.PerceptionParams`."""
    near = min_z(pp.width, pp.height, pp.vfov, pp.baseline, pp.disparity_search)
    return DepthSensor("RealSense D415", pp.width, pp.height, pp.vfov, pp.baseline, pp.subpixel, pp.depth_unit,
                       near, pp.max_range, pp.edge_jump)


def wrist_sensor(pp, vfov: float) -> DepthSensor:
    """The wrist D405 of a ``PerceptionParams``, at the wrist camera's field of view ``vfov`` (deg, the scene's)."""
    near = min_z(pp.width, pp.height, vfov, pp.wrist_baseline, pp.disparity_search)
    return DepthSensor("RealSense D405", pp.width, pp.height, vfov, pp.wrist_baseline, pp.subpixel, pp.wrist_depth_unit,
                       near, pp.wrist_max_range, pp.edge_jump)


class Intrinsics(NamedTuple):
    """Pinhole intrinsics: focal lengths and principal point (pixels), image size."""

    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int


def intrinsics(width: int, height: int, vfov: float) -> Intrinsics:
    """Square-pixel intrinsics of a ``width`` x ``height`` image with vertical field of view ``vfov`` (deg), the
    principal point at the image centre (MuJoCo's camera model: ``fovy`` is the vertical field of view)."""
    f = 0.5 * height / math.tan(math.radians(vfov) / 2)
    return Intrinsics(f, f, width / 2, height / 2, int(width), int(height))


def project(points: np.ndarray, k: Intrinsics) -> tuple[np.ndarray, np.ndarray]:
    """Pixel coordinates (u right, v down; pixel (0, 0)'s centre at (0.5, 0.5)) and depth of camera-frame points.

    The camera frame is MuJoCo's: x right, y up, looking along -z.

    Args:
        points: (N, 3) points in the camera frame (m).
        k: Intrinsics.

    Returns:
        (N, 2) pixel coordinates and (N,) depths (m, along the optical axis).
    """
    p = np.asarray(points, float).reshape(-1, 3)
    z = -p[:, 2]
    uv = np.column_stack([k.cx + k.fx * p[:, 0] / z, k.cy - k.fy * p[:, 1] / z])
    return uv, z


def back_project(depth: np.ndarray, k: Intrinsics, mask: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Camera-frame points of a depth image's valid pixels (depth > 0), at the pixel centres.

    Args:
        depth: (H, W) depth along the optical axis (m; 0 = invalid).
        k: Intrinsics.
        mask: Optional (H, W) bool: only these pixels.

    Returns:
        (N, 3) points (MuJoCo camera frame: x right, y up, -z forward) and their (N, 2) integer (row, col).
    """
    d = np.asarray(depth, float).reshape(k.height, k.width)
    keep = d > 0 if mask is None else (d > 0) & mask
    rows, cols = np.nonzero(keep)
    z = d[rows, cols]
    x = (cols + 0.5 - k.cx) * z / k.fx
    y = -(rows + 0.5 - k.cy) * z / k.fy
    return np.column_stack([x, y, -z]), np.column_stack([rows, cols])


def sensor_depth(true_depth: np.ndarray, sensor: DepthSensor, rng: np.random.Generator) -> np.ndarray:
    """The sensor's depth image of a true (rendered) one: datasheet RMS noise, invalid edges and range, 1 mm steps.

    Noise is drawn independently per pixel, Gaussian with the datasheet's RMS at the pixel's true depth (a real
    matcher's error is spatially correlated; its RMS is what the datasheet states). Pixels behind a depth
    discontinuity (a step over ``edge_jump`` to a 4-neighbour) and outside the range come out 0 (invalid), as a
    D400's z16 stream marks them; at a step only the
    farther pixel (the background a stereo pair sees with one imager only) is lost.

    Args:
        true_depth: (H, W) or (H, W, 1) true depth along the optical axis (m), e.g. MuJoCo's depth rendering.
        sensor: The sensor model.
        rng: Where the noise is drawn from.

    Returns:
        (H, W) float32 depth (m), 0 where invalid.
    """
    z = np.asarray(true_depth, float).reshape(sensor.height, sensor.width)
    edge = np.zeros(z.shape, bool)
    for axis in (0, 1):
        step = np.diff(z, axis=axis)
        lo = [slice(None), slice(None)]
        hi = [slice(None), slice(None)]
        lo[axis], hi[axis] = slice(None, -1), slice(1, None)
        # the farther pixel of a step is the one a stereo pair's second imager cannot see (its occlusion shadow)
        edge[tuple(lo)] |= step < -sensor.edge_jump
        edge[tuple(hi)] |= step > sensor.edge_jump
    noisy = z + rng.standard_normal(z.shape) * sensor.depth_sigma(z)
    out = np.round(noisy / sensor.depth_unit) * sensor.depth_unit
    bad = edge | (z < sensor.min_range) | (z > sensor.max_range) | ~np.isfinite(z)
    out[bad] = 0.0
    return out.astype(np.float32)


def rotation_about(axis: np.ndarray, deg: float) -> np.ndarray:
    """The 3x3 rotation of ``deg`` degrees about ``axis`` (Rodrigues)."""
    a = np.asarray(axis, float)
    a = a / np.linalg.norm(a)
    t = math.radians(deg)
    kx = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(t) * kx + (1 - math.cos(t)) * kx @ kx


@dataclass(frozen=True)
class CalibrationError:
    """The error of a camera's calibrated pose: the believed pose is the true one moved by ``offset`` (m, world)
    and turned by ``rotation`` (about the camera's centre)."""

    offset: np.ndarray
    rotation: np.ndarray

    @classmethod
    def draw(cls, rng: np.random.Generator, mm: float, deg: float) -> "CalibrationError":
        """An error of exactly ``mm`` millimetres and ``deg`` degrees, in uniformly random directions.

        Fixed magnitudes (not Gaussian) so the setting says how far off the calibration is.
        """
        t, r = rng.standard_normal(3), rng.standard_normal(3)
        return cls(t / np.linalg.norm(t) * mm / 1000.0, rotation_about(r, deg))

    def believed(self, pos: np.ndarray, mat: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The believed (position, 3x3 camera-to-world rotation) of a camera truly at (pos, mat)."""
        return np.asarray(pos, float) + self.offset, self.rotation @ np.asarray(mat, float).reshape(3, 3)


def to_world(points: np.ndarray, pos: np.ndarray, mat: np.ndarray) -> np.ndarray:
    """Camera-frame points in the world, for a camera at ``pos`` with camera-to-world rotation ``mat``."""
    p, m, t = np.asarray(points, float), np.asarray(mat, float).reshape(3, 3), np.asarray(pos, float)
    # column by column: a (N, 3) @ (3, 3) matmul goes through BLAS threads, ~20x slower on a busy 2-core machine
    return np.column_stack([p[:, 0] * m[i, 0] + p[:, 1] * m[i, 1] + p[:, 2] * m[i, 2] + t[i] for i in range(3)])
