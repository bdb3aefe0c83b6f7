"""Sub-assemblies: independence and exact recombination."""

from __future__ import annotations

import math

from planner_helpers import PROFILE, brute_force_count, drop_stack, grid_brick
from wbm_gen.model import make_task
from wbm_gen.planner import solve
from wbm_gen.planner.subassembly import interaction_masks, subassemblies
from wbm_gen.planner.voxel import Structure


def test_separate_towers_are_independent():
    task = drop_stack([("brick_4x2", 0, 0, 0), ("brick_2x2", 0, 0, 0), ("brick_4x2", 0, 8, 0),
                       ("brick_2x2", 0, 9, 0), ("brick_2x2", 0, 9, 0)])
    s = Structure.of(task, PROFILE)
    parts = subassemblies(s.full, interaction_masks(s))
    assert parts == [0b00011, 0b11100]
    # orders interleave: C(5, 2) * 1 * 1
    plan = solve(task, PROFILE, count_orders=True)
    assert plan.stats.orders == math.comb(5, 2) == brute_force_count(task, "supported")


def test_finger_blocking_couples_bricks_that_do_not_touch():
    # two bricks side by side on the plate share no studs but block each other's x-grasp
    task = make_task([grid_brick(1, "brick_2x2", 0, 0, 0), grid_brick(2, "brick_2x2", 2, 0, 0)])
    s = Structure.of(task, PROFILE)
    assert subassemblies(s.full, interaction_masks(s)) == [0b11]
    # an overhang above a brick's column couples it too, even across an empty layer
    task = drop_stack([("brick_2x2", 0, 0, 0), ("brick_2x2", 0, 3, 0), ("brick_4x2", 0, 0, 0)])
    s = Structure.of(task, PROFILE)
    assert len(subassemblies(s.full, interaction_masks(s))) == 1


def test_removing_a_brick_can_split_the_state():
    # a 4x2 bridging two 4x2s on the plate (25 % on each): once it is gone the two are independent
    task = make_task([grid_brick(1, "brick_4x2", 0, 0, 0), grid_brick(2, "brick_4x2", 6, 0, 0),
                      grid_brick(3, "brick_4x2", 3, 0, 1)])
    s = Structure.of(task, PROFILE)
    inter = interaction_masks(s)
    assert subassemblies(s.full, inter) == [0b111]
    assert subassemblies(0b011, inter) == [0b001, 0b010]
    for model in ("center", "supported", "none"):
        plan = solve(task, PROFILE, model, count_orders=True)
        assert plan.stats.orders == brute_force_count(task, model) == 2
