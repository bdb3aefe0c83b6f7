"""``bounds``: plate, layers, lattice, orientation; the pick area for initial bricks."""

from __future__ import annotations

import pytest
from validator_helpers import brick, pick

from wbm_gen.model import Brick, make_task
from wbm_gen.validators import check_bounds


@pytest.mark.parametrize("b, needle, key", [
    (Brick("a", "brick_2x2", "red", (0.005, 0.148, 0.0), (0, 0, 0)), "off the stud lattice by 5.0 mm in x", "pos"),
    (Brick("a", "brick_2x2", "red", (0.0, 0.150, 0.0), (0, 0, 0)), "0.0 mm in x, 2.0 mm in y", "pos"),
    (Brick("a", "brick_2x2", "red", (0.0, 0.148, 0.01), (0, 0, 0)), "off layer 1", "pos"),
    (Brick("a", "brick_2x2", "red", (0.0, 0.148, -0.0191), (0, 0, 0)), "below the assembly plate", "pos"),
    (Brick("a", "brick_2x2", "red", (0.0, 0.148, 0.0), (0, 0, 30)), "not a multiple of 90", "rotation"),
    (Brick("a", "brick_2x2", "red", (0.0, 0.148, 0.0), (0, 90, 0)), "upright", "rotation"),
    (Brick("a", "brick_4x2", "red", (0.176, 0.148, 0.0), (0, 0, 0)), "16.0 mm past the assembly plate", "pos"),
])
def test_each_target_condition(profile, b, needle, key):
    (f,) = check_bounds(make_task([b]), profile)
    assert f.check == "bounds" and needle in f.message and f.bricks == ("a",) and f.location == f"$.blocks[0].{key}"


def test_tolerances_and_equivalent_yaws(profile):
    ok = [Brick("a", "brick_2x2", "red", (0.00001, 0.148, 0.0191 + 5e-5), (0, 0, 270)),
          Brick("b", "brick_4x2", "red", (0.160, 0.148, 0.0), (0, 0, -180)),  # right at the plate edge
          brick("c", "brick_4x2", -0.176, 0.308, yaw=90)]
    assert check_bounds(make_task(ok), profile) == []


def test_initial_bricks_in_the_pick_area(profile):
    inside = [pick("a", "brick_4x2", 0.44, -0.2)]  # straddles the two pick plates: still inside
    assert check_bounds(make_task([brick("a", "brick_4x2", 0.0, 0.148)], inside), profile) == []
    outside = [pick("a", "brick_4x2", 0.84, -0.2)]
    (f,) = check_bounds(make_task([brick("a", "brick_4x2", 0.0, 0.148)], outside), profile)
    assert "outside the pick area" in f.message and f.location == "$.initial_blocks[0].pos"
    assert abs(f.value - (0.84 + 0.0319 - 0.824)) < 1e-6
