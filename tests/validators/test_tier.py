"""``tier``: the rules of the released and paper tier profiles, and where the tier comes from."""

from __future__ import annotations

import pytest
from validator_helpers import brick

from wbm_gen.model import load_tier_profile, make_task
from wbm_gen.model.profile import TierRules
from wbm_gen.validators import check_tier, tier_from_path, validate_task

RELEASED = load_tier_profile("released")


def test_tier_from_the_innermost_tier_folder():
    assert tier_from_path("x/tier9/y/tier3/task_001.yaml") == 3
    assert tier_from_path("tier4.yaml") is None and tier_from_path(None) is None
    assert tier_from_path("a/tier2x/task.yaml") is None


def test_tier1_is_a_centred_same_type_same_yaw_stack(profile):
    ok = make_task([brick("a", "brick_4x2", 0.0, 0.148), brick("b", "brick_4x2", 0.0, 0.148, 1)])
    assert check_tier(ok, profile, rules=RELEASED.tiers[1]) == []
    turned = make_task([brick("a", "brick_4x2", 0.0, 0.148), brick("b", "brick_4x2", 0.0, 0.148, 1, yaw=90)])
    (f,) = check_tier(turned, profile, rules=RELEASED.tiers[1])
    assert "mixes yaws" in f.message


def test_tier2_column_on_a_centred_base(profile):
    ok = make_task([brick("a", "brick_4x2", 0.0, 0.148), brick("b", "brick_2x2", 0.016, 0.148, 1),
                    brick("c", "brick_2x2", 0.0, 0.148, 2)])
    assert check_tier(ok, profile, rules=RELEASED.tiers[2]) == []
    leaves = make_task([brick("a", "brick_4x2", 0.0, 0.148), brick("b", "brick_2x2", 0.032, 0.148, 1)])
    msgs = [f.message for f in check_tier(leaves, profile, rules=RELEASED.tiers[2])]
    assert any("outside the base" in m for m in msgs) and any("from (0, 0.148)" in m for m in msgs)


def test_tier4_needs_an_overhang(profile):
    flat = make_task([brick(f"b{i}", "brick_2x2", x, 0.148, k) for i, (x, k) in
                      enumerate([(-0.032, 0), (0.0, 0), (0.032, 0), (-0.032, 1), (0.0, 1), (0.032, 1)])])
    msgs = [f.message for f in check_tier(flat, profile, rules=RELEASED.tiers[4])]
    assert any("overhang" in m for m in msgs)


def test_an_undefined_tier_is_a_warning(profile):
    task = make_task([brick("a", "brick_2x2", 0.0, 0.148)])
    (f,) = [f for f in validate_task(task, profile, tier=7) if f.check == "tier"]
    assert f.severity == "warning" and "not defined" in f.message


# ---------------------------------------------------------------- one rule at a time
#
# Each rule gets a hand-made task that breaks exactly it (its findings are the only ones) and a
# near twin that keeps it. Where the released tier's other rules imply the rule, so that breaking
# it alone is impossible, the rule is checked on its own (ONLY) and the comment says why.
# Stud geometry used below: a 4x2 at yaw 0 centred at (0, 0.148) covers x -0.032..0.032 and
# y 0.132..0.164; a 2x2 is 32 mm square; one stud is 16 mm.

def ONLY(tier: int, **rule) -> TierRules:
    """Tier rules with only ``rule`` set."""
    return TierRules(tier=tier, **rule)


BASE = ("a", "brick_4x2", 0.0, 0.148)  # tier 2's centred base

CASES = {
    # tier 1: a centred stack of one type and yaw
    "same_type": (RELEASED.tiers[1],
                  [brick("a", "brick_4x2", 0.0, 0.148), brick("b", "brick_4x2", 0.0, 0.148, 1)],
                  [brick("a", "brick_4x2", 0.0, 0.148), brick("b", "brick_2x2", 0.0, 0.148, 1)],
                  [("mixes brick types ['brick_2x2', 'brick_4x2']", "$.blocks", ("a", "b"), None, None)]),
    "centered_at": (RELEASED.tiers[1],
                    [brick("a", "brick_2x2", 0.0, 0.148), brick("b", "brick_2x2", 0.0, 0.148, 1)],
                    [brick("a", "brick_2x2", 0.0, 0.148), brick("b", "brick_2x2", 0.016, 0.148, 1)],
                    [("b: centre (0.016, 0.148) is not at (0, 0.148)", "$.blocks[1].pos", ("b",), 0.016, 0.0)]),
    # a count bound cannot break alone in tier 1: 3 bricks centred at one point on 2 layers would overlap
    "bricks": (ONLY(1, bricks=(2, 2)),
               [brick("a", "brick_2x2", 0.0, 0.148), brick("b", "brick_2x2", 0.0, 0.148, 1)],
               [brick(n, "brick_2x2", 0.0, 0.148, k) for k, n in enumerate("abc")],
               [("3 bricks; tier 1 allows 2-2", "$.blocks", (), 3, 2)]),
    "layers": (ONLY(1, layers=(2, 2)),
               [brick("a", "brick_2x2", 0.0, 0.148), brick("b", "brick_2x2", 0.0, 0.148, 1)],
               [brick(n, "brick_2x2", 0.0, 0.148, k) for k, n in enumerate("abc")],
               [("3 layers; tier 1 allows 2-2", "$.blocks", (), 3, 2)]),
    # tier 2: a column on a centred 4x2 (tier.py's single_column, base_type, within_base)
    "single_column: one brick per layer": (
        RELEASED.tiers[2],
        [brick(*BASE), brick("b", "brick_2x2", -0.016, 0.148, 1), brick("c", "brick_2x2", 0.016, 0.148, 2)],
        [brick(*BASE), brick("b", "brick_2x2", -0.016, 0.148, 1), brick("c", "brick_2x2", 0.016, 0.148, 1)],
        [("layer 1 holds 2 bricks; tier 2 (released profile) is a single column", "$.blocks[2]", ("b", "c"), 2, 1)]),
    "base_type: the base is a 4x2": (
        RELEASED.tiers[2],
        [brick(*BASE), brick("b", "brick_2x2", 0.0, 0.148, 1)],
        [brick("a", "brick_2x2", 0.0, 0.148), brick("b", "brick_2x2", 0.0, 0.148, 1)],
        [("stands on brick_2x2; tier 2 (released profile) stands on one brick_4x2", "$.blocks[0]", ("a",), None,
          None)]),
    "base_type: the base is centred": (
        RELEASED.tiers[2],
        [brick(*BASE), brick("b", "brick_2x2", 0.016, 0.148, 1)],
        # one stud off: within max_center_offset (16 mm), so only the stricter base rule fires
        [brick("a", "brick_4x2", 0.016, 0.148), brick("b", "brick_2x2", 0.016, 0.148, 1)],
        [("a: the base is 16.0 mm off (0, 0.148)", "$.blocks[0].pos", ("a",), 0.016, 0.0)]),
    "within_base": (
        RELEASED.tiers[2],
        [brick(*BASE), brick("b", "brick_2x2", 0.016, 0.148, 1)],
        # y 0.148..0.180 leaves the base's 0.132..0.164, yet the centre is 16 mm off: allowed
        [brick(*BASE), brick("b", "brick_2x2", 0.0, 0.164, 1)],
        [("b: reaches outside the base's footprint (a)", "$.blocks[1].pos", ("b",), None, None)]),
    # a brick above the base that stays within it is at most 16 mm off centre, so the offset rule
    # cannot break alone in the released tier 2; on its own, 16 mm is the boundary that still passes
    "max_center_offset": (ONLY(2, centered_on=(0.0, 0.148), max_center_offset=0.016),
                          [brick(*BASE), brick("b", "brick_2x2", 0.016, 0.148, 1)],
                          [brick(*BASE), brick("b", "brick_2x2", 0.032, 0.148, 1)],
                          [("b: centre is 32.0 mm from (0, 0.148); tier 2 allows 16.0 mm", "$.blocks[1].pos", ("b",),
                            0.032, 0.016)]),
    # tier 4: six bricks on two layers; in the bad one every upper brick sits on one whole 2x2 below
    "min_overhanging_bricks": (
        RELEASED.tiers[4],
        [brick(f"b{i}", "brick_2x2", x, 0.148, k) for i, (x, k) in
         enumerate([(-0.032, 0), (0.0, 0), (0.032, 0), (-0.032, 1), (0.0, 1), (0.048, 1)])],  # b5 half off b2
        [brick(f"b{i}", "brick_2x2", x, 0.148, k) for i, (x, k) in
         enumerate([(-0.032, 0), (0.0, 0), (0.032, 0), (-0.032, 1), (0.0, 1), (0.032, 1)])],
        [("0 bricks overhang (are < 100 % supported); tier 4 (released profile) needs at least 1", "$.blocks", (), 0,
          1)]),
}


@pytest.mark.parametrize("rule", list(CASES))
def test_each_rule_breaks_alone(profile, rule):
    rules, good, bad, want = CASES[rule]
    name = "released" if rules is RELEASED.tiers[rules.tier] else ""
    assert check_tier(make_task(good), profile, rules=rules, profile_name=name) == [], rule
    got = [(f.message, f.location, f.bricks, f.value, f.limit)
           for f in check_tier(make_task(bad), profile, rules=rules, profile_name=name)]
    assert len(got) == len(want), got
    for (msg, loc, bricks, value, limit), (wmsg, wloc, wbricks, wvalue, wlimit) in zip(got, want):
        assert msg.startswith(wmsg), (msg, wmsg)
        assert (loc, tuple(bricks), value, limit) == (wloc, wbricks, pytest.approx(wvalue) if wvalue else wvalue,
                                                     wlimit), msg


def test_one_brick_on_two_is_always_two_bricks_on_a_layer(profile):
    """single_column's 'rests on exactly one' cannot fire without 'one brick per layer': two supporters
    are two bricks on the layer below. A 4x2 across two ground 2x2s breaks both, and nothing else."""
    task = make_task([brick("a", "brick_2x2", -0.016, 0.148), brick("b", "brick_2x2", 0.016, 0.148),
                      brick("c", "brick_4x2", 0.0, 0.148, 1)])
    found = check_tier(task, profile, rules=ONLY(2, single_column=True))
    assert [(f.message.split(";")[0], f.location, f.bricks) for f in found] == [
        ("layer 0 holds 2 bricks", "$.blocks[1]", ("a", "b")), ("c: rests on 2 bricks", "$.blocks[2]", ("c",))]


def test_two_bases(profile):
    """base_type also wants a single ground brick; in the released tier 2 two ground bricks would break
    single_column too, so on its own."""
    task = make_task([brick("a", "brick_4x2", -0.032, 0.148), brick("b", "brick_4x2", 0.032, 0.148),
                      brick("c", "brick_2x2", 0.0, 0.148, 1)])
    (f,) = check_tier(task, profile, rules=ONLY(2, base_type="brick_4x2"))
    assert f.message.startswith("stands on brick_4x2, brick_4x2; tier 2 stands on one brick_4x2")
    assert f.bricks == ("a", "b") and f.location == "$.blocks[0]"
