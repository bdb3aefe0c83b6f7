"""``pick_clearance``: initial bricks flat, apart, and at least the limit from each other."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st
from validator_helpers import brick, pick

from wbm_gen.model import Brick, Limits, make_task
from wbm_gen.validators import check_pick_clearance

TARGET = [brick("a", "brick_2x2", 0.0, 0.148)]


def test_limit_is_a_parameter(profile):
    task = make_task(TARGET, [pick("a", "brick_2x2", 0.3, -0.2), pick("x", "brick_2x2", 0.3 + 0.0318 + 0.035, -0.2)])
    assert check_pick_clearance(task, profile) == []
    found = check_pick_clearance(task, profile, Limits(min_pick_gap=0.04))
    assert len(found) == 1 and abs(found[0].value - 0.035) < 1e-9 and found[0].limit == 0.04


def test_diagonal_gap_is_euclidean(profile):
    # 2 cm apart in x and in y: the corners are 28 mm apart, under the 30 mm limit
    d = 0.0318 + 0.02
    task = make_task(TARGET, [pick("a", "brick_2x2", 0.3, -0.2), pick("x", "brick_2x2", 0.3 + d, -0.2 - d)])
    (f,) = check_pick_clearance(task, profile)
    assert abs(f.value - 0.02 * 2 ** 0.5) < 1e-9


def test_lying_flat_at_the_pick_height(profile):
    task = make_task(TARGET, [Brick("a", "brick_2x2", "red", (0.3, -0.2, 0.08), (0, 0, 0))])
    (f,) = check_pick_clearance(task, profile)
    assert "not on the pick area" in f.message and f.location == "$.initial_blocks[0].pos"


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(0.25, 0.40), st.floats(-0.25, -0.15), st.sampled_from(["brick_4x2", "brick_2x2"]),
                          st.sampled_from([0, 90, 180])), min_size=2, max_size=4))
def test_fast_path_equals_polygon_path(profile, items):
    """Axis-aligned pick layouts give the same findings with rectangle arithmetic as with rotated polygons."""
    init = [pick(f"b{i}", t, x, y, yaw=yaw) for i, (x, y, t, yaw) in enumerate(items)]
    task = make_task([brick("b0", "brick_2x2", 0.0, 0.148)], init)
    # a 1e-5 deg nudge forces the polygon path (geometry.body_separation); corners move by < 1e-8 m
    nudged = make_task(task.blocks, [Brick(b.name, b.type, b.color, b.pos, (0, 0, b.yaw + 360 + 1e-5)) for b in init])
    fast = check_pick_clearance(task, profile)
    slow = check_pick_clearance(nudged, profile)
    assert [f.bricks for f in fast] == [f.bricks for f in slow]
    assert all(abs(a.value - b.value) < 1e-7 for a, b in zip(fast, slow))
