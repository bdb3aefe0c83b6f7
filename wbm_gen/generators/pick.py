"""Lay out the initial pick area the way the release does: jittered slots, shuffled bricks."""

from __future__ import annotations

import numpy as np

from ..model.errors import UsageError
from ..model.task import Brick
from .params import PickSlots


def pick_layout(rng: np.random.Generator, blocks: list[Brick], slots: PickSlots, z: float) -> list[Brick]:
    """Initial bricks for ``blocks``: the first n slots row by row, bricks in random order.

    Each brick keeps its name, type and colour, lies flat at ``z`` with yaw
    ``slots.yaw``, and is jittered uniformly by up to ``slots.jitter`` per axis.

    Raises:
        UsageError: more bricks than slots.
    """
    n = len(blocks)
    if n > slots.capacity:
        raise UsageError(f"{n} bricks do not fit the {slots.capacity} pick slots of the profile")
    order = rng.permutation(n)
    out = []
    for k, idx in enumerate(order):
        col, row = k % slots.grid[0], k // slots.grid[0]
        jx, jy = rng.uniform(-slots.jitter, slots.jitter, size=2)
        x = round(float(slots.origin[0] + col * slots.step[0] + jx), slots.decimals) + 0.0
        y = round(float(slots.origin[1] + row * slots.step[1] + jy), slots.decimals) + 0.0
        b = blocks[int(idx)]
        out.append(Brick(b.name, b.type, b.color, (x, y, z), (0, 0, slots.yaw)))
    return out
