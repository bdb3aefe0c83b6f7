"""``wbm-gen solve`` and ``wbm-gen check-plan`` as a user runs them."""

from __future__ import annotations

import json
import shutil

import pytest

from planner_cases import DATA
from wbm_gen.cli.main import main


@pytest.fixture
def tree(tmp_path):
    """A small input tree: tier folders with certified and infeasible tasks, plus junk."""
    root = tmp_path / "tasks"
    (root / "tier1").mkdir(parents=True)
    (root / "tier2").mkdir()
    shutil.copy(DATA / "pinned_middle.yaml", root / "tier1" / "task_001.yaml")
    shutil.copy(DATA / "tight_layer.yaml", root / "tier1" / "task_002.yaml")
    shutil.copy(DATA / "boxed_square.yaml", root / "tier2" / "task_001.yaml")
    (root / "notes.txt").write_text("not a task")
    return root


def _run(capsys, *argv):
    code = main(list(map(str, argv)))
    cap = capsys.readouterr()
    return code, cap.out, cap.err


def test_solve_writes_mirrored_plans_and_exit_1_on_infeasible(tree, tmp_path, capsys):
    out = tmp_path / "plans"
    code, text, _ = _run(capsys, "solve", tree, "-o", out, "--count-orders")
    assert code == 1
    assert (out / "tier1" / "task_001.plan.yaml").is_file()
    assert (out / "tier2" / "task_001.plan.yaml").is_file()
    assert "infeasible" in text and "certified" in text and "press model: supported" in text
    for task, plan in (("tier1/task_001", "tier1/task_001"), ("tier2/task_001", "tier2/task_001")):
        code, text, _ = _run(capsys, "check-plan", tree / f"{task}.yaml", out / f"{plan}.plan.yaml")
        assert code == 0, text
    # refusing to overwrite is a usage error; --force overwrites
    assert _run(capsys, "solve", tree, "-o", out)[0] == 2
    assert _run(capsys, "solve", tree / "tier1", "-o", out / "x", "--force")[0] == 0


def test_solve_json_is_independent_of_workers(tree, capsys):
    a = json.loads(_run(capsys, "solve", tree, "--format", "json", "--count-orders")[1])
    b = json.loads(_run(capsys, "solve", tree, "--format", "json", "--count-orders", "--workers", "2")[1])
    strip = lambda d: [{k: v for k, v in t.items() if k != "planning_ms"} for t in d["tasks"]]  # noqa: E731
    assert strip(a) == strip(b)
    assert [t["status"] for t in a["tasks"]] == ["certified", "certified", "infeasible"]
    assert a["tasks"][1]["orders"] == 2
    tiers = {r["tier"]: r for r in a["tiers"]}
    assert tiers[1]["certified"] == 2 and tiers[2]["infeasible"] == 1 and tiers["total"]["tasks"] == 3


def test_solve_reports_malformed_files_without_traceback(tmp_path, capsys):
    (tmp_path / "bad.yaml").write_text("blocks: [1, 2\n")
    (tmp_path / "odd.yaml").write_text("blocks:\n- {name: a}\n")
    shutil.copy(DATA / "pinned_middle.yaml", tmp_path / "good.yml")
    code, text, err = _run(capsys, "solve", tmp_path)
    assert code == 1
    assert text.count("  error  ") == 2 and "Traceback" not in text + err
    assert "certified" in text


def test_solve_usage_errors(tmp_path, capsys):
    assert _run(capsys, "solve", tmp_path / "missing")[0] == 2
    assert _run(capsys, "solve", DATA / "floating.yaml", "--workers", "0")[0] == 2
    assert _run(capsys, "solve", DATA / "floating.yaml", "--press-model", "hard")[0] == 2
    assert _run(capsys, "solve", DATA / "floating.yaml", "--profile", tmp_path / "nope.yaml")[0] == 2


def test_solve_press_model_changes_the_verdict(capsys):
    assert _run(capsys, "solve", DATA / "cantilever_tip.yaml", "--press-model", "none")[0] == 0
    assert _run(capsys, "solve", DATA / "cantilever_tip.yaml", "--press-model", "center")[0] == 1


def test_check_plan_exit_codes(tmp_path, capsys):
    out = tmp_path / "p"
    assert _run(capsys, "solve", DATA / "pinned_middle.yaml", "-o", out)[0] == 0
    plan = out / "pinned_middle.plan.yaml"
    assert _run(capsys, "check-plan", DATA / "pinned_middle.yaml", plan)[0] == 0
    # against another task: invalid, located
    code, text, _ = _run(capsys, "check-plan", DATA / "tight_layer.yaml", plan, "--format", "json")
    assert code == 1 and not json.loads(text)["valid"]
    # a hand-broken plan: reverse the steps
    import yaml

    d = yaml.safe_load(plan.read_text())
    d["steps"] = d["steps"][::-1]
    for i, s in enumerate(d["steps"], start=1):
        s["step"] = i
    broken = tmp_path / "broken.plan.yaml"
    broken.write_text(yaml.safe_dump(d, sort_keys=False))
    code, text, _ = _run(capsys, "check-plan", DATA / "pinned_middle.yaml", broken)
    assert code == 1 and "step 1" in text
    # malformed plan: exit 1 with a located message; missing file: usage
    (tmp_path / "junk.plan.yaml").write_text("format: wbm-plan/1\n")
    code, _, err = _run(capsys, "check-plan", DATA / "pinned_middle.yaml", tmp_path / "junk.plan.yaml")
    assert code == 1 and "Traceback" not in err and "task" in err
    assert _run(capsys, "check-plan", DATA / "pinned_middle.yaml", tmp_path / "none.yaml")[0] == 2
