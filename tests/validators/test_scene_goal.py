"""``scene_goal``: the pick area provides every target brick; names are unique."""

from __future__ import annotations

from validator_helpers import brick, pick

from wbm_gen.model import make_task
from wbm_gen.validators import check_scene_goal

TARGET = [brick("a", "brick_4x2", 0.0, 0.148, color="red"), brick("b", "brick_2x2", 0.0, 0.148, 1, color="blue")]


def test_distractors_are_allowed(profile):
    init = [pick("b", "brick_2x2", 0.3, -0.1, "blue"), pick("a", "brick_4x2", 0.4, -0.1, "red"),
            pick("extra", "brick_2x2", 0.5, -0.1, "green")]
    assert check_scene_goal(make_task(TARGET, init), profile) == []


def test_missing_and_mismatched_bricks_are_named(profile):
    init = [pick("a", "brick_4x2", 0.4, -0.1, "yellow")]
    found = check_scene_goal(make_task(TARGET, init), profile)
    by = {f.bricks[0]: f.message for f in found if "the target needs" not in f.message}
    assert "no initial brick of that name" in by["b"] and "yellow" in by["a"]
    counts = [f for f in found if "the target needs" in f.message]
    assert {(f.value, f.limit) for f in counts} == {(0, 1)}


def test_duplicate_names_in_either_section(profile):
    init = [pick("a", "brick_4x2", 0.4, -0.1, "red"), pick("a", "brick_4x2", 0.5, -0.1, "red"),
            pick("b", "brick_2x2", 0.3, -0.1, "blue")]
    (f,) = check_scene_goal(make_task(TARGET, init), profile)
    assert "used twice in 'initial_blocks'" in f.message and f.location == "$.initial_blocks[1].name"


def test_solver_input_only_checks_names(profile):
    assert check_scene_goal(make_task(TARGET), profile) == []
