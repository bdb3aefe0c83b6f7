"""Tier generators: determinism, validity, certification, output layout, resume, layouts."""

from __future__ import annotations

import networkx as nx
import pytest
import raw_tasks
from hypothesis import HealthCheck, given, settings, strategies as st
from shapely.geometry import box

from wbm_gen.cli.main import main
from wbm_gen.generators import GenOptions, generate, generate_task
from wbm_gen.generators import run as run_mod
from wbm_gen.model import OutputExistsError, UsageError, load_plan, load_task, load_yaml_file
from wbm_gen.planner import check_plan
from wbm_gen.validators import validate
from wbm_gen.validators.mesh import fcl_overlapping_pairs, fcl_stud_body_conflicts


def _tree(root):
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_same_command_gives_byte_identical_files_whatever_the_workers(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    generate(4, 6, 11, a, workers=1)
    generate(4, 6, 11, b, workers=2)
    assert _tree(a) == _tree(b)
    assert len(_tree(a)) == 19  # 6 x (benchmark task, ground truth, plan) + manifest


def test_start_reproduces_a_slice_of_the_full_run(tmp_path):
    generate(3, 6, 5, tmp_path / "full", workers=1)
    generate(3, 2, 5, tmp_path / "part", workers=1, start=4)
    full, part = _tree(tmp_path / "full"), _tree(tmp_path / "part")
    for name in ("task_004", "task_005"):
        for kind in ("benchmark_tasks", "ground_truth"):
            assert part[f"{kind}/tier3/{name}.yaml"] == full[f"{kind}/tier3/{name}.yaml"]
    assert generate_task(3, 5, 4).task != generate_task(3, 6, 4).task


def test_layout_style_plans_and_manifest(tmp_path):
    res = generate(2, 3, 1, tmp_path, workers=1)
    bench = tmp_path / "benchmark_tasks" / "tier2" / "task_001.yaml"
    truth = tmp_path / "ground_truth" / "tier2" / "task_001.yaml"
    t = load_task(truth)
    assert load_task(bench).blocks == t.blocks and load_task(bench).initial_blocks is None
    assert truth.read_text() == t.dumps() and truth.read_text().startswith("blocks:\n- name: 4x2_brick_1\n")
    assert sorted(b.name for b in t.initial_blocks) == sorted(b.name for b in t.blocks)
    assert all(b.pos[2] == 0.0495 and b.rotation == (0, 0, 0) for b in t.initial_blocks)
    plan = load_plan(tmp_path / "plans" / "tier2" / "task_001.plan.yaml")
    assert plan.certified and plan.planning_ms is None and plan.task_path == "benchmark_tasks/tier2/task_001.yaml"
    assert check_plan(t.target_only(), plan).valid
    man = load_yaml_file(tmp_path / "manifest.yaml").data
    r = man["runs"]["tier2"]
    assert r["command"] == "wbm-gen generate --tier 2 -n 3 --seed 1" and r["status"] == "complete"
    assert [e["index"] for e in r["tasks"]] == [1, 2, 3] and r["tasks"][0]["seed"] == [1, 2, 1]
    assert r["tasks"][0]["orders"] == 1 and r["tasks"][0]["certificate"]["status"] == "certified"
    assert len(r["workspace_profile"]["sha256"]) == 64
    s = res.summary()
    assert s["tasks"] == 3 and 0 < s["acceptance"] <= 1


def test_tiers_share_one_output_folder(tmp_path):
    generate(1, 2, 0, tmp_path, workers=1)
    generate(2, 2, 0, tmp_path, workers=1)
    runs = load_yaml_file(tmp_path / "manifest.yaml").data["runs"]
    assert set(runs) == {"tier1", "tier2"}
    assert validate([tmp_path]).valid


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(1, 4), st.integers(0, 2**32), st.integers(1, 500))
def test_every_generated_task_is_sound_by_independent_checks(profile, tier, seed, index):
    """generate_task keeps a draw only if wbm_gen's validators and solver accept it; re-running those
    would prove nothing. This checks the kept task with code that shares nothing with them: stud cells,
    connectivity (networkx) and support counted by hand from the raw dict (tests/raw_tasks.py),
    overlap by python-fcl on trimesh bodies (validators/mesh.py), pick gaps by shapely, and
    buildability by check_plan's forward replay of the certificate (planner/verify.py)."""
    g = generate_task(tier, seed, index, profile)
    data = g.task.to_dict()
    blocks = data["blocks"]
    lo, hi = raw_tasks.TIER_BRICKS[tier]
    assert lo <= len(blocks) <= hi
    assert nx.is_connected(raw_tasks.stud_graph(blocks))
    assert raw_tasks.shared_cells(blocks) == []
    assert all(s[1] >= 0.5 for s in raw_tasks.support(blocks) if s is not None)  # the paper's 50 % rule
    assert fcl_overlapping_pairs(g.task.blocks, profile) == []
    assert fcl_stud_body_conflicts(g.task.blocks, profile) == []
    initial = data["initial_blocks"]
    assert sorted((b["name"], b["type"], b["color"]) for b in initial) == sorted(
        (b["name"], b["type"], b["color"]) for b in blocks)
    assert all(b["pos"][2] == 0.0495 for b in initial)  # flat at the release's pick height
    assert raw_tasks.min_pick_gap(initial) >= 0.03  # the paper's 3 cm pick clearance
    target = g.task.target_only()
    assert g.plan.certified and sorted(s.name for s in g.plan.steps) == sorted(b["name"] for b in blocks)
    check = check_plan(target, g.plan, profile)
    assert check.valid, [str(v) for v in check.violations]


def test_refuses_to_overwrite_without_force(tmp_path):
    generate(1, 2, 0, tmp_path, workers=1)
    before = _tree(tmp_path)
    with pytest.raises(OutputExistsError):
        generate(1, 2, 0, tmp_path, workers=1)
    generate(1, 2, 0, tmp_path, workers=1, force=True)
    assert _tree(tmp_path) == before


def test_interrupted_run_leaves_complete_files_and_resumes(tmp_path, monkeypatch):
    whole = tmp_path / "whole"
    generate(3, 5, 3, whole, workers=1)
    calls = {"n": 0}
    real = run_mod._commit_task

    def flaky(out, files, force):
        if calls["n"] == 3:
            raise KeyboardInterrupt
        calls["n"] += 1
        return real(out, files, force)

    cut = tmp_path / "cut"
    monkeypatch.setattr(run_mod, "_commit_task", flaky)
    with pytest.raises(KeyboardInterrupt):
        generate(3, 5, 3, cut, workers=1)
    monkeypatch.setattr(run_mod, "_commit_task", real)
    r = load_yaml_file(cut / "manifest.yaml").data["runs"]["tier3"]
    assert r["status"] == "interrupted" and r["completed"] == 3
    assert len(list((cut / "ground_truth").rglob("*.yaml"))) == 3
    assert not list(cut.rglob("*.tmp"))
    with pytest.raises(OutputExistsError):
        generate(3, 5, 3, cut, workers=1)
    res = generate(3, 5, 3, cut, workers=1, resume=True)
    assert res.skipped == [1, 2, 3] and [t.index for t in res.tasks] == [4, 5]
    assert _tree(cut) == _tree(whole)
    with pytest.raises(UsageError, match="same options"):
        generate(3, 5, 4, cut, workers=1, resume=True)


def test_free_layout_random_yaw_and_distractors(tmp_path, profile):
    opts = GenOptions(layout="free", initial_yaw="random", distractors=4)
    g = generate_task(4, 8, 2, profile, options=opts)
    names = {b.name for b in g.task.blocks}
    extra = [b for b in g.task.initial_blocks if b.name not in names]
    assert len(extra) == 4 and all("_distractor_" in b.name for b in extra)
    assert any(b.yaw % 90 for b in g.task.initial_blocks)
    # checked outside the validators generate_task ran: shapely gaps, and every body inside the pick
    # area x 0.056..0.824, y -0.428..-0.044 (two 24x24 plates side by side, workspace.yaml)
    initial = g.task.to_dict()["initial_blocks"]
    assert raw_tasks.min_pick_gap(initial) >= 0.03
    area = box(0.056, -0.428, 0.824, -0.044)
    assert all(area.contains(raw_tasks.body_polygon(b)) for b in initial)


def test_layouts_that_cannot_fit_are_clear_errors(profile):
    with pytest.raises(UsageError, match="12 pick slots"):
        generate_task(4, 1, 1, profile, options=GenOptions(distractors=12))
    with pytest.raises(UsageError, match="needs --layout free"):
        generate_task(1, 1, 1, profile, options=GenOptions(initial_yaw="random"))
    with pytest.raises(UsageError, match="cannot lay out"):
        generate_task(1, 1, 1, profile, options=GenOptions(layout="free", distractors=60))


def test_attempt_bound_names_the_setting(profile):
    with pytest.raises(UsageError) as exc:
        generate_task(4, 1, 24, profile, options=GenOptions(max_attempts=1))
    assert "--max-attempts" in str(exc.value) or exc.value.hint and "--max-attempts" in exc.value.hint


def test_bare_command_means_generate(tmp_path, capsys):
    out = tmp_path / "o"
    assert main(["--tier", "3", "-n", "2", "--seed", "9", "-o", str(out), "--workers", "1"]) == 0
    text = capsys.readouterr().out
    assert "accepted" in text and str(out) in text
    assert main(["--tier", "3", "-n", "2", "--seed", "9", "-o", str(out)]) == 2
    assert "--force" in capsys.readouterr().err
    assert main(["generate", "--tier", "9", "-n", "1", "-o", str(out)]) == 2
    assert main(["generate", "--tier", "1", "-n", "0", "-o", str(out)]) == 2
    assert main(["generate", "--tier", "1", "-n", "1", "--tier-profile", "paper", "-o", str(out / "p")]) == 2
    assert validate([out]).valid
