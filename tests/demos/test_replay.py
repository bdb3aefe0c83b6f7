"""``wbm-gen eval TASK --policy scripted --seed S`` replays episode i of ``wbm-gen demos TASK --seed S``."""

from __future__ import annotations

import json

import pyarrow.parquet as pq
import yaml

from wbm_gen.cli.main import main

#: The step log's precision (``wbm-gen eval`` writes each action to 6 decimals).
DECIMALS = 6


def _jsonl(path):
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


def _rounded(rows):
    return [[round(float(v), DECIMALS) for v in row] for row in rows]


def test_eval_with_the_demos_seed_takes_the_demos_actions_and_leaves_its_final_state(dataset, tmp_path, capsys):
    task = str(dataset / "ground_truth" / "tier1" / "task_001.yaml")
    demos, evals = tmp_path / "demos", tmp_path / "eval"
    assert main(["demos", task, "-o", str(demos), "--seed", "3", "--cameras", "none", "--holdout", "none", "-q"]) == 0
    assert main(["eval", task, "--policy", "scripted", "--seed", "3", "-o", str(evals), "-q"]) == 0
    capsys.readouterr()

    actions = pq.read_table(demos / "data" / "chunk-000" / "file-000.parquet").column("action").to_pylist()
    (episode,) = _jsonl(demos / "meta" / "wbm_gen" / "episodes.jsonl")
    record = json.loads((evals / "tier1" / "task_001.run.json").read_text())
    assert record["seed"] == episode["seed"]
    # every action, in order: the same count, and the same values to the log's precision
    assert len(record["log"]) == len(actions) == episode["length"]
    assert _rounded(r["action"] for r in record["log"]) == _rounded(actions)
    # the same end: every brick where the demonstration left it (the final states' own rounding), no contact
    final = yaml.safe_load((evals / "tier1" / "task_001.final.yaml").read_text())
    assert final["blocks"] == episode["final_state"]["blocks"]
    assert final.get("robot_contact") == episode["final_state"].get("robot_contact")
    assert record["score"]["success"] is episode["success"] is True


def test_every_episode_of_a_task_is_seeded_alike_in_demos_and_eval(dataset, tmp_path, capsys):
    # the synthetic producer and 2 eval steps: cheap, and enough to see episode i get the same seed in both
    task = str(dataset / "ground_truth" / "tier1" / "task_002.yaml")
    demos, evals = tmp_path / "demos", tmp_path / "eval"
    assert main(["demos", task, "-o", str(demos), "--seed", "8", "--episodes-per-task", "3", "--cameras", "none",
                 "--producer", "synthetic", "--holdout", "none", "-q"]) == 0
    assert main(["eval", task, "--policy", "random", "--seed", "8", "--episodes-per-task", "3", "--max-steps", "2",
                 "-o", str(evals), "-q"]) == 0
    capsys.readouterr()
    listed = {(e["task_key"], e["task_episode"]): e["seed"] for e in _jsonl(demos / "meta" / "wbm_gen" /
                                                                           "episodes.jsonl")}
    ran = {}
    for k in range(3):
        rec = json.loads((evals / f"episode_{k}" / "tier1" / "task_002.run.json").read_text())
        ran[rec["task"], rec["episode"]] = rec["seed"]
    assert ran == listed and len(set(ran.values())) == 3

    assert main(["demos-info", str(demos), "--format", "json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["run_seed"] == 8
    assert [(e["episode_index"], e["task"], e["task_episode"], e["seed"]) for e in info["seeds"]] == \
        [(k, "tier1/task_002", k, listed["tier1/task_002", k]) for k in range(3)]
    assert main(["demos-info", str(demos)]) == 0
    text = capsys.readouterr().out
    assert "episode seeds (run seed 8):" in text
    for k in range(3):
        assert f"episode {k}: tier1/task_002 episode {k}, seed {listed['tier1/task_002', k]}" in text
