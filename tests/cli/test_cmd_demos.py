"""``wbm-gen demos`` and ``demos-info`` from the command line: one message and the documented exit code."""

from __future__ import annotations

import json
import shutil

import pytest

from wbm_gen.cli.main import main


@pytest.fixture
def gen(dataset, tmp_path):
    """Release tier-1 task_001 and tier-3 task_002 (ground truth) in a folder of their own."""
    root = tmp_path / "gen"
    for tier, name in ((1, "task_001"), (3, "task_002")):
        (root / f"tier{tier}").mkdir(parents=True)
        shutil.copy(dataset / "ground_truth" / f"tier{tier}" / f"{name}.yaml", root / f"tier{tier}" / f"{name}.yaml")
    return root


def test_the_scripted_policy_writes_a_state_only_tier1_episode_that_reads_back(dataset, tmp_path, capsys):
    """The default producer: the env's scripted policy on the Panda, recorded at the controller's 20 Hz."""
    import pyarrow.parquet as pq

    d = tmp_path / "d"
    task = dataset / "ground_truth" / "tier1" / "task_001.yaml"
    assert main(["demos", str(task), "-o", str(d), "--holdout", "none", "--cameras", "none"]) == 0
    assert "1 of 1 episodes succeeded (100.0%)" in capsys.readouterr().out
    info = json.loads((d / "meta" / "info.json").read_text())
    rows = pq.read_table(d / "data" / "chunk-000" / "file-000.parquet").to_pylist()
    # 20 Hz rows: the timestamps step by 1/20 s; state = eef pos 3 + quat 4 + fingers 2 + joints 7 + velocities 7
    assert info["fps"] == 20 and len(rows) == info["total_frames"] > 100
    assert [r["frame_index"] for r in rows] == list(range(len(rows)))
    # float32 timestamps (LeRobot's dtype): one ulp at 64 s is 7.6e-6 s
    assert all(abs(r["timestamp"] - r["frame_index"] / 20) < 2e-5 for r in rows)
    assert len(rows[0]["observation.state"]) == 23 and len(rows[0]["action"]) == 7
    assert main(["demos-info", str(d)]) == 0
    # the actions are the controller's 20 Hz deltas: another recording rate is refused, and nothing is written
    assert main(["demos", str(task), "-o", str(tmp_path / "e"), "--holdout", "none", "--cameras", "none",
                 "--fps", "10"]) == 2
    assert "the scripted policy acts at the controller's 20 Hz" in capsys.readouterr().err
    assert not (tmp_path / "e").exists()


def test_release_tasks_are_refused_by_the_default_holdout(gen, tmp_path, capsys):
    assert main(["demos", str(gen), "-o", str(tmp_path / "d"), "--producer", "synthetic"]) == 2
    err = capsys.readouterr().err
    assert "2 tasks overlap the held-out evaluation set" in err and "--allow-overlap" in err


def test_write_then_info_then_refuse_overwrite(gen, tmp_path, capsys):
    d = tmp_path / "d"
    args = ["demos", str(gen), "-o", str(d), "--producer", "synthetic", "--holdout", "none", "--cameras", "none",
            "--episodes-per-task", "2"]
    assert main(args) == 0
    first = capsys.readouterr().out
    assert first.startswith(f"wrote {d}: 4 episodes") and "4 of 4 episodes succeeded (100.0%)" in first
    assert main(["demos-info", str(d), "--format", "json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert (info["episodes"], info["tasks_per_tier"], info["success_rate"], info["findings"]) == \
        (4, {"1": 1, "3": 1}, 1.0, [])
    assert main(args) == 2
    assert "exists; not overwritten (pass --force to replace it)" in capsys.readouterr().err
    assert main(args + ["--resume"]) == 0
    assert "already complete (4 episodes of 4)" in capsys.readouterr().out
    (d / "meta" / "stats.json").unlink()
    assert main(["demos-info", str(d)]) == 1
    assert f"{d / 'meta' / 'stats.json'}: cannot read" in capsys.readouterr().out


def test_option_refusals(gen, tmp_path, capsys):
    assert main(["demos", str(gen), "-o", str(tmp_path / "d"), "--ray-address", "127.0.0.1:6379"]) == 2
    assert "add --backend ray" in capsys.readouterr().err
    assert main(["demos", str(gen), "-o", str(tmp_path / "d"), "--size", "33", "--holdout", "none"]) == 2
    assert "size must be even" in capsys.readouterr().err
    assert main(["demos-info", str(tmp_path / "missing")]) == 2
