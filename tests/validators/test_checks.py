"""Unit tests of the geometric checks: limits as parameters, invariances, edge cases."""

from __future__ import annotations

from dataclasses import replace

from hypothesis import given, settings, strategies as st

from wbm_gen.model import Brick, Limits, load_task, make_task
from wbm_gen.validators import (check_gripper_access, check_overlap, check_pick_clearance, check_support,
                                validate_task)


def _b(name, t, x, y, k, yaw=0, color="red"):
    return Brick(name, t, color, (x, y, round(k * 0.0191, 4)), (0, 0, yaw))


def test_support_limit_is_a_parameter(profile):
    task = make_task([_b("a", "brick_4x2", 0.0, 0.148, 0), _b("b", "brick_4x2", -0.032, 0.148, 1)])
    assert check_support(task, profile) == []  # 50 % supported, limit 50 %
    found = check_support(task, profile, Limits(min_support=0.75))
    assert [f.bricks for f in found] == [("b",)] and found[0].value == 0.5 and found[0].limit == 0.75


def test_pick_gap_limit_is_a_parameter(profile):
    blocks = [_b("a", "brick_2x2", 0.0, 0.148, 0)]
    init = [Brick("a", "brick_2x2", "red", (0.3, -0.2, 0.0495)), Brick("x", "brick_2x2", "red", (0.3 + 0.0318 + 0.035, -0.2, 0.0495))]
    task = make_task(blocks, init)
    assert check_pick_clearance(task, profile) == []
    found = check_pick_clearance(task, profile, Limits(min_pick_gap=0.04))
    assert len(found) == 1 and abs(found[0].value - 0.035) < 1e-9


def test_touching_and_stacked_bricks_do_not_overlap(profile):
    side = make_task([_b("a", "brick_2x2", 0.0, 0.148, 0), _b("b", "brick_2x2", 0.032, 0.148, 0)])
    stack = make_task([_b("a", "brick_2x2", 0.0, 0.148, 0), _b("b", "brick_2x2", 0.0, 0.148, 1)])
    half = make_task([_b("a", "brick_2x2", 0.0, 0.148, 0), _b("b", "brick_2x2", 0.016, 0.148, 0)])
    assert check_overlap(side, profile) == [] and check_overlap(stack, profile) == []
    assert len(check_overlap(half, profile)) == 1


def test_a_row_of_three_is_buildable_but_a_closed_square_is_not(profile):
    row = make_task([_b(n, "brick_2x2", x, 0.148, 0) for n, x in (("a", -0.032), ("b", 0.0), ("c", 0.032))])
    assert check_gripper_access(row, profile) == []
    sq = make_task([_b(n, "brick_2x2", x, y, 0) for n, x, y in
                    (("a", -0.016, 0.132), ("b", 0.016, 0.132), ("c", -0.016, 0.164), ("d", 0.016, 0.164))])
    assert {f.bricks[0] for f in check_gripper_access(sq, profile)} == {"a", "b", "c", "d"}


def test_a_too_small_gripper_cannot_grasp_anything(profile):
    tiny = replace(profile, gripper=replace(profile.gripper, max_opening=0.02))
    task = make_task([_b("a", "brick_2x2", 0.0, 0.148, 0)])
    found = check_gripper_access(task, tiny)
    assert len(found) == 1 and "opening" in found[0].message


@settings(max_examples=40, deadline=None)
@given(st.integers(-3, 3), st.integers(-3, 3), st.sampled_from(["tier2/task_001.yaml", "tier3/task_079.yaml",
                                                                 "tier4/task_051.yaml", "tier4/task_100.yaml"]))
def test_findings_are_invariant_under_lattice_translation(dataset, profile, dx, dy, name):
    """Shifting a whole target by whole studs changes no finding of the translation-invariant checks."""
    task = load_task(dataset / "benchmark_tasks" / name)
    moved = make_task([b.moved(dx * 0.016, dy * 0.016) for b in task.blocks])
    keep = {"connectivity", "overlap", "support", "gripper_access"}

    def sig(t):
        return sorted((f.check, f.bricks, f.value) for f in validate_task(t, profile) if f.check in keep)

    assert sig(moved) == sig(make_task(task.blocks))


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(0.25, 0.40), st.floats(-0.25, -0.15), st.sampled_from(["brick_4x2", "brick_2x2"]),
                          st.sampled_from([0, 90, 180])), min_size=2, max_size=4))
def test_pick_clearance_fast_path_equals_shapely(profile, items):
    """Axis-aligned pick layouts give the same findings with rectangle arithmetic as with shapely polygons."""
    init = [Brick(f"b{i}", t, "red", (x, y, 0.0495), (0, 0, yaw)) for i, (x, y, t, yaw) in enumerate(items)]
    task = make_task([_b("b0", "brick_2x2", 0.0, 0.148, 0)], init)
    nudged = make_task(task.blocks, [Brick(b.name, b.type, b.color, b.pos, (0, 0, b.yaw + 360 + 1e-5)) for b in init])
    # the nudge (1e-5 deg) forces the shapely path; positions move by < 1e-8 m
    fast = check_pick_clearance(task, profile)
    slow = check_pick_clearance(nudged, profile)
    assert [f.bricks for f in fast] == [f.bricks for f in slow]
    assert all(abs(a.value - b.value) < 1e-7 for a, b in zip(fast, slow))
