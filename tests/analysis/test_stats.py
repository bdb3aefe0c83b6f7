"""wbm_gen.analysis.stats and `wbm-gen stats`: facts of the released set, comparison, CLI."""

from __future__ import annotations

import json
import time
from collections import Counter
from pathlib import Path

import pytest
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


_ELAPSED: dict[str, float] = {}


@pytest.fixture(scope="module")
def release(dataset, profile) -> SetStats:
    t0 = time.perf_counter()
    stats = collect_stats(dataset, profile)
    _ELAPSED["release"] = time.perf_counter() - t0
    return stats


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


def test_release_counts_each_task_once(release):
    assert release.files == 800
    assert release.tasks == 400
    assert release.twins_skipped == 400
    assert release.skipped == 0 and release.warnings == []
    assert list(release.tiers) == TIERS
    for t in TIERS:
        assert release.tiers[t].tasks == 100
        assert release.tiers[t].tasks_with_initial_blocks == 100
    assert sum(release.feature("type").values()) == 2009


def test_release_bricks_per_task(release):
    assert release.feature("bricks_per_task", "1") == Counter({2: 100})
    assert release.feature("bricks_per_task", "2") == Counter({2: 20, 3: 60, 4: 20})
    b3 = release.feature("bricks_per_task", "3")
    b4 = release.feature("bricks_per_task", "4")
    assert (min(b3), max(b3)) == (4, 11)
    assert (min(b4), max(b4)) == (6, 12)
    assert set(release.feature("layers_per_task", "1")) == {2}
    assert set(release.feature("layers_per_task", "2")) == {2, 3, 4}
    assert max(release.feature("layers_per_task")) == 5


def test_release_support(release):
    ratios = release.feature("support_ratio")
    assert min(ratios) >= 0.5
    assert set(ratios) == {0.5, 0.625, 0.75, 0.875, 1.0}
    assert release.min_support_ratio == 0.5
    assert release.feature("support_ratio", "2")[0.5] == 71
    assert sum(release.feature("support_ratio", "2").values()) == 200
    assert [release.tiers[t].partial_support_tasks for t in TIERS] == [0, 61, 90, 100]
    assert set(release.feature("supporters_per_brick", "2")) == {1}
    assert max(release.feature("supporters_per_brick", "3")) == 4
    assert max(release.feature("supporters_per_brick", "4")) == 5


def test_release_mix(release):
    assert set(release.feature("type")) == {"brick_4x2", "brick_2x2"}
    assert set(release.feature("color")) == {"red", "blue", "green", "yellow"}
    assert set(release.feature("yaw")) == {0, 90}
    assert max(release.feature("footprint_span_studs")) <= 24


def test_release_min_pick_clearance(release):
    m = release.min_pick_clearance_m
    assert m is not None and 0.03 <= m < 0.034
    assert m == pytest.approx(0.033, abs=5e-4)
    assert min(release.feature("min_pick_clearance_mm")) == 33
    for t in TIERS:
        assert sum(release.feature("min_pick_clearance_mm", t).values()) == 100


def test_collect_is_fast(release):
    assert _ELAPSED["release"] < 10.0  # about 1 s for the 800 released files


def test_to_dict_is_stable_json(release):
    d = to_json_dict(release)
    text = json.dumps(d, allow_nan=False)
    back = json.loads(text)
    s = back["sets"][0]
    assert back["compare"] is None
    assert s["tasks"] == 400 and list(s["tiers"]) == TIERS
    for t in TIERS:
        assert list(s["tiers"][t]["features"]) == list(FEATURES)
    assert s["tiers"]["2"]["features"]["bricks_per_task"] == {"2": 20, "3": 60, "4": 20}
    assert s["tiers"]["3"]["features"]["support_ratio"]["0.625"] == 10
    assert s["overall"]["partial_support_tasks"] == 251


# ---------------------------------------------------------------- comparison


def test_compare_release_with_itself(release):
    cmp = compare_stats(release, release)
    assert list(cmp) == TIERS
    for t in TIERS:
        assert list(cmp[t]) == list(FEATURES)
        for name, r in cmp[t].items():
            assert r["tvd"] == 0.0, (t, name)
            assert r["p_value"] == 1.0, (t, name)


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


def test_cli_text(dataset, capsys):
    assert main(["stats", str(dataset)]) == 0
    cap = capsys.readouterr()
    assert cap.err == ""
    lines = cap.out.splitlines()
    assert lines[0].startswith(f"{dataset}: 400 tasks from 800 files")
    row2 = next(line for line in lines if line.startswith("2 "))
    assert row2.split()[:5] == ["2", "100", "2-4", "2-4", "61"]
    assert "2:20 3:60 4:20" in cap.out
    assert "0.0330 m" in cap.out


def test_cli_json_compare(dataset, capsys):
    assert main(["stats", str(dataset), "--compare", str(dataset), "--format", "json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert [s["tasks"] for s in d["sets"]] == [400, 400]
    assert d["sets"][0]["overall"]["min_pick_clearance_m"] == pytest.approx(0.033, abs=5e-4)
    assert [d["sets"][0]["tiers"][t]["partial_support_tasks"] for t in TIERS] == [0, 61, 90, 100]
    for t in TIERS:
        for r in d["compare"][t].values():
            assert r["tvd"] == 0.0 and r["p_value"] == 1.0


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
