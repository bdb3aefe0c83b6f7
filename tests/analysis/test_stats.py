"""wbm_gen.analysis.stats and `wbm-gen stats`: facts of the released set, comparison, CLI."""

from __future__ import annotations

import json
import math
from collections import Counter
from pathlib import Path

import pytest
import raw_tasks
from hypothesis import given, settings
from hypothesis import strategies as st

from wbm_gen.analysis.stats import (FEATURES, SetStats, collect_stats, compare_counts, compare_stats,
                                    render_text, tier_of, to_json_dict)
from wbm_gen.cli.main import main
from wbm_gen.model import load_task
from wbm_gen.model.errors import UsageError
from wbm_gen.model.io import dump_yaml
from wbm_gen.model.task import Brick, Task

TIERS = ["1", "2", "3", "4"]


@pytest.fixture(scope="module")
def release(dataset, profile) -> SetStats:
    return collect_stats(dataset, profile)


def _write(path: Path, task: Task) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(dump_yaml(task.to_dict()), encoding="utf-8")
    return path


def _two_brick_task(color: str = "red") -> Task:
    a = Brick("4x2_brick_1", "brick_4x2", "green", (0.0, 0.148, 0.0), (0, 0, 0))
    b = Brick("4x2_brick_2", "brick_4x2", color, (0.0, 0.148, 0.0191), (0, 0, 0))
    ia = Brick("4x2_brick_1", "brick_4x2", "green", (0.30, -0.12, 0.0495), (0, 0, 0))
    ib = Brick("4x2_brick_2", "brick_4x2", color, (0.45, -0.12, 0.0495), (0, 0, 0))
    return Task((a, b), (ia, ib))


# ---------------------------------------------------------------- released-set facts
#
# Every expected count below comes from tests/raw_tasks.py: a brute force over the raw YAML
# dicts (stud cells, layers and supporters counted by hand, pick gaps by shapely) that shares
# no code with wbm_gen. Only the README's headline figures are written out as numbers.


@pytest.fixture(scope="module")
def raw(dataset) -> dict[str, dict]:
    """Per tier, the stats features counted by brute force over the ground-truth files."""
    return {t: raw_tasks.tier_facts(sorted((dataset / "ground_truth" / f"tier{t}").glob("task_*.yaml")))
            for t in TIERS}


def test_release_counts_each_task_once(release, dataset):
    gt = sorted((dataset / "ground_truth").glob("tier*/task_*.yaml"))
    bench = sorted((dataset / "benchmark_tasks").glob("tier*/task_*.yaml"))
    # every benchmark file has a ground-truth twin with the very same blocks, so each of them is a
    # duplicate: the set holds len(gt) tasks, not len(gt) + len(bench)
    twin = {b: dataset / "ground_truth" / b.parent.name / b.name for b in bench}
    twins = [b for b in bench if twin[b].is_file() and raw_tasks.read(b)["blocks"] == raw_tasks.read(twin[b])["blocks"]]
    assert len(twins) == len(bench) == len(gt) == 400  # README: 400 tasks, 100 per tier
    assert release.files == len(gt) + len(bench)
    assert release.tasks == len(gt) and release.twins_skipped == len(twins)
    assert release.skipped == 0 and release.warnings == []
    assert list(release.tiers) == TIERS
    for t in TIERS:
        mine = [f for f in gt if f.parent.name == f"tier{t}"]
        with_initial = sum(1 for f in mine if raw_tasks.read(f).get("initial_blocks"))
        assert release.tiers[t].tasks == len(mine)
        assert release.tiers[t].tasks_with_initial_blocks == with_initial == len(mine)
    assert sum(release.feature("type").values()) == sum(len(raw_tasks.read(f)["blocks"]) for f in gt)


@pytest.mark.parametrize("feature", FEATURES)
def test_release_features_match_a_brute_force_count(release, raw, feature):
    for t in TIERS:
        assert release.feature(feature, t) == raw[t][feature], (t, feature)


def test_release_per_tier_summaries_match_a_brute_force_count(release, raw):
    for t in TIERS:
        ts = release.tiers[t]
        assert ts.partial_support_tasks == raw[t]["partial_support_tasks"], t
        assert ts.min_support_ratio == min(raw[t]["support_ratio"]), t
        assert ts.min_pick_clearance_m == pytest.approx(raw[t]["min_pick_gap"], abs=1e-12), t
    assert release.partial_support_tasks == sum(raw[t]["partial_support_tasks"] for t in TIERS)


def test_release_headline_figures(raw):
    """The README's statements about the data ("Where the paper, the dataset README and the data disagree")."""
    assert raw["1"]["bricks_per_task"] == Counter({2: 100})
    assert raw["2"]["bricks_per_task"] == Counter({2: 20, 3: 60, 4: 20})  # 2-4 bricks, 20 tasks with 2
    for t, (lo, hi) in raw_tasks.TIER_BRICKS.items():
        assert (min(raw[str(t)]["bricks_per_task"]), max(raw[str(t)]["bricks_per_task"])) == (lo, hi)
    # the paper's >= 50 % support rule; an upper brick rests on k of 8 (4x2) or k of 4 (2x2) studs
    ratios = set().union(*(raw[t]["support_ratio"] for t in TIERS))
    assert min(ratios) >= 0.5 and ratios <= {k / 8 for k in range(4, 9)}
    assert raw["4"]["partial_support_tasks"] == 100  # every tier-4 task has an overhang (tier profile)
    assert set().union(*(raw[t]["yaw"] for t in TIERS)) == {0, 90}
    assert min(raw[t]["min_pick_gap"] for t in TIERS) >= 0.03  # the paper's 3 cm pick clearance


def test_to_dict_is_stable_json(release, raw):
    d = to_json_dict(release)
    text = json.dumps(d, allow_nan=False)
    back = json.loads(text)
    s = back["sets"][0]
    assert back["compare"] is None
    assert s["tasks"] == 400 and list(s["tiers"]) == TIERS
    for t in TIERS:
        feats = s["tiers"][t]["features"]
        assert list(feats) == list(FEATURES)
        # JSON keys are the values' labels: ints as "3", ratios as "0.625"
        assert feats["bricks_per_task"] == {str(k): v for k, v in raw[t]["bricks_per_task"].items()}
        assert feats["support_ratio"] == {str(k): v for k, v in raw[t]["support_ratio"].items()}
    assert s["overall"]["partial_support_tasks"] == sum(raw[t]["partial_support_tasks"] for t in TIERS)


# ---------------------------------------------------------------- comparison


def _three_brick_tier2(dataset: Path, out: Path) -> Path:
    """The released tier-2 tasks with 3 bricks, copied under out/tier2."""
    (out / "tier2").mkdir(parents=True, exist_ok=True)
    for f in sorted((dataset / "ground_truth" / "tier2").glob("task_*.yaml")):
        if len(raw_tasks.read(f)["blocks"]) == 3:
            (out / "tier2" / f.name).write_bytes(f.read_bytes())
    return out


# Tier 2's bricks per task, release {2: 20, 3: 60, 4: 20} against its 3-brick subset {3: 60}:
# tvd = 1/2 (|0.2 - 0| + |0.6 - 1| + |0.2 - 0|) = 0.4. Chi-square on [[20, 60, 20], [0, 60, 0]]
# (no bin merged: every column total is >= 5 * 160 / 60): the expected counts r * c / 160 are
# [[12.5, 75, 12.5], [7.5, 45, 7.5]], chi2 = 4.5 + 3 + 4.5 + 7.5 + 5 + 7.5 = 32 on 2 dof, and
# with 2 dof the chi-square survival function is exp(-x / 2): p = exp(-16).
SUBSET_BINS = {"2": [20, 0], "3": [60, 60], "4": [20, 0]}
SUBSET_TVD, SUBSET_CHI2, SUBSET_P = 0.4, 32.0, math.exp(-16)


def test_compare_release_with_a_subset_worked_by_hand(dataset, profile, tmp_path):
    a = collect_stats(dataset / "ground_truth" / "tier2", profile)
    b = collect_stats(_three_brick_tier2(dataset, tmp_path), profile)
    assert b.tasks == 60
    cmp = compare_stats(a, b)
    assert list(cmp) == ["2"] and list(cmp["2"]) == list(FEATURES)
    r = cmp["2"]["bricks_per_task"]
    assert r["bins"] == SUBSET_BINS
    assert r["tvd"] == pytest.approx(SUBSET_TVD, abs=1e-12)
    assert r["chi2"] == pytest.approx(SUBSET_CHI2, rel=1e-12) and r["dof"] == 2
    assert r["p_value"] == pytest.approx(SUBSET_P, rel=1e-9)
    # a tier-2 column has one brick per layer, so its layers per task differ exactly the same way
    assert cmp["2"]["layers_per_task"]["bins"] == SUBSET_BINS


def test_compare_tier1_with_modified_set(dataset, profile, tmp_path):
    """Tier 1 against a copy with a third, red brick stacked on every task: clearly different."""
    for f in sorted((dataset / "ground_truth" / "tier1").glob("task_*.yaml")):
        task = load_task(f)
        top = task.blocks[-1]
        dims = "x".join(str(n) for n in profile.brick_types[top.type].studs)
        extra = Brick(f"{dims}_brick_{len(task.blocks) + 1}", top.type, "red",
                      (top.pos[0], top.pos[1], top.pos[2] + profile.layer_height), top.rotation)
        _write(tmp_path / "tier1" / f.name, Task(task.blocks + (extra,), task.initial_blocks))
    a = collect_stats(dataset / "ground_truth" / "tier1", profile)
    b = collect_stats(tmp_path, profile)
    assert b.tasks == 100 and b.feature("bricks_per_task", "1") == Counter({3: 100})
    cmp = compare_stats(a, b)
    assert list(cmp) == ["1"]
    bricks = cmp["1"]["bricks_per_task"]
    assert bricks["tvd"] == pytest.approx(1.0)
    assert bricks["p_value"] < 1e-6
    assert bricks["bins"] == {"2": [100, 0], "3": [0, 100]}
    color = cmp["1"]["color"]
    assert color["tvd"] > 0.1 and color["p_value"] < 1e-3
    # unchanged initial layouts: indistinguishable
    assert cmp["1"]["min_pick_clearance_mm"]["tvd"] == 0.0
    assert cmp["1"]["min_pick_clearance_mm"]["p_value"] == 1.0


def test_compare_counts_degenerate():
    single = compare_counts(Counter({2: 10}), Counter({2: 7}))
    assert single["tvd"] == 0.0 and single["p_value"] == 1.0 and single["dof"] == 0
    empty = compare_counts(Counter({2: 10}), Counter())
    assert empty["tvd"] is None and empty["p_value"] is None and empty["n"] == [10, 0]
    zeros = compare_counts(Counter({1: 5, 2: 0, 3: 5}), Counter({1: 5, 3: 5, 4: 0}))
    assert list(zeros["bins"]) == ["1", "3"] and zeros["p_value"] == 1.0
    disjoint = compare_counts(Counter({1: 50}), Counter({2: 50}))
    assert disjoint["tvd"] == 1.0 and disjoint["p_value"] < 1e-10
    binned = compare_counts(Counter({33: 1, 34: 2, 41: 1}), Counter({35: 4}), bin_width=5)
    assert binned["bins"] == {"30-35": [3, 0], "35-40": [0, 4], "40-45": [1, 0]}


@settings(max_examples=60, deadline=None)
@given(st.dictionaries(st.integers(0, 6), st.integers(0, 40), max_size=6),
       st.dictionaries(st.integers(0, 6), st.integers(0, 40), max_size=6))
def test_compare_counts_properties(a, b):
    r = compare_counts(Counter(a), Counter(b))
    s = compare_counts(Counter(b), Counter(a))
    if sum(a.values()) == 0 or sum(b.values()) == 0:
        assert r["tvd"] is None and r["p_value"] is None
        return
    assert 0.0 <= r["tvd"] <= 1.0 + 1e-12
    assert 0.0 <= r["p_value"] <= 1.0
    assert r["tvd"] == pytest.approx(s["tvd"]) and r["p_value"] == pytest.approx(s["p_value"])
    assert all(ca + cb > 0 for ca, cb in r["bins"].values())


# ---------------------------------------------------------------- files, tiers, twins


def test_tier_of():
    assert tier_of("x/ground_truth/tier3/task_001.yaml") == "3"
    assert tier_of("tier2/sub/tier4/t.yaml") == "4"
    assert tier_of("x/task_001.yaml") == "unknown"
    assert tier_of("tier3.yaml") == "unknown"


def test_unknown_tier_and_json_key(tmp_path, profile):
    _write(tmp_path / "a.yaml", _two_brick_task())
    s = collect_stats(tmp_path, profile)
    assert list(s.tiers) == ["unknown"]
    t = s.tiers["unknown"]
    assert t.tasks == 1 and t.min_pick_clearance_m == pytest.approx(0.15 - 0.0638, abs=1e-9)
    assert to_json_dict(s)["sets"][0]["tiers"]["unknown"]["features"]["min_pick_clearance_mm"] == {"86": 1}


def test_twins(tmp_path, profile):
    root = tmp_path / "rel"
    _write(root / "ground_truth" / "tier1" / "task_001.yaml", _two_brick_task())
    _write(root / "benchmark_tasks" / "tier1" / "task_001.yaml", _two_brick_task().target_only())
    # a benchmark file without a ground_truth twin is counted
    _write(root / "benchmark_tasks" / "tier1" / "task_002.yaml", _two_brick_task().target_only())
    # twins whose blocks differ: warned about, both counted
    _write(root / "ground_truth" / "tier1" / "task_003.yaml", _two_brick_task("blue"))
    _write(root / "benchmark_tasks" / "tier1" / "task_003.yaml", _two_brick_task("red").target_only())
    s = collect_stats(root, profile)
    assert s.files == 5 and s.twins_skipped == 1 and s.tasks == 4
    assert len(s.warnings) == 1 and "differ" in s.warnings[0] and "task_003" in s.warnings[0]
    assert s.tiers["1"].tasks_with_initial_blocks == 2


def test_missing_path_is_usage_error(tmp_path, profile):
    with pytest.raises(UsageError):
        collect_stats(tmp_path / "nope", profile)


def test_render_text_compact(release):
    text = render_text(release, compare_stats(release, release))
    assert "tier" in text and "partial" in text and "indistinguishable" in text
    assert max(len(line) for line in text.splitlines() if release.label not in line) <= 100


# ---------------------------------------------------------------- CLI


def test_cli_text(dataset, raw, capsys):
    assert main(["stats", str(dataset)]) == 0
    cap = capsys.readouterr()
    assert cap.err == ""
    lines = cap.out.splitlines()
    assert lines[0].startswith(f"{dataset}: 400 tasks from 800 files")
    row2 = next(line for line in lines if line.startswith("2 "))
    assert row2.split()[:5] == ["2", "100", "2-4", "2-4", str(raw["2"]["partial_support_tasks"])]
    assert "2:20 3:60 4:20" in cap.out
    assert f"{min(raw[t]['min_pick_gap'] for t in TIERS):.4f} m" in cap.out


def test_cli_json_compare(dataset, raw, tmp_path, capsys):
    sub = _three_brick_tier2(dataset, tmp_path)
    assert main(["stats", str(dataset), "--compare", str(sub), "--format", "json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert [s["tasks"] for s in d["sets"]] == [400, 60]
    assert d["sets"][0]["overall"]["min_pick_clearance_m"] == pytest.approx(
        min(raw[t]["min_pick_gap"] for t in TIERS), abs=1e-7)
    assert [d["sets"][0]["tiers"][t]["partial_support_tasks"] for t in TIERS] == [
        raw[t]["partial_support_tasks"] for t in TIERS]
    r = d["compare"]["2"]["bricks_per_task"]
    assert r["bins"] == SUBSET_BINS and r["tvd"] == pytest.approx(SUBSET_TVD, abs=1e-12)
    assert r["p_value"] == pytest.approx(SUBSET_P, rel=1e-9)
    for t in ("1", "3", "4"):  # the subset has no such tier: nothing to compare
        assert all(v["tvd"] is None and v["p_value"] is None for v in d["compare"][t].values())


def test_cli_skips_broken_files(tmp_path, capsys):
    _write(tmp_path / "tier1" / "good.yaml", _two_brick_task())
    (tmp_path / "tier1" / "broken.yaml").write_text("blocks: [unclosed\n", encoding="utf-8")
    (tmp_path / "tier1" / "nolist.yaml").write_text("foo: 1\n", encoding="utf-8")
    (tmp_path / "tier1" / "badtype.yaml").write_text(
        dump_yaml({"blocks": [{"name": "x", "type": "brick_9x9", "color": "red", "pos": [0, 0, 0],
                               "rotation": [0, 0, 0]}]}), encoding="utf-8")
    (tmp_path / "tier1" / "notes.txt").write_text("not a task", encoding="utf-8")
    assert main(["stats", str(tmp_path), "--format", "json"]) == 0
    cap = capsys.readouterr()
    warnings = cap.err.strip().splitlines()
    assert len(warnings) == 3
    for name in ("broken.yaml", "nolist.yaml", "badtype.yaml"):
        assert sum(name in w for w in warnings) == 1
    assert "Traceback" not in cap.err
    d = json.loads(cap.out)
    assert d["sets"][0]["tasks"] == 1 and d["sets"][0]["skipped"] == 3


def test_cli_no_tasks(tmp_path, capsys):
    empty = tmp_path / "empty"
    empty.mkdir()
    # a folder with no task file is the wrong path (usage, 2), like every task-set command
    assert main(["stats", str(empty)]) == 2
    assert "no task files" in capsys.readouterr().err
    (empty / "broken.yaml").write_text(":\n  - [\n", encoding="utf-8")
    assert main(["stats", str(empty)]) == 1
    cap = capsys.readouterr()
    assert "broken.yaml" in cap.err and "no task could be read" in cap.err


def test_cli_usage_errors(tmp_path, capsys):
    assert main(["stats", str(tmp_path / "missing")]) == 2
    assert "no such file" in capsys.readouterr().err
    _write(tmp_path / "a.yaml", _two_brick_task())
    assert main(["stats", str(tmp_path / "a.yaml"), "--profile", str(tmp_path / "nope.yaml")]) == 2
    assert main(["stats", str(tmp_path / "a.yaml"), "--format", "xml"]) == 2
