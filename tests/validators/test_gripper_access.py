"""``gripper_access``: some placement order per layer gives every brick a free grasp."""

from __future__ import annotations

from dataclasses import replace

from validator_helpers import brick

from wbm_gen.model import make_task
from wbm_gen.validators import check_gripper_access


def test_a_row_of_three_is_buildable_but_a_closed_square_is_not(profile):
    row = make_task([brick(n, "brick_2x2", x, 0.148) for n, x in (("a", -0.032), ("b", 0.0), ("c", 0.032))])
    assert check_gripper_access(row, profile) == []
    sq = make_task([brick(n, "brick_2x2", x, y) for n, x, y in
                    (("a", -0.016, 0.132), ("b", 0.016, 0.132), ("c", -0.016, 0.164), ("d", 0.016, 0.164))])
    found = check_gripper_access(sq, profile)
    # a b / c d on one layer (a, b at y 0.132; c, d at y 0.164), flush: each brick has one neighbour
    # along x and one along y, so both of its grasp axes are blocked once the square is otherwise closed
    hits = {"a": "along x hit b; fingers closing along y hit c", "b": "along x hit a; fingers closing along y hit d",
            "c": "along x hit d; fingers closing along y hit a", "d": "along x hit c; fingers closing along y hit b"}
    assert [(f.bricks, f.location) for f in found] == [((n,), f"$.blocks[{i}]") for i, n in enumerate("abcd")]
    for f in found:
        assert f.message.startswith(f"{f.bricks[0]}: layer 0 cannot be built"), f.message
        assert f.message.endswith(f"for {f.bricks[0]}: fingers closing {hits[f.bricks[0]]}"), f.message


def test_a_plus_shape_is_buildable_centre_first(profile):
    plus = make_task([brick(n, "brick_2x2", x, y) for n, x, y in
                      (("n", 0.0, 0.180), ("w", -0.032, 0.148), ("c", 0.0, 0.148), ("e", 0.032, 0.148),
                       ("s", 0.0, 0.116))])
    assert check_gripper_access(plus, profile) == []


def test_only_bricks_of_the_same_layer_block(profile):
    # the square's bricks sit on different layers (a staircase): nothing is boxed in
    stair = make_task([brick("a", "brick_2x2", -0.016, 0.132, 0), brick("b", "brick_2x2", 0.016, 0.132, 0),
                       brick("c", "brick_2x2", -0.016, 0.164, 0), brick("d", "brick_4x2", 0.016, 0.148, 1, yaw=90)])
    assert check_gripper_access(stair, profile) == []


def test_a_too_small_gripper_cannot_grasp_anything(profile):
    tiny = replace(profile, gripper=replace(profile.gripper, max_opening=0.02))
    found = check_gripper_access(make_task([brick("a", "brick_2x2", 0.0, 0.148)]), tiny)
    assert len(found) == 1 and "opening" in found[0].message


def test_a_gripper_that_only_fits_the_short_side(profile):
    narrow = replace(profile, gripper=replace(profile.gripper, max_opening=0.05))
    # a 4x2 can then only be gripped across its 2-stud width: two neighbours on its long faces box it in
    task = make_task([brick("a", "brick_4x2", 0.0, 0.148), brick("n", "brick_4x2", 0.0, 0.180),
                      brick("s", "brick_4x2", 0.0, 0.116)])
    assert check_gripper_access(task, profile) == []
    found = check_gripper_access(task, narrow)
    # 50 mm cannot span the 63.8 mm length, so only the y grasp is left; in the row s, a, n along y
    # whichever is placed last has a flush neighbour on a long face: a is blocked by n and s, n and s by a
    hits = {"a": "n, s", "n": "a", "s": "a"}
    assert [(f.bricks, f.location) for f in found] == [(("a",), "$.blocks[0]"), (("n",), "$.blocks[1]"),
                                                        (("s",), "$.blocks[2]")]
    for f in found:
        assert f.message.endswith(f"for {f.bricks[0]}: fingers closing along y hit {hits[f.bricks[0]]}"), f.message
        assert "along x" not in f.message
