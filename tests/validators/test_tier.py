"""``tier``: the rules of the released and paper tier profiles, and where the tier comes from."""

from __future__ import annotations

from validator_helpers import brick

from wbm_gen.model import load_tier_profile, make_task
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
