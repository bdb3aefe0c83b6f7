"""``wbm-gen score`` end to end on the released set: formats, missing and malformed files, exit codes."""

from __future__ import annotations

import csv
import io
import json
from dataclasses import replace
from pathlib import Path

import pytest

from wbm_gen.cli.main import main
from wbm_gen.model import load_task
from wbm_gen.model.final_state import FinalState, load_results
from wbm_gen.scoring import validate_results


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    cap = capsys.readouterr()
    return code, cap.out, cap.err


@pytest.fixture(scope="module")
def exact_states(dataset, tmp_path_factory) -> Path:
    """A release-style root whose final_states/ holds the exact target of all 400 released tasks."""
    root = tmp_path_factory.mktemp("exact")
    for f in sorted((dataset / "ground_truth").glob("tier*/task_*.yaml")):
        rel = f.relative_to(dataset / "ground_truth")
        out = root / "final_states" / rel
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(FinalState(task=rel.with_suffix("").as_posix(), blocks=load_task(f).blocks,
                                  timing={"planning_s": 0.5, "wall_s": 2.0}, robot_contact=False).dumps())
    return root


@pytest.fixture()
def small_set(dataset, tmp_path) -> Path:
    """ground_truth/ + final_states/ for tier1 tasks 1-3 and tier2 task 1: one missing, one malformed."""
    for key in ("tier1/task_001", "tier1/task_002", "tier1/task_003", "tier2/task_001"):
        task = load_task(dataset / "ground_truth" / f"{key}.yaml")
        (tmp_path / "ground_truth" / key).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / "ground_truth" / f"{key}.yaml").write_text(task.dumps())
        fs = tmp_path / "final_states" / f"{key}.yaml"
        fs.parent.mkdir(parents=True, exist_ok=True)
        if key == "tier1/task_002":
            continue  # missing
        blocks = list(task.blocks)
        if key == "tier1/task_003":
            fs.write_text(FinalState(task=key, blocks=blocks).dumps().replace("- 0.0191", "- high", 1))
            continue
        if key == "tier2/task_001":
            top = blocks[-1]
            blocks[-1] = replace(top, pos=(top.pos[0], top.pos[1], top.pos[2] + 0.0045))
        fs.write_text(FinalState(task=key, blocks=blocks, timing={"planning_s": 1.0}).dumps())
    return tmp_path


def test_all_released_exact_states_are_perfect_in_every_tier(dataset, exact_states, capsys):
    code, out, err = run(capsys, "score", "--ground-truth", dataset, "--final-states", exact_states,
                         "--format", "json")
    assert code == 0 and err == ""
    data = json.loads(out)
    assert validate_results(data) == []
    tiers = data["summary"]["tiers"]
    assert [t["tier"] for t in tiers] == [1, 2, 3, 4] and all(t["tasks"] == 100 for t in tiers)
    for s in [*tiers, data["summary"]["overall"]]:
        assert (s["success"], s["accuracy"], s["stability_violation_rate"]) == (1.0, 1.0, 0.0)
        assert (s["planning_s"], s["wall_s"]) == (0.5, 2.0)
    assert len(data["tasks"]) == 400 and data["missing"] == [] and data["errors"] == []


def test_missing_and_malformed_are_listed_and_the_rest_scored(small_set, capsys):
    code, out, err = run(capsys, "score", "--ground-truth", small_set, "--final-states", small_set, "--format", "json")
    assert code == 1  # a malformed input: reported and the rest still scored, but the run failed (README: 1)
    bad = small_set / "final_states" / "tier1" / "task_003.yaml"
    lines = err.strip().splitlines()
    assert len(lines) == 1 and str(bad) in lines[0] and "$.blocks[1].pos" in lines[0]
    data = json.loads(out)
    assert validate_results(data) == []
    rows = {t["task"]: t for t in data["tasks"]}
    assert (rows["tier1/task_001"]["status"], rows["tier1/task_001"]["success"]) == ("scored", True)
    assert (rows["tier1/task_002"]["status"], rows["tier1/task_002"]["success"]) == ("missing", False)
    assert rows["tier1/task_003"]["status"] == "error"
    t2 = rows["tier2/task_001"]
    assert t2["success"] is False and t2["accuracy"] < 1 and t2["stability_violation_rate"] > 0
    assert data["missing"] == ["tier1/task_002"]
    assert [e["task"] for e in data["errors"]] == ["tier1/task_003"]
    tier1 = data["summary"]["tiers"][0]
    assert (tier1["tasks"], tier1["scored"], tier1["missing"], tier1["errors"]) == (3, 1, 1, 1)
    assert tier1["success"] == pytest.approx(1 / 3)
    # Overall is the unweighted mean of the tier means, not the mean over tasks
    t2s = data["summary"]["tiers"][1]
    assert data["summary"]["overall"]["accuracy"] == pytest.approx((tier1["accuracy"] + t2s["accuracy"]) / 2)
    assert data["summary"]["overall"]["planning_s"] == 1.0


def test_text_lists_missing_tasks(small_set, capsys):
    code, out, _ = run(capsys, "score", "--ground-truth", small_set, "--final-states", small_set)
    assert code == 1  # small_set holds a malformed file
    assert "missing final state: tier1/task_002" in out
    assert out.splitlines()[0].split() == ["Metric", "Tier", "1", "Tier", "2", "Overall"]


def test_markdown_is_table2_layout(small_set, capsys):
    _, out, _ = run(capsys, "score", "--ground-truth", small_set, "--final-states", small_set, "--format", "markdown")
    lines = out.splitlines()
    assert lines[0] == "| Metric | Tier 1 | Tier 2 | Overall |"
    assert lines[1] == "|:---|---:|---:|---:|"
    labels = [line.split("|")[1].strip() for line in lines[2:8]]
    assert labels == ["Success rate (%)", "Execution accuracy (%)", "Planning time (s)", "Wall time (s)",
                      "Stability violation rate (%)", "Tasks (scored / missing / errors)"]
    assert lines[2] == "| Success rate (%) | 33.3 | 0.0 | 16.7 |"
    assert "`tier1/task_002`" in out


def test_csv_rows(small_set, capsys):
    _, out, _ = run(capsys, "score", "--ground-truth", small_set, "--final-states", small_set, "--format", "csv")
    rows = list(csv.DictReader(io.StringIO(out)))
    assert [r["row"] for r in rows] == ["task"] * 4 + ["tier", "tier", "overall"]
    assert rows[0]["task"] == "tier1/task_001" and rows[0]["success"] == "1" and rows[0]["accuracy"] == "1.0"
    assert rows[1]["status"] == "missing"


def test_output_file_refuses_overwrite_without_force(small_set, tmp_path, capsys):
    target = tmp_path / "out" / "results.json"
    args = ["score", "--ground-truth", small_set, "--final-states", small_set, "--format", "json", "-o", target]
    assert run(capsys, *args)[0] == 1  # small_set holds a malformed file: written, exit 1
    res = load_results(target)
    assert [t.task for t in res.missing] == ["tier1/task_002"] and len(res.tasks) == 4
    code, _, err = run(capsys, *args)
    assert code == 2 and "--force" in err
    assert run(capsys, *args, "--force")[0] == 1


def test_single_file_pair(dataset, exact_states, capsys):
    code, out, _ = run(capsys, "score", "--ground-truth", dataset / "ground_truth/tier3/task_010.yaml",
                       "--final-states", exact_states / "final_states/tier3/task_010.yaml", "--format", "json")
    data = json.loads(out)
    assert code == 0 and [t["task"] for t in data["tasks"]] == ["tier3/task_010"] and data["tasks"][0]["success"]


@pytest.mark.parametrize("extra", [
    ["--ground-truth", "/nonexistent/gt", "--final-states", "."],
    ["--final-states", "."],
    ["--ground-truth", ".", "--final-states", ".", "--format", "xml"],
])
def test_usage_errors_exit_2(extra, capsys):
    code, _, err = run(capsys, "score", *extra)
    assert code == 2 and "Traceback" not in err


def test_folder_with_file_is_a_usage_error(dataset, exact_states, capsys):
    code, _, err = run(capsys, "score", "--ground-truth", dataset, "--final-states",
                       exact_states / "final_states/tier1/task_001.yaml")
    assert code == 2 and "folder" in err


def test_bad_tolerances_file_is_a_usage_error(small_set, tmp_path, capsys):
    tol = tmp_path / "tol.yaml"
    tol.write_text("tolerances: {seat_z: -1}\n")
    code, _, err = run(capsys, "score", "--ground-truth", small_set, "--final-states", small_set, "--tolerances", tol)
    assert code == 2 and "seat_z" in err


def test_looser_tolerances_change_the_verdict(small_set, tmp_path, capsys):
    tol = tmp_path / "tol.yaml"
    tol.write_text("tolerances: {seat_z: 0.005}\n")  # as loose as lego_sim: stud tops pass
    _, out, _ = run(capsys, "score", "--ground-truth", small_set, "--final-states", small_set, "--tolerances", tol,
                    "--format", "json")
    rows = {t["task"]: t for t in json.loads(out)["tasks"]}
    assert rows["tier2/task_001"]["success"] is True
