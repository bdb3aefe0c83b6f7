"""Test helpers: bricks on the stud grid, random stacks, and a brute-force order counter."""

from __future__ import annotations

import itertools
from typing import Sequence

from wbm_gen.model import Brick, load_profile, make_task
from wbm_gen.model.task import Task
from wbm_gen.planner.verify import Replay

PROFILE = load_profile()


def grid_brick(idx: int, kind: str, i: int, j: int, k: int, yaw: int = 0, color: str = "red") -> Brick:
    """A brick whose stud rectangle starts at lattice cell (i, j) on layer k (released naming and units)."""
    prof = PROFILE
    nx, ny = prof.brick_types[kind].studs
    if yaw % 180:
        nx, ny = ny, nx
    p = prof.stud_pitch
    ox, oy = prof.lattice_origin
    x = round(ox + (i + nx / 2) * p, 6) + 0.0
    y = round(oy + (j + ny / 2) * p, 6) + 0.0
    z = round(k * prof.layer_height, 6) + 0.0
    dims = prof.brick_types[kind].dims
    return Brick(f"{dims}_brick_{idx}", kind, color, (x, y, z), (0, 0, yaw))


def drop_stack(specs: Sequence[tuple[str, int, int, int]], min_support: float = 0.5,
               colors: Sequence[str] = ("red", "blue", "green", "yellow")) -> Task:
    """Drop bricks ``(kind, yaw, i, j)`` one after another; each lands on the highest brick under it.

    A brick that would land with less than ``min_support`` of its studs on the layer below is skipped.
    """
    prof = PROFILE
    occ: dict[tuple[int, int, int], int] = {}
    height: dict[tuple[int, int], int] = {}
    bricks: list[Brick] = []
    for kind, yaw, i, j in specs:
        nx, ny = prof.brick_types[kind].studs
        if yaw % 180:
            nx, ny = ny, nx
        cells = [(i + a, j + b) for a in range(nx) for b in range(ny)]
        k = max(height.get(c, 0) for c in cells)
        if k > 0:
            sup = sum(1 for c in cells if (c[0], c[1], k - 1) in occ)
            if sup < min_support * len(cells):
                continue
        idx = len(bricks) + 1
        bricks.append(grid_brick(idx, kind, i, j, k, yaw, colors[idx % len(colors)]))
        for c in cells:
            occ[(c[0], c[1], k)] = idx
            height[c] = k + 1
    return make_task(bricks)


def brute_force_count(task: Task, press_model: str, profile=PROFILE) -> int:
    """Number of permutations of the bricks that the verifier accepts (prefix-pruned enumeration).

    Every full permutation is enumerated individually (no memoisation on sets), pruning
    a prefix as soon as the verifier rejects its last step.
    """
    n = len(task.blocks)
    rp = Replay(task.blocks, profile)

    def extend(prefix: list[int], left: set[int]) -> int:
        if not left:
            return 1
        total = 0
        for p in sorted(left):
            rp.reset(prefix)
            if rp.problems(p, press_model):
                continue
            total += extend(prefix + [p], left - {p})
        return total

    return extend([], set(range(n)))


def all_permutations_count(task: Task, press_model: str, profile=PROFILE) -> int:
    """The same count without pruning: every one of the n! permutations replayed in full."""
    rp = Replay(task.blocks, profile)
    total = 0
    for perm in itertools.permutations(range(len(task.blocks))):
        rp.reset()
        ok = True
        for p in perm:
            if rp.problems(p, press_model):
                ok = False
                break
            rp.place(p)
        total += ok
    return total
