"""The solver, scorer and runner refuse a task whose verdict would be meaningless (issue 10, item 6)."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

import wbm_gen
from wbm_gen.cli.main import main
from wbm_gen.model import Brick, TaskError, make_task
from wbm_gen.validators import load_checked_task

INVALID = Path(__file__).resolve().parents[1] / "data" / "invalid"

#: file -> the check that must refuse it (each file's case in tests/data/invalid_cases.json says why)
REFUSED = {"off_plate.yaml": "bounds", "duplicate_names.yaml": "scene_goal", "off_layer.yaml": "bounds",
           "yaw_45.yaml": "bounds", "tilted_target.yaml": "bounds", "missing_key.yaml": "schema",
           "not_a_mapping.yaml": "schema", "nan_pos.yaml": "schema"}
#: invalid files whose failure the solver or scorer judges itself: a verdict on them is meaningful
JUDGED = {"support_25.yaml", "floating_brick.yaml", "overlap_same_layer.yaml", "boxed_in_square.yaml"}


@pytest.mark.parametrize("name, check", sorted(REFUSED.items()))
def test_a_meaningless_task_is_refused_with_its_check_and_location(tmp_path, name, check):
    with pytest.raises((TaskError, wbm_gen.LoadError)) as exc:
        load_checked_task(INVALID / name)
    msg = str(exc.value)
    assert str(INVALID / name) in msg and (check in msg or isinstance(exc.value, wbm_gen.LoadError))


@pytest.mark.parametrize("name", sorted(JUDGED))
def test_what_the_solver_judges_itself_still_loads(name):
    assert load_checked_task(INVALID / name).blocks


def test_an_empty_target_is_refused_in_files_and_in_code(tmp_path):
    f = tmp_path / "empty.yaml"
    f.write_text("blocks: []\n")
    with pytest.raises(TaskError, match="schema"):
        load_checked_task(f)
    with pytest.raises(TaskError, match="empty"):
        wbm_gen.solve(make_task([]))


def test_solve_reports_an_off_plate_task_as_an_error_not_a_certificate(tmp_path, capsys):
    d = tmp_path / "tier3"
    d.mkdir()
    shutil.copy(INVALID / "off_plate.yaml", d / "task_001.yaml")
    shutil.copy(INVALID / "duplicate_names.yaml", d / "task_002.yaml")
    rc = main(["solve", str(d), "-o", str(tmp_path / "P"), "--format", "json"])
    doc = json.loads(capsys.readouterr().out)
    assert rc == 1
    assert [(t["task"], t["status"]) for t in doc["tasks"]] == [("tier3/task_001", "error"), ("tier3/task_002", "error")]
    assert "bounds" in doc["tasks"][0]["error"] and "used twice" in doc["tasks"][1]["error"]
    assert not (tmp_path / "P").exists() or not list((tmp_path / "P").rglob("*.plan.yaml"))


def test_the_api_solver_refuses_a_duplicate_name_in_code():
    b = Brick("a", "brick_2x2", "red", (0.176, 0.148, 0.0), (0, 0, 0))
    c = Brick("a", "brick_2x2", "blue", (0.176, 0.148, 0.0191), (0, 0, 0))
    with pytest.raises(TaskError, match="used twice"):
        wbm_gen.solve(make_task([b, c]))


def test_score_marks_an_off_plate_ground_truth_as_an_error(tmp_path, capsys):
    gt = tmp_path / "gt" / "tier1"
    fs = tmp_path / "fs" / "tier1"
    gt.mkdir(parents=True)
    fs.mkdir(parents=True)
    shutil.copy(INVALID / "off_plate.yaml", gt / "task_001.yaml")
    # the final state is the target itself: without the check this would score as a success
    import yaml

    doc = yaml.safe_load((INVALID / "off_plate.yaml").read_text())
    (fs / "task_001.yaml").write_text(yaml.safe_dump({"blocks": doc["blocks"]}))
    main(["score", "--ground-truth", str(tmp_path / "gt"), "--final-states", str(tmp_path / "fs"), "--format", "json"])
    (task,) = json.loads(capsys.readouterr().out)["tasks"]
    assert task["status"] == "error" and task["success"] is False and "bounds" in task["error"]
