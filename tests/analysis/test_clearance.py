"""One gap between two bricks: ``body_separation``, used by ``wbm-gen stats`` and the ``pick_clearance`` check."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from wbm_gen.analysis.stats import collect_stats, min_pick_clearance
from wbm_gen.generators.pick import free_layout
from wbm_gen.model.geometry import body_corners, body_separation, body_separations
from wbm_gen.model.io import dump_yaml
from wbm_gen.model.task import Brick, Task
from wbm_gen.validators import check_pick_clearance

PICK_Z = 0.0495
#: Half the body side of a 2x2: (2 * 16 mm - 0.2 mm body gap) / 2.
H2 = (2 * 0.016 - 0.0002) / 2
#: Half the body sides of a 4x2: 31.9 mm and 15.9 mm.
H4 = (4 * 0.016 - 0.0002) / 2


def _pick(name: str, t: str, x: float, y: float, yaw: float) -> Brick:
    return Brick(name, t, "red", (x, y, PICK_Z), (0, 0, yaw))


def _task(initial: list[Brick]) -> Task:
    target = tuple(Brick(b.name, b.type, b.color, (0.0, 0.148 + 0.07 * i, 0.0), (0, 0, 0))
                   for i, b in enumerate(initial))
    return Task(target, tuple(initial))


def test_two_2x2_at_45_deg_hand_derived(profile):
    # Two 2x2 diamonds (yaw 45) whose centres are d = 80 mm apart along x: each reaches
    # its corner at H2*sqrt(2) = 22.486 mm from its centre along x, and the facing sides meet
    # at those corners in a V, so the closest points are the two corners:
    # gap = d - 2*sqrt(2)*H2 = 80 - 44.972 = 35.028 mm.
    a, b = _pick("a", "brick_2x2", 0.30, -0.2, 45), _pick("b", "brick_2x2", 0.38, -0.2, 45)
    expected = 0.08 - 2 * math.sqrt(2) * H2
    assert expected == pytest.approx(0.035028, abs=1e-6)
    assert body_separation(a, b, profile) == pytest.approx(expected, abs=1e-12)
    # ignoring the yaw (two axis-aligned 31.8 mm squares) would say 80 - 31.8 = 48.2 mm: 13.2 mm too much
    assert min_pick_clearance([a, b], profile) == pytest.approx(expected, abs=1e-12)


def test_corner_against_a_side_hand_derived(profile):
    # A 2x2 at yaw 0 and one at yaw 45, 60 mm apart along x: the diamond's left corner, at
    # 60 - 22.486 mm, faces the square's right side at x = H2 = 15.9 mm, straight across
    # (the corner's y = 0 lies inside the side): gap = 60 - 15.9 - 22.486 = 21.614 mm.
    a, b = _pick("a", "brick_2x2", 0.30, -0.2, 0), _pick("b", "brick_2x2", 0.36, -0.2, 45)
    expected = 0.06 - H2 - math.sqrt(2) * H2
    assert body_separation(a, b, profile) == pytest.approx(expected, abs=1e-12)
    assert body_separation(b, a, profile) == pytest.approx(expected, abs=1e-12)


def test_4x2_crossed_overlap_depth_hand_derived(profile):
    # A 4x2 at yaw 0 (x in +-H4, y in +-H2) and one at yaw 90 (x in +-H2, y in +-H4) on the same
    # centre make a plus sign. The shortest push that separates them moves the second one's
    # side at -H2 past the first one's at +H4 (or the same along y): H4 + H2 = 31.9 + 15.9 = 47.8 mm.
    a, b = _pick("a", "brick_4x2", 0.30, -0.2, 0), _pick("b", "brick_4x2", 0.30, -0.2, 90)
    assert body_separation(a, b, profile) == pytest.approx(-(H4 + H2), abs=1e-12)
    # the same at a yaw off the quarter turns (the polygon path): a 1e-3 deg turn moves corners < 1e-6 m
    c = _pick("c", "brick_4x2", 0.30, -0.2, 90.001)
    assert body_separation(a, c, profile) == pytest.approx(-(H4 + H2), abs=1e-6)
    assert min_pick_clearance([a, c], profile) == 0.0


def test_validator_and_stats_report_the_same_gap(profile, tmp_path):
    # 4x2 bricks 80 mm apart at yaws 30 and 120: a yaw-blind footprint (30 -> 0, 120 -> 90 quarter
    # turns) puts them 80 - 31.9 - 15.9 = 32.2 mm apart, over the 30 mm limit; turned as they are,
    # they are closer, and the validator's finding value is exactly the statistic
    bricks = [_pick("a", "brick_4x2", 0.30, -0.2, 30), _pick("b", "brick_4x2", 0.38, -0.2, 120),
              _pick("c", "brick_2x2", 0.30, -0.30, 0)]
    task = _task(bricks)
    findings = check_pick_clearance(task, profile)
    gap = min_pick_clearance(bricks, profile)
    assert gap < 0.03
    assert [list(f.bricks) for f in findings] == [["a", "b"]] and findings[0].value == pytest.approx(gap, abs=1e-9)  # findings round to 1 nm
    (tmp_path / "tier3").mkdir()
    (tmp_path / "tier3" / "task_001.yaml").write_text(dump_yaml(task.to_dict()), encoding="utf-8")
    assert collect_stats(tmp_path, profile).tiers["3"].min_pick_clearance_m == pytest.approx(gap, abs=1e-7)


def _shapely_separation(a: Brick, b: Brick, profile) -> float:
    from shapely.geometry import Polygon

    pa, pb = Polygon(body_corners(a, profile)), Polygon(body_corners(b, profile))
    return pa.distance(pb)


@settings(max_examples=300, deadline=None)
@given(st.sampled_from(["brick_2x2", "brick_4x2"]), st.sampled_from(["brick_2x2", "brick_4x2"]),
       st.floats(-0.12, 0.12), st.floats(-0.12, 0.12), st.floats(-360, 360), st.floats(-360, 360))
def test_gap_equals_shapely_distance_at_random_yaws(profile, ta, tb, dx, dy, ya, yb):
    a, b = _pick("a", ta, 0.4, -0.2, ya), _pick("b", tb, 0.4 + dx, -0.2 + dy, yb)
    sep = body_separation(a, b, profile)
    # shapely's distance is 0 for overlapping polygons; ours is minus the penetration depth there
    assert max(0.0, sep) == pytest.approx(_shapely_separation(a, b, profile), abs=1e-9)
    from shapely.geometry import Polygon

    inter = Polygon(body_corners(a, profile)).intersection(Polygon(body_corners(b, profile))).area
    if sep < -1e-9:
        assert inter > 0.0
    if inter > 1e-12:
        assert sep < 0.0


@settings(max_examples=100, deadline=None)
@given(st.sampled_from(["brick_2x2", "brick_4x2"]), st.floats(-0.06, 0.06), st.floats(-0.06, 0.06),
       st.floats(-180, 180), st.floats(-180, 180), st.floats(0, 2 * math.pi))
def test_penetration_depth_is_the_smallest_separating_push(profile, t, dx, dy, ya, yb, theta):
    # the depth is the shortest push that separates them: a push of 0.999 * depth in any
    # direction (one random direction per example) leaves them overlapping
    a, b = _pick("a", t, 0.4, -0.2, ya), _pick("b", t, 0.4 + dx, -0.2 + dy, yb)
    sep = body_separation(a, b, profile)
    if sep > -1e-6:  # apart, or a contact within float noise, where 0.999 * depth says nothing
        return
    short = -sep * 0.999
    moved = _pick("b", t, b.pos[0] + short * math.cos(theta), b.pos[1] + short * math.sin(theta), yb)
    assert body_separation(a, moved, profile) < 0.0


def test_quarter_turns_take_the_rectangle_path_bit_for_bit(profile):
    # the release's yaws: the rectangle arithmetic, identical to the polygon path within float noise
    a, b = _pick("a", "brick_4x2", 0.3, -0.2, 90), _pick("b", "brick_2x2", 0.35, -0.16, 180)
    nudged = _pick("b", "brick_2x2", 0.35, -0.16, 180 + 1e-5)
    assert body_separation(a, b, profile) == pytest.approx(body_separation(a, nudged, profile), abs=1e-8)
    # b's left side at 0.35 - H2, a's right side at 0.3 + H2 (a 4x2 turned 90 is 31.8 wide); y: a's top at
    # -0.2 + H4, b's bottom at -0.16 - H2: overlapping in y, so the gap is the x gap
    assert body_separation(a, b, profile) == pytest.approx(0.05 - 2 * H2, abs=1e-12)


@pytest.mark.parametrize("seed", range(12))
def test_free_random_yaw_layout_passes_the_check(profile, seed):
    """`generate --layout free --initial-yaw random` lays bricks out with the same gap the check measures.

    (It used to test a footprint already turned by its quarter turns and then by the yaw again, so a
    brick at yaw 45..135 was tested 90 deg off: 6 of 40 such layouts failed ``pick_clearance``.)
    """
    bricks = [Brick(f"b{i}", t, "red", (0, 0, 0), (0, 0, 0)) for i, t in enumerate(["brick_4x2", "brick_2x2"] * 4)]
    laid = free_layout(np.random.default_rng(seed), bricks, profile, 0.03, "random")
    assert any(45 < b.yaw % 180 < 135 for b in laid)
    assert check_pick_clearance(_task(laid), profile) == []
    assert min_pick_clearance(laid, profile) >= 0.03
    for i, j, sep in body_separations(laid, profile):
        assert sep == pytest.approx(_shapely_separation(laid[i], laid[j], profile), abs=1e-9)
