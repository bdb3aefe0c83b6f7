"""Task sets: release roots paired into tasks, one tier rule and one key rule for every command."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from wbm_gen.cli.main import main
from wbm_gen.model import UsageError
from wbm_gen.model.taskset import discover_files, key_tier, load_taskset, role_of, task_key, tier_from_path

VALID = Path(__file__).resolve().parents[1] / "data" / "valid"


def _release_copy(dataset: Path, root: Path, keys=("tier1/task_001", "tier1/task_002", "tier3/task_010",
                                                    "tier4/task_002")) -> Path:
    """A temporary folder in the release layout holding a few released tasks (never committed)."""
    for k in keys:
        for part in ("benchmark_tasks", "ground_truth"):
            dst = root / part / f"{k}.yaml"
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(dataset / part / f"{k}.yaml", dst)
    return root


def test_a_release_root_is_one_task_per_twin_pair(dataset, tmp_path):
    root = _release_copy(dataset, tmp_path / "rel")
    ts = load_taskset(root)
    assert [t.key for t in ts] == ["tier1/task_001", "tier1/task_002", "tier3/task_010", "tier4/task_002"]
    assert [t.tier for t in ts] == [1, 1, 3, 4]
    for t in ts:
        assert t.target == root / "benchmark_tasks" / f"{t.key}.yaml"
        assert t.ground_truth == root / "ground_truth" / f"{t.key}.yaml"
        assert t.path == t.ground_truth and t.solver_input == t.target and not t.target_only


def test_the_whole_release_is_400_tasks_from_800_files(dataset):
    ts = load_taskset(dataset)
    assert len(ts) == 400 and sum(len(t.files) for t in ts) == 800
    assert {t.tier for t in ts} == {1, 2, 3, 4} and len(ts.filter([4])) == 100
    # each tier's tasks are task_001 .. task_100 in numeric order
    assert [t.key for t in ts.filter([2])] == [f"tier2/task_{i:03d}" for i in range(1, 101)]


def test_one_side_of_the_release_is_target_only_tasks(dataset):
    ts = load_taskset(dataset / "benchmark_tasks" / "tier1")
    assert len(ts) == 100 and all(t.target_only for t in ts)


@pytest.mark.parametrize("folder, tier", [("tier3", 3), ("Tier3", 3), ("TIER_3", 3), ("tier-3", 3),
                                          ("tier12", 12), ("tiers", None), ("tier3a", None), ("my_tier3", None)])
def test_tier_folder_spellings(tmp_path, folder, tier):
    p = tmp_path / "x" / folder / "t.yaml"
    assert tier_from_path(p) == tier
    assert task_key(p) == (f"tier{tier}/t" if tier is not None else "t")


def test_the_innermost_tier_folder_wins_and_the_file_name_is_not_a_folder(tmp_path):
    assert tier_from_path(tmp_path / "tier2" / "sub" / "tier4" / "t.yaml") == 4
    assert task_key(tmp_path / "tier2" / "sub" / "t.yaml") == "tier2/sub/t"
    assert tier_from_path(tmp_path / "tier3.yaml") is None


def test_keys_drop_the_final_suffix_and_untiered_keys_are_relative_to_the_walk_root(tmp_path):
    assert task_key(tmp_path / "out" / "tier1" / "task_001.final.yaml") == "tier1/task_001"
    assert task_key(tmp_path / "mine" / "a" / "b.json", tmp_path / "mine") == "a/b"
    assert key_tier("tier7/x") == 7 and key_tier("x") is None and key_tier("tier7") is None


@settings(max_examples=60, deadline=None)
@given(st.lists(st.sampled_from(["a", "tier1", "Tier2", "tier_3", "tier-4", "tiers", "x1", "TIER10"]),
                min_size=0, max_size=4),
       st.sampled_from(["task_001.yaml", "t.json", "tier9.yaml", "task_001.final.yaml"]))
def test_every_command_reads_the_same_tier_off_a_path(folders, name):
    from wbm_gen.analysis.stats import tier_of as stats_tier
    from wbm_gen.scoring import tier_of as score_tier
    from wbm_gen.validators import tier_from_path as validator_tier

    p = Path("/nonexistent-root", *folders, name)
    # brute force, independent of the module: the last folder matching tier, optional _/-, digits
    expect = None
    for f in folders:
        low = f.lower()
        rest = low[4:].lstrip("_-") if low.startswith("tier") else ""
        if rest.isdigit() and len(low[4:]) - len(rest) <= 1:
            expect = int(rest)
    assert tier_from_path(p) == expect == validator_tier(p) == score_tier(task_key(p))
    assert stats_tier(p) == ("unknown" if expect is None else str(expect))


def test_two_inputs_that_are_one_task_are_a_usage_error_naming_both(dataset, tmp_path):
    a = _release_copy(dataset, tmp_path / "a", ["tier1/task_001"])
    b = _release_copy(dataset, tmp_path / "b", ["tier1/task_001"])
    with pytest.raises(UsageError) as exc:
        load_taskset(a / "ground_truth", b / "ground_truth")
    assert str(a / "ground_truth" / "tier1" / "task_001.yaml") in str(exc.value)
    assert str(b / "ground_truth" / "tier1" / "task_001.yaml") in str(exc.value)
    # but the two halves of one task, passed separately, are one task
    ts = load_taskset(a / "benchmark_tasks", a / "ground_truth")
    assert len(ts) == 1 and ts[0].target is not None and ts[0].ground_truth is not None


@pytest.mark.parametrize("argv", [["solve", "{a}", "{b}"], ["stats", "{glob}"], ["run", "{a}", "{b}"]])
def test_every_task_command_refuses_one_task_twice(dataset, tmp_path, capsys, argv):
    a = _release_copy(dataset, tmp_path / "a", ["tier1/task_001"]) / "ground_truth"
    b = _release_copy(dataset, tmp_path / "b", ["tier1/task_001"]) / "ground_truth"
    rc = main([x.format(a=a, b=b, glob=tmp_path / "*" / "ground_truth") for x in argv])
    err = capsys.readouterr().err
    assert rc == 2 and "same task tier1/task_001" in err and str(a) in err and str(b) in err


def test_score_refuses_two_final_states_of_one_task(dataset, tmp_path, capsys):
    root = _release_copy(dataset, tmp_path / "rel", ["tier1/task_001"])
    fs = tmp_path / "fs"
    for name in ("tier1/task_001.yaml", "tier1/task_001.final.yaml"):
        (fs / name).parent.mkdir(parents=True, exist_ok=True)
        (fs / name).write_text("blocks: []\n")
    rc = main(["score", "--ground-truth", str(root), "--final-states", str(fs)])
    err = capsys.readouterr().err
    assert rc == 2 and "task_001.yaml" in err and "task_001.final.yaml" in err


def test_globs_are_expanded_and_a_pattern_that_matches_nothing_is_an_error(dataset, tmp_path):
    root = _release_copy(dataset, tmp_path / "rel")
    ts = load_taskset(str(root / "ground_truth" / "tier*" / "task_00[12].yaml"))
    assert [t.key for t in ts] == ["tier1/task_001", "tier1/task_002", "tier4/task_002"]
    assert len(load_taskset(str(root / "**" / "task_010.yaml"))) == 1  # ** recurses; twins paired
    with pytest.raises(UsageError, match="no file or folder matches"):
        load_taskset(str(root / "*.nothing"))
    with pytest.raises(UsageError, match="no such file"):
        load_taskset(root / "missing.yaml")


def test_a_task_set_skips_the_final_states_kept_beside_its_tasks(dataset, tmp_path):
    root = _release_copy(dataset, tmp_path / "rel", ["tier1/task_001"])
    (root / "final_states" / "tier1").mkdir(parents=True)
    (root / "final_states" / "tier1" / "task_001.yaml").write_text("blocks: []\n")
    (root / "run" / "tier1").mkdir(parents=True)
    (root / "run" / "tier1" / "task_001.final.yaml").write_text("blocks: []\n")
    assert len(discover_files([root])) == 4  # validate looks at every file
    (t,) = load_taskset(root)
    assert t.files == (root / "benchmark_tasks" / "tier1" / "task_001.yaml",
                       root / "ground_truth" / "tier1" / "task_001.yaml")


def test_roles_come_from_the_innermost_release_folder(tmp_path):
    assert role_of(tmp_path / "ground_truth" / "benchmark_tasks" / "tier1" / "t.yaml") == "target"
    assert role_of(tmp_path / "benchmark_tasks" / "ground_truth" / "t.yaml") == "ground_truth"
    assert role_of(tmp_path / "mine" / "t.yaml") is None


def test_solve_a_release_root_certifies_400_tasks_into_tier_folders(dataset, tmp_path, capsys):
    out = tmp_path / "P"
    rc = main(["solve", str(dataset), "-o", str(out), "--format", "json", "--workers", "2"])
    doc = json.loads(capsys.readouterr().out)
    # 3 released tasks are certified infeasible (README): the exit code says so
    assert rc == 1 and len(doc["tasks"]) == 400 and doc["tiers"][-1]["tasks"] == 400
    plans = sorted(p.relative_to(out).as_posix() for p in out.rglob("*.plan.yaml"))
    assert plans == [f"tier{t}/task_{i:03d}.plan.yaml" for t in (1, 2, 3, 4) for i in range(1, 101)]
    # the solver read each task's target-only file (its input), once
    assert {Path(t["path"]).parts[-3] for t in doc["tasks"]} == {"benchmark_tasks"}


def test_solve_a_tier_folder_keeps_the_tier_folder_in_the_plan_path(dataset, tmp_path, capsys):
    root = _release_copy(dataset, tmp_path / "rel", ["tier1/task_001"])
    assert main(["solve", str(root / "ground_truth" / "tier1"), "-o", str(tmp_path / "P")]) == 0
    assert (tmp_path / "P" / "tier1" / "task_001.plan.yaml").is_file()
    assert "tier1/task_001  certified" in capsys.readouterr().out


def test_run_refuses_a_target_only_task_in_one_line(dataset, tmp_path, capsys):
    rc = main(["run", str(dataset / "benchmark_tasks" / "tier1" / "task_001.yaml"), "-q"])
    err = capsys.readouterr().err
    assert rc == 2 and len(err.strip().splitlines()) == 1 and "target-only" in err and "ground_truth" in err


def test_stats_counts_a_release_copy_once_per_task(dataset, tmp_path, capsys):
    root = _release_copy(dataset, tmp_path / "rel")
    assert main(["stats", str(root), "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    (s,) = doc["sets"] if "sets" in doc else [doc]
    tasks = sum(t["tasks"] for t in s["tiers"].values())
    assert tasks == 4


def test_a_symlinked_file_takes_the_tier_of_the_folder_it_is_listed_in(dataset, tmp_path):
    (tmp_path / "mine" / "tier3").mkdir(parents=True)
    link = tmp_path / "mine" / "tier3" / "t.yaml"
    link.symlink_to(dataset / "ground_truth" / "tier1" / "task_001.yaml")
    assert tier_from_path(link) == 3 and task_key(link) == "tier3/t"
    assert tier_from_path(tmp_path / "tier2" / ".." / "x.yaml") is None  # '..' is resolved lexically
