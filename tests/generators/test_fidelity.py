"""Generated tasks against the release: the shipped knobs are measured, the distributions match."""

from __future__ import annotations

import json

from wbm_gen.analysis.stats import collect_stats, compare_stats
from wbm_gen.generators import generate, load_generator_params
from wbm_gen.generators.fit import measure
from wbm_gen.model import load_tier_profile


def _int_keys(d):
    return {int(k) if isinstance(k, str) and k.lstrip("-").isdigit() else k: v for k, v in d.items()}


def test_shipped_knobs_are_the_release_measured(dataset):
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
        assert all(v["p_value"] is None or v["p_value"] > 0.01 for v in cmp[tier].values()), cmp[tier]
    for tier in ("3", "4"):
        for feature in ("bricks_per_task", "layers_per_task", "color", "yaw", "min_pick_clearance_mm"):
            assert cmp[tier][feature]["p_value"] > 0.01, (tier, feature, cmp[tier][feature])
