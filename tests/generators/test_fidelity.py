"""Generated tasks against the release: the shipped knobs are measured, the distributions match."""

from __future__ import annotations

import json

import raw_tasks
import yaml

from wbm_gen.analysis.stats import FEATURES, collect_stats, compare_stats
from wbm_gen.generators import generate, load_generator_params
from wbm_gen.generators.fit import measure
from wbm_gen.model import load_tier_profile


def _int_keys(d):
    return {int(k) if isinstance(k, str) and k.lstrip("-").isdigit() else k: v for k, v in d.items()}


def _brick(name, kind, x, y, k, yaw):
    return {"name": name, "type": kind, "color": "red", "pos": [x, y, round(k * raw_tasks.LAYER, 4)],
            "rotation": [0, 0, yaw]}


def test_measure_on_a_set_worked_by_hand(tmp_path):
    # Task A: a 4x2 (yaw 0) on the ground, a 2x2 on it inside its footprint: "1 1", span 4 studs,
    #   the 2x2 on all 4 of its studs with one supporter ("brick_2x2 1.0 1").
    # Task B: a 4x2 turned 90 at x = 0 covers stud columns x in [-0.016, 0.016]; a 2x2 at x = 0.016
    #   covers [0, 0.032]: half its studs hang past the 4x2 ("brick_2x2 0.5 1"); x extent 3 studs,
    #   y extent 4, so span 4. Yaws: A 0, 0; B 90, 0.
    d = tmp_path / "benchmark_tasks" / "tier2"
    d.mkdir(parents=True)
    a = [_brick("4x2_brick_1", "brick_4x2", 0.0, 0.148, 0, 0), _brick("2x2_brick_2", "brick_2x2", 0.016, 0.148, 1, 0)]
    b = [_brick("4x2_brick_1", "brick_4x2", 0.0, 0.148, 0, 90), _brick("2x2_brick_2", "brick_2x2", 0.016, 0.148, 1, 0)]
    for name, blocks in (("task_001", a), ("task_002", b)):
        (d / f"{name}.yaml").write_text(yaml.safe_dump({"blocks": blocks}), encoding="utf-8")
    hand = {"shapes": {"1 1": 2}, "span_studs": {4: 2}, "yaw_weights": {0: 3, 90: 1},
            "types": {0: {"brick_4x2": 2}, 1: {"brick_2x2": 2}},
            "support": {1: {"brick_2x2 1.0 1": 1, "brick_2x2 0.5 1": 1}}}
    assert measure(tmp_path) == {2: hand}
    assert raw_tasks.measure_tier(sorted(d.glob("*.yaml"))) == hand  # the brute force below agrees too


def test_measure_matches_a_brute_force_over_the_raw_release(dataset):
    """fit.measure against tests/raw_tasks.py: stud cells, layers and supporters counted by hand."""
    measured = measure(dataset)
    assert sorted(measured) == [1, 2, 3, 4]
    for tier, m in measured.items():
        files = sorted((dataset / "benchmark_tasks" / f"tier{tier}").glob("*.yaml"))
        assert len(files) == 100
        assert m == raw_tasks.measure_tier(files), tier


def test_shipped_knobs_are_the_release_measured(dataset):
    """generators.yaml's measured sections are the release's distributions (checked by brute force above)."""
    shipped = load_tier_profile("released").data
    for tier, m in measure(dataset).items():
        assert shipped["tiers"][tier]["generator"]["measured"] == json.loads(json.dumps(m), object_hook=_int_keys)
    assert set(load_generator_params().tiers) == {1, 2, 3, 4}


def test_generated_tiers_match_the_release_where_the_generator_controls_it(tmp_path, dataset):
    """A fixed seed keeps this deterministic: it checks the knobs, not luck."""
    for tier in (1, 2, 3, 4):
        generate(tier, 100, 2026, tmp_path)
    cmp = compare_stats(collect_stats([tmp_path]), collect_stats([dataset / "ground_truth"]))
    for tier in ("1", "2"):
        # both sides have 100 tasks, so every feature has a p-value (None would mean an empty side)
        assert list(cmp[tier]) == list(FEATURES)
        assert all(v["p_value"] is not None and v["p_value"] > 0.01 for v in cmp[tier].values()), cmp[tier]
    for tier in ("3", "4"):
        for feature in ("bricks_per_task", "layers_per_task", "color", "yaw", "min_pick_clearance_mm"):
            assert cmp[tier][feature]["p_value"] > 0.01, (tier, feature, cmp[tier][feature])
