"""Voxel state and static relations."""

from __future__ import annotations

import pytest

from planner_helpers import PROFILE, grid_brick
from wbm_gen.model import make_task
from wbm_gen.model.errors import TaskError
from wbm_gen.planner.voxel import Structure, VoxelState, bits


def _tower_with_overhang():
    # 0: 4x2 on the plate; 1: 2x2 on its left half; 2: 4x2 bridging over 1, two layers up from 0
    return make_task([grid_brick(1, "brick_4x2", 0, 0, 0), grid_brick(2, "brick_2x2", 0, 0, 1),
                      grid_brick(3, "brick_4x2", 0, 0, 2)])


def test_grid_holds_brick_ids_and_clears_removed_bricks():
    st = VoxelState.of(_tower_with_overhang(), PROFILE)
    g = st.grid()
    assert g.shape == (4, 2, 3)
    assert (g[:, :, 0] == 0).all()
    assert (g[0:2, :, 1] == 1).all() and (g[2:4, :, 1] == -1).all()
    assert (g[:, :, 2] == 2).all()
    g2 = st.without(2).grid()
    assert (g2[:, :, 2] == -1).all() and (g2[:, :, 0] == 0).all()
    assert len(st.without(2)) == 2 and 2 not in st.without(2)


def test_relations():
    s = Structure.of(_tower_with_overhang(), PROFILE)
    assert s.supporters == (0, 0b001, 0b010)
    # brick 2 lies above brick 0 also where nothing is in between (cells x2-3 on layer 1 are empty)
    assert s.above[0] == 0b110 and s.above[1] == 0b100 and s.above[2] == 0
    assert s.linked[1] == 0b101
    assert s.ground == 0b001
    assert sorted(s.engaged[2]) == [(0, 0), (0, 1), (1, 0), (1, 1)]


def test_grasp_blockers_are_the_adjacent_stud_column():
    # three 2x2 in a row along x: the middle one's x-grasp is blocked by both neighbours, its y-grasp free
    task = make_task([grid_brick(1, "brick_2x2", 0, 0, 0), grid_brick(2, "brick_2x2", 2, 0, 0),
                      grid_brick(3, "brick_2x2", 4, 0, 0), grid_brick(4, "brick_2x2", 9, 0, 0)])
    s = Structure.of(task, PROFILE)
    masks = {g.axis: m for g, m in s.grasp_masks[1]}
    assert set(bits(masks["x"])) == {0, 2} and masks["y"] == 0
    # one free stud column between bricks leaves room for a finger
    masks3 = {g.axis: m for g, m in s.grasp_masks[3]}
    assert masks3 == {"x": 0, "y": 0}


def test_overlaps_are_recorded():
    task = make_task([grid_brick(1, "brick_4x2", 0, 0, 0), grid_brick(2, "brick_2x2", 1, 0, 0)])
    assert Structure.of(task, PROFILE).overlaps == ((0, 1),)


def test_unknown_type_is_a_task_error():
    b = grid_brick(1, "brick_2x2", 0, 0, 0)
    bad = make_task([type(b)(b.name, "brick_9x9", b.color, b.pos, b.rotation)])
    with pytest.raises(TaskError, match="brick_9x9"):
        Structure.of(bad, PROFILE)
