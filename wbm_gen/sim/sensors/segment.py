"""Brick tops segmented in an RGB-D image: pixels by a brick colour's hue and saturation, then tops by height."""

from __future__ import annotations

import colorsys
from typing import Mapping, Sequence

import numpy as np
from scipy import ndimage

#: Depth band (m) below a brick top's highest points (its studs) that counts as its top: the stud height plus this,
#: four times the D415's depth RMS at 0.9 m (1.8 mm), so the noise does not cut the top face into pieces.
TOP_BAND = 0.007


def rgb_to_hsv(rgb: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Hue (deg), saturation and value (0..1) of an (..., 3) uint8 or 0..1 float RGB array."""
    c = np.asarray(rgb, float)
    if np.asarray(rgb).dtype == np.uint8:
        c = c / 255.0
    r, g, b = c[..., 0], c[..., 1], c[..., 2]
    mx, mn = c.max(-1), c.min(-1)
    d = mx - mn
    safe = np.where(d > 0, d, 1.0)
    h = np.where(mx == r, (g - b) / safe % 6, np.where(mx == g, (b - r) / safe + 2, (r - g) / safe + 4)) * 60.0
    h = np.where(d > 0, h, 0.0)
    s = np.where(mx > 0, d / np.where(mx > 0, mx, 1.0), 0.0)
    return h, s, mx


def colour_hues(colors: Mapping[str, Sequence[float]]) -> dict[str, float]:
    """The hue (deg) of each named RGBA colour (a brick's rendered hue: lighting scales its channels alike)."""
    return {name: colorsys.rgb_to_hsv(*rgba[:3])[0] * 360.0 for name, rgba in colors.items()}


def colour_masks(rgb: np.ndarray, hues: Mapping[str, float], min_saturation: float, hue_tolerance: float,
                 where: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Per colour name, the (H, W) bool pixels of that hue (within ``hue_tolerance`` deg, nearest of the colours)
    and saturated enough: the table, plates, floor and robot are greyer than any brick. Only pixels of ``where``
    (default all) are classified."""
    rgb = np.asarray(rgb)
    where = np.ones(rgb.shape[:2], bool) if where is None else where
    h, s, v = rgb_to_hsv(rgb[where])
    names = list(hues)
    dist = np.stack([np.abs((h - hues[n] + 180.0) % 360.0 - 180.0) for n in names])
    nearest = np.argmin(dist, axis=0)
    ok = (s >= min_saturation) & (v >= 0.15)
    out = {}
    for k, n in enumerate(names):
        m = np.zeros(rgb.shape[:2], bool)
        m[where] = ok & (nearest == k) & (dist[k] <= hue_tolerance)
        out[n] = m
    return out


def top_segments(points: np.ndarray, mask: np.ndarray, min_pixels: int, stud_height: float,
                 layer_height: float) -> list[np.ndarray]:
    """Split one colour's pixels into brick tops, highest first.

    Bricks of one colour can touch in the image (one stacked on another): the highest points' band (stud tops down
    to the top face and :data:`TOP_BAND` below) is taken, its connected components are tops, and everything down to
    one layer below is removed before the next band; invalid depth (0 at every discontinuity) already cuts most
    bricks apart.

    Args:
        points: (H, W, 3) world points of the image (NaN where the depth is invalid).
        mask: (H, W) bool pixels of the colour (and above their support).
        min_pixels: A top with fewer pixels is dropped.
        stud_height, layer_height: The catalog's (m).

    Returns:
        (H, W) bool masks, one per top.
    """
    z = points[..., 2]
    left = mask & np.isfinite(z)
    out: list[np.ndarray] = []
    lab, n = ndimage.label(left)
    for k in range(1, n + 1):
        comp = lab == k
        for _ in range(8):  # at most the released set's five layers, with room
            if comp.sum() < min_pixels:
                break
            # a high quantile, not the maximum: the stud tops (a quarter of a top's pixels), not their noise's tail
            top = float(np.percentile(z[comp], 95.0))
            band = comp & (z >= top - stud_height - TOP_BAND)
            blab, bn = ndimage.label(band)
            for j in range(1, bn + 1):
                piece = blab == j
                if piece.sum() >= min_pixels:
                    out.append(piece)
            # the tops just taken and their side walls, down to the studs of a brick one layer below
            comp = comp & (z < top - layer_height + TOP_BAND / 2)
    return out
