"""Held-out discipline: a training task with the target of an evaluation task is found and refused."""

from __future__ import annotations

import hashlib
import json
import shutil
from pathlib import Path

import pytest
import yaml

from wbm_gen.demos.holdout import default_holdout, overlaps
from wbm_gen.demos.produce import make_dataset
from wbm_gen.demos.synthetic import synthetic_episode
from wbm_gen.model.errors import UsageError
from wbm_gen.model.taskset import load_taskset


def _canonical(path) -> str:
    """The target hash computed here from the YAML, apart from the model's code: sorted-key compact JSON."""
    blocks = yaml.safe_load(path.read_text())["blocks"]
    canon = [{"name": b["name"], "type": b["type"], "color": b["color"], "pos": list(b["pos"]),
              "rotation": list(b["rotation"])} for b in blocks]
    return hashlib.sha256(json.dumps(canon, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


@pytest.fixture
def mixed(dataset, tmp_path):
    """tier1/task_001 of the release as is, and tier1/task_002 with one brick moved by a stud (16 mm)."""
    root = tmp_path / "gen"
    for role in ("benchmark_tasks", "ground_truth"):
        d = root / role / "tier1"
        d.mkdir(parents=True)
        shutil.copy(dataset / role / "tier1" / "task_001.yaml", d / "task_001.yaml")
        doc = yaml.safe_load((dataset / role / "tier1" / "task_002.yaml").read_text())
        doc["blocks"][0]["pos"][0] += 0.016
        (d / "task_002.yaml").write_text(yaml.safe_dump(doc, sort_keys=False))
    return root


def test_overlap_is_the_release_task_with_the_same_target(dataset, mixed):
    found = overlaps(load_taskset(mixed), [dataset])
    assert [o.task for o in found] == ["tier1/task_001"]
    o = found[0]
    assert o.sha256 == _canonical(dataset / "benchmark_tasks" / "tier1" / "task_001.yaml")
    # the held-out file named is one whose target hashes alike (the release repeats tier-1 targets)
    assert _canonical(Path(o.holdout)) == o.sha256
    moved = _canonical(mixed / "ground_truth" / "tier1" / "task_002.yaml")
    assert moved not in {_canonical(p) for p in (dataset / "benchmark_tasks").glob("tier*/task_*.yaml")}


def test_demos_refuses_the_overlap_and_writes_nothing(dataset, mixed, tmp_path):
    with pytest.raises(UsageError) as err:
        make_dataset(mixed, tmp_path / "out", synthetic_episode, cameras=(), holdout=[dataset])
    msg = str(err.value)
    assert msg.startswith("1 task overlap")
    assert str(mixed / "ground_truth" / "tier1" / "task_001.yaml") in msg and "--allow-overlap" in msg
    assert "task_002" not in msg
    assert sorted(p.name for p in tmp_path.iterdir()) == ["gen"]


def test_allow_overlap_writes_and_records_it(dataset, mixed, tmp_path):
    res = make_dataset(mixed, tmp_path / "out", synthetic_episode, cameras=(), holdout=[dataset], allow_overlap=True)
    assert res.episodes == 2
    run = json.loads((tmp_path / "out" / "meta" / "wbm_gen" / "run.json").read_text())
    assert [o["task"] for o in run["overlaps_allowed"]] == ["tier1/task_001"]


def test_the_default_holdout_is_the_release(dataset, monkeypatch):
    monkeypatch.setenv("WBM_DATASET", str(dataset))
    assert default_holdout() == [dataset]
    monkeypatch.setenv("WBM_DATASET", str(dataset / "no-such-folder"))
    assert default_holdout() == []
