"""Offscreen pictures of scenes (MuJoCo renderer; set ``MUJOCO_GL=egl`` or ``osmesa`` when there is no display)."""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np

from ...model.errors import SimError
from .scene import Scene, import_mujoco


def render_image(scene: Scene, camera: str = "external", width: int | None = None,
                 height: int | None = None) -> np.ndarray:
    """An RGB image (H, W, 3) uint8 of the scene's current state from a named camera.

    Raises:
        SimError: no OpenGL backend could be created (set MUJOCO_GL=egl or osmesa).
    """
    mj = import_mujoco()
    r = scene.params.render
    w, h = int(width or r["width"]), int(height or r["height"])
    mj.mj_forward(scene.model, scene.data)
    try:
        renderer = mj.Renderer(scene.model, height=h, width=w)
    except Exception as exc:  # the GL context is created here; say what to set
        raise SimError(f"cannot create an OpenGL context ({exc}); set MUJOCO_GL=egl or MUJOCO_GL=osmesa "
                           f"before starting Python") from None
    try:
        renderer.update_scene(scene.data, camera=camera)
        return renderer.render().copy()
    finally:
        renderer.close()  # osmesa prints a ctypes error at exit if the renderer is left open


def png_bytes(image: np.ndarray) -> bytes:
    """PNG encoding of an RGB uint8 image (no imaging library needed)."""
    h, w, _ = image.shape
    raw = b"".join(b"\x00" + image[y].astype(np.uint8).tobytes() for y in range(h))

    def chunk(tag: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def side_by_side(images: list[np.ndarray], gap: int = 4) -> np.ndarray:
    """Images of equal height joined left to right with a white gap."""
    h = images[0].shape[0]
    parts = []
    for k, im in enumerate(images):
        if k:
            parts.append(np.full((h, gap, 3), 255, np.uint8))
        parts.append(im)
    return np.concatenate(parts, axis=1)


def write_png(path: str | Path, image: np.ndarray, force: bool = False) -> None:
    """Write ``image`` as a PNG atomically.

    Raises:
        OutputExistsError: ``path`` exists and ``force`` is False.
    """
    from ...model.io import write_atomic

    write_atomic(path, png_bytes(image), force=force)
