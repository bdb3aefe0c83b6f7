"""``connectivity``: one structure through stud overlaps; nothing floats."""

from __future__ import annotations

from validator_helpers import brick

from wbm_gen.model import make_task
from wbm_gen.validators import check_connectivity


def test_two_ground_bricks_joined_by_a_bridge(profile):
    task = make_task([brick("a", "brick_2x2", -0.016, 0.148), brick("b", "brick_2x2", 0.016, 0.148),
                      brick("c", "brick_4x2", 0.0, 0.148, 1)])
    assert check_connectivity(task, profile) == []


def test_touching_side_by_side_is_not_connected(profile):
    task = make_task([brick("a", "brick_2x2", -0.016, 0.148), brick("b", "brick_2x2", 0.016, 0.148)])
    (f,) = check_connectivity(task, profile)
    assert f.bricks == ("b",) and f.value == 2 and "separate structures" in f.message


def test_a_floating_brick_and_what_rests_on_it(profile):
    task = make_task([brick("a", "brick_2x2", 0.0, 0.148), brick("f", "brick_2x2", 0.1, 0.148, 1),
                      brick("g", "brick_2x2", 0.1, 0.148, 2)])
    (f,) = check_connectivity(task, profile)
    assert f.bricks == ("f",) and "floats on layer 1" in f.message and f.location == "$.blocks[1].pos"
