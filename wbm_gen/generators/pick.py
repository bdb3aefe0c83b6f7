"""Lay out the initial pick area: the release's jittered slots, or free placement with a clearance limit."""

from __future__ import annotations

import numpy as np

from ..model.errors import UsageError
from ..model.geometry import body_corners, body_separation
from ..model.profile import WorkspaceProfile
from ..model.task import Brick
from .params import PickSlots

LAYOUTS = ("release", "free")
INITIAL_YAWS = ("zero", "random")
#: Draws per brick, and whole-layout restarts, before free placement gives up.
FREE_TRIES, FREE_RESTARTS = 400, 20


def slot_layout(rng: np.random.Generator, bricks: list[Brick], slots: PickSlots, z: float) -> list[Brick]:
    """The release's layout: the first n slots row by row, bricks in random order, jittered.

    Raises:
        UsageError: more bricks than slots.
    """
    n = len(bricks)
    if n > slots.capacity:
        raise UsageError(f"{n} bricks do not fit the {slots.capacity} pick slots of the release layout",
                         hint="use --layout free, or fewer --distractors")
    out = []
    for k, idx in enumerate(rng.permutation(n)):
        col, row = k % slots.grid[0], k // slots.grid[0]
        jx, jy = rng.uniform(-slots.jitter, slots.jitter, size=2)
        x = round(float(slots.origin[0] + col * slots.step[0] + jx), slots.decimals) + 0.0
        y = round(float(slots.origin[1] + row * slots.step[1] + jy), slots.decimals) + 0.0
        b = bricks[int(idx)]
        out.append(Brick(b.name, b.type, b.color, (x, y, z), (0, 0, slots.yaw)))
    return out


def free_layout(rng: np.random.Generator, bricks: list[Brick], profile: WorkspaceProfile, min_gap: float,
                yaw_mode: str = "zero", decimals: int = 4) -> list[Brick]:
    """Bricks anywhere in the pick area, flat, at least ``min_gap`` apart edge to edge.

    Raises:
        UsageError: the bricks cannot be placed with that clearance.
    """
    from shapely.geometry import Polygon, box
    from shapely.ops import unary_union

    area = unary_union([box(r.xmin, r.ymin, r.xmax, r.ymax) for r in profile.pick_plates])
    x0, y0, x1, y1 = area.bounds
    for _ in range(FREE_RESTARTS):
        placed: list[Brick] = []
        for idx in rng.permutation(len(bricks)):
            b = bricks[int(idx)]
            for _ in range(FREE_TRIES):
                yaw = int(rng.integers(360)) if yaw_mode == "random" else 0
                x = round(float(rng.uniform(x0, x1)), decimals) + 0.0
                y = round(float(rng.uniform(y0, y1)), decimals) + 0.0
                cand = Brick(b.name, b.type, b.color, (x, y, profile.pick_z), (0, 0, yaw))
                # the body at its yaw, and the pick_clearance check's own gap
                if area.covers(Polygon(body_corners(cand, profile))) and all(
                        body_separation(cand, o, profile) >= min_gap for o in placed):
                    placed.append(cand)
                    break
            else:
                break  # this brick found no room: start the layout again
        else:
            return placed
    raise UsageError(f"cannot lay out {len(bricks)} bricks {min_gap * 1000:.0f} mm apart in the pick area",
                     hint="use fewer --distractors, or the release layout")


def distractor_bricks(rng: np.random.Generator, k: int, profile: WorkspaceProfile) -> list[Brick]:
    """``k`` bricks that are not in the target, named ``<dims>_distractor_<j>``."""
    types = list(profile.brick_types)
    out = []
    for j in range(1, k + 1):
        t = types[int(rng.integers(len(types)))]
        c = profile.colors[int(rng.integers(len(profile.colors)))]
        out.append(Brick(f"{profile.brick_types[t].dims}_distractor_{j}", t, c, (0.0, 0.0, profile.pick_z)))
    return out


def layout(rng: np.random.Generator, blocks: list[Brick], profile: WorkspaceProfile, slots: PickSlots, *,
           mode: str = "release", initial_yaw: str = "zero", distractors: int = 0,
           min_gap: float | None = None) -> list[Brick]:
    """Initial bricks for ``blocks`` plus ``distractors`` extra ones, in the chosen layout.

    Raises:
        UsageError: unknown mode, or the bricks do not fit.
    """
    if mode not in LAYOUTS or initial_yaw not in INITIAL_YAWS:
        raise UsageError(f"layout must be one of {LAYOUTS} and initial yaw one of {INITIAL_YAWS}")
    if mode == "release" and initial_yaw != "zero":
        raise UsageError("--initial-yaw random needs --layout free (the release's slots hold bricks at yaw 0)")
    bricks = list(blocks) + distractor_bricks(rng, distractors, profile)
    if mode == "release":
        return slot_layout(rng, bricks, slots, profile.pick_z)
    gap = profile.limits.min_pick_gap if min_gap is None else min_gap
    return free_layout(rng, bricks, profile, gap + 1e-4, initial_yaw)  # 0.1 mm margin: rounding to 4 decimals
