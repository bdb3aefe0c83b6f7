"""Tier generators: determinism, validity, certification, and fidelity to the release."""

from __future__ import annotations

import json

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from wbm_gen.analysis.stats import collect_stats, compare_stats
from wbm_gen.cli.main import main
from wbm_gen.generators import generate, generate_task, load_generator_params
from wbm_gen.generators.fit import measure
from wbm_gen.model import OutputExistsError, load_task, load_tier_profile
from wbm_gen.model.findings import ERROR
from wbm_gen.validators import validate, validate_task


def _tree(root):
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_same_command_gives_byte_identical_files_whatever_the_workers(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    generate(4, 6, 11, a)
    generate(4, 6, 11, b, workers=2)
    assert _tree(a) == _tree(b)
    assert len(_tree(a)) == 13  # 6 benchmark_tasks + 6 ground_truth + manifest


def test_a_task_depends_only_on_seed_tier_and_index(profile):
    assert generate_task(3, 5, 4, profile).task == generate_task(3, 5, 4, profile).task
    assert generate_task(3, 5, 4, profile).task != generate_task(3, 6, 4, profile).task
    assert generate_task(3, 5, 4, profile).task != generate_task(3, 5, 5, profile).task


def test_layout_and_style_match_the_release(tmp_path):
    res = generate(2, 3, 1, tmp_path)
    bench = tmp_path / "benchmark_tasks" / "tier2" / "task_001.yaml"
    truth = tmp_path / "ground_truth" / "tier2" / "task_001.yaml"
    t = load_task(truth)
    assert load_task(bench).blocks == t.blocks and load_task(bench).initial_blocks is None
    assert truth.read_text() == t.dumps() and truth.read_text().startswith("blocks:\n- name: 4x2_brick_1\n")
    assert sorted(b.name for b in t.initial_blocks) == sorted(b.name for b in t.blocks)
    assert all(b.pos[2] == 0.0495 and b.rotation == (0, 0, 0) for b in t.initial_blocks)
    man = json.loads((tmp_path / "manifest_tier2.json").read_text())
    assert man["seed"] == 1 and [e["index"] for e in man["tasks"]] == [1, 2, 3]
    assert len(res.files) == 7


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(1, 4), st.integers(0, 2**32), st.integers(1, 500))
def test_every_generated_task_passes_its_validators_and_is_certified(profile, tier, seed, index):
    from wbm_gen.planner.search import solve
    from wbm_gen.planner.verify import check_plan

    task = generate_task(tier, seed, index, profile).task
    findings = validate_task(task, profile, tier=tier, tier_profile=load_tier_profile("released"))
    assert not [f for f in findings if f.severity == ERROR]
    plan = solve(task.target_only(), profile)
    assert plan.certified
    assert check_plan(task.target_only(), plan, profile).valid


def test_refuses_to_overwrite_without_force(tmp_path):
    generate(1, 2, 0, tmp_path)
    before = _tree(tmp_path)
    with pytest.raises(OutputExistsError):
        generate(1, 2, 0, tmp_path)
    generate(1, 2, 0, tmp_path, force=True)
    assert _tree(tmp_path) == before


def test_bare_command_means_generate(tmp_path, capsys):
    out = tmp_path / "o"
    assert main(["--tier", "3", "-n", "2", "--seed", "9", "-o", str(out)]) == 0
    assert "wrote 2 tier-3 tasks" in capsys.readouterr().out
    assert main(["--tier", "3", "-n", "2", "--seed", "9", "-o", str(out)]) == 2
    assert "--force" in capsys.readouterr().err
    assert main(["generate", "--tier", "9", "-n", "1", "-o", str(out)]) == 2
    assert main(["generate", "--tier", "1", "-n", "0", "-o", str(out)]) == 2
    assert validate([out]).valid


def test_shipped_parameters_are_the_release_measured(dataset):
    import yaml
    from importlib import resources

    shipped = yaml.safe_load(resources.files("wbm_gen.data").joinpath("generators.yaml").read_text())
    measured = measure(dataset)
    for tier, m in measured.items():
        assert shipped["tiers"][tier]["measured"] == json.loads(json.dumps(m), object_hook=_int_keys), tier
    assert set(load_generator_params().tiers) == {1, 2, 3, 4}


def _int_keys(d):
    return {int(k) if isinstance(k, str) and k.lstrip("-").isdigit() else k: v for k, v in d.items()}


def test_generated_tiers_match_the_release_where_the_generator_controls_it(tmp_path, dataset):
    """Brick and layer counts are drawn from the release's joint shapes; a fixed seed keeps this deterministic."""
    for tier in (1, 2, 3, 4):
        generate(tier, 100, 2026, tmp_path)
    cmp = compare_stats(collect_stats([tmp_path]), collect_stats([dataset / "ground_truth"]))
    for tier in ("1", "2"):
        assert all(v["p_value"] is None or v["p_value"] > 0.01 for v in cmp[tier].values()), cmp[tier]
    for tier in ("3", "4"):
        for feature in ("bricks_per_task", "layers_per_task", "color", "yaw", "min_pick_clearance_mm"):
            assert cmp[tier][feature]["p_value"] > 0.01, (tier, feature, cmp[tier][feature])
