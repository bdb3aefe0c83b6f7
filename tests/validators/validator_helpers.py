"""Brick builders shared by the validator tests."""

from __future__ import annotations

from wbm_gen.model import Brick

LAYER = 0.0191
PICK_Z = 0.0495


def brick(name: str, t: str, x: float, y: float, k: int = 0, yaw: float = 0, color: str = "red") -> Brick:
    """A target brick centred at (x, y) on layer k."""
    return Brick(name, t, color, (x, y, round(k * LAYER, 4)), (0, 0, yaw))


def pick(name: str, t: str, x: float, y: float, color: str = "red", yaw: float = 0) -> Brick:
    """An initial brick lying flat in the pick area."""
    return Brick(name, t, color, (x, y, PICK_Z), (0, 0, yaw))
