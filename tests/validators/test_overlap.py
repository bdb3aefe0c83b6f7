"""``overlap``: bodies sharing volume; touching faces are not overlaps."""

from __future__ import annotations

from validator_helpers import brick

from wbm_gen.model import make_task
from wbm_gen.validators import check_overlap


def test_touching_and_stacked_bricks_do_not_overlap(profile):
    side = make_task([brick("a", "brick_2x2", 0.0, 0.148), brick("b", "brick_2x2", 0.032, 0.148)])
    stack = make_task([brick("a", "brick_2x2", 0.0, 0.148), brick("b", "brick_2x2", 0.0, 0.148, 1)])
    assert check_overlap(side, profile) == [] and check_overlap(stack, profile) == []


def test_overlap_names_both_bricks_with_the_depth(profile):
    task = make_task([brick("a", "brick_4x2", 0.0, 0.148), brick("b", "brick_2x2", 0.016, 0.148, yaw=90)])
    (f,) = check_overlap(task, profile)
    # depth is the smallest per-axis overlap: here the full layer height
    assert f.bricks == ("a", "b") and abs(f.value - 0.0191) < 1e-9 and f.location == "$.blocks[1].pos"


def test_rotated_bricks_overlap_by_their_footprints(profile):
    # a 4x2 at yaw 90 spans 2 studs in x, 4 in y: it reaches the 2x2 one stud away in y
    task = make_task([brick("a", "brick_4x2", 0.0, 0.148, yaw=90), brick("b", "brick_2x2", 0.0, 0.180)])
    assert len(check_overlap(task, profile)) == 1
    task = make_task([brick("a", "brick_4x2", 0.0, 0.148, yaw=0), brick("b", "brick_2x2", 0.0, 0.180)])
    assert check_overlap(task, profile) == []
