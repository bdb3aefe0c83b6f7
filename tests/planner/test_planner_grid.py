"""The solver refuses bricks off the stud grid instead of snapping them."""

from __future__ import annotations

import pytest

from wbm_gen.model import Brick, TaskError, make_task
from wbm_gen.planner import solve


@pytest.mark.parametrize("brick, needle", [
    (Brick("b", "brick_2x2", "red", (0.005, 0.148, 0.0191)), "off the stud lattice"),
    (Brick("b", "brick_2x2", "red", (0.0, 0.148, 0.021)), "off its layer"),
    (Brick("b", "brick_2x2", "red", (0.0, 0.148, 0.0191), (0, 0, 45)), "not a multiple of 90"),
    (Brick("b", "brick_2x2", "red", (0.0, 0.148, 0.0191), (5, 0, 0)), "tilted"),
])
def test_off_grid_bricks_are_refused(profile, brick, needle):
    task = make_task([Brick("a", "brick_4x2", "blue", (0.0, 0.148, 0.0)), brick])
    with pytest.raises(TaskError, match=needle):
        solve(task, profile)
    on_grid = make_task([Brick("a", "brick_4x2", "blue", (0.0, 0.148, 0.0)),
                         Brick("b", "brick_2x2", "red", (0.0, 0.148, 0.0191), (0, 0, 270))])
    assert solve(on_grid, profile).certified
