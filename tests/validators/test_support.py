"""``support``: the share of a brick's studs resting on the layer below."""

from __future__ import annotations

from validator_helpers import brick

from wbm_gen.model import Limits, make_task
from wbm_gen.validators import check_support


def test_limit_is_a_parameter(profile):
    task = make_task([brick("a", "brick_4x2", 0.0, 0.148), brick("b", "brick_4x2", -0.032, 0.148, 1)])
    assert check_support(task, profile) == []  # exactly 50 %: allowed
    found = check_support(task, profile, Limits(min_support=0.75))
    assert [f.bricks for f in found] == [("b",)] and found[0].value == 0.5 and found[0].limit == 0.75


def test_quarter_support_fails_with_the_numbers(profile):
    task = make_task([brick("a", "brick_4x2", 0.0, 0.148), brick("b", "brick_4x2", -0.048, 0.148, 1)])
    (f,) = check_support(task, profile)
    assert f.check == "support" and f.bricks == ("b",) and f.value == 0.25 and f.limit == 0.5
    assert f.location == "$.blocks[1].pos" and "25%" in f.message


def test_support_from_several_bricks_adds_up(profile):
    task = make_task([brick("a", "brick_2x2", -0.016, 0.148), brick("b", "brick_2x2", 0.016, 0.148),
                      brick("c", "brick_4x2", 0.0, 0.148, 1)])
    assert check_support(task, profile) == []


def test_floating_bricks_are_left_to_connectivity(profile):
    task = make_task([brick("a", "brick_2x2", 0.0, 0.148), brick("b", "brick_2x2", 0.1, 0.148, 1)])
    assert check_support(task, profile) == []
