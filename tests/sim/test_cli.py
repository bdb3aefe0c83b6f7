"""``wbm-gen run`` and ``wbm-gen render`` from the command line."""

from __future__ import annotations

import json
import os

from wbm_gen.cli.main import main


def test_run_prints_the_tier_table_and_exits_0(gt, tmp_path, capsys):
    rc = main(["run", str(gt(1, "task_001")), "-o", str(tmp_path), "--format", "json", "-q"])
    assert rc == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["tasks"][0]["status"] == "ran" and doc["tiers"][0]["success"] == 1.0
    assert (tmp_path / "tier1" / "task_001.final.yaml").is_file()


def test_run_with_a_corrupt_plan_exits_1_with_the_error(gt, tmp_path, capsys):
    plans = tmp_path / "plans" / "tier1"
    plans.mkdir(parents=True)
    (plans / "task_001.plan.yaml").write_text(": not a plan")
    rc = main(["run", str(gt(1, "task_001")), "--plans", str(tmp_path / "plans"), "-q"])
    out = capsys.readouterr().out
    assert rc == 1 and "tier1/task_001: error:" in out


def test_run_missing_path_or_render_without_output_is_a_usage_error(gt, tmp_path):
    assert main(["run", str(tmp_path / "nope.yaml")]) == 2
    assert main(["run", str(gt(1, "task_001")), "--render"]) == 2


def test_render_writes_a_png(gt, tmp_path):
    out = tmp_path / "t.png"
    rc = main(["render", str(gt(1, "task_001")), "-o", str(out), "--view", "both", "--width", "160", "--height", "120"])
    # 1 only when no GL backend exists, never in CI (EGL)
    assert rc == 0 if os.environ.get("CI") else rc in (0, 1)
    if rc == 0:
        assert out.read_bytes().startswith(b"\x89PNG")


def test_infeasible_task_is_reported_not_run_and_exits_0(gt, capsys):
    rc = main(["run", str(gt(4, "task_001")), "-q"])
    out = capsys.readouterr().out
    assert rc == 0 and "tier4/task_001: certified infeasible, not run" in out


def test_run_takes_a_user_simulation_parameter_file(gt, tmp_path, capsys):
    from importlib import resources

    import yaml

    doc = yaml.safe_load(resources.files("wbm_gen.data").joinpath("sim.yaml").read_text())
    doc["solver"]["sleep"] = False
    awake = tmp_path / "awake.yaml"
    awake.write_text(yaml.safe_dump(doc))
    rc = main(["run", str(gt(1, "task_001")), "--sim-params", str(awake), "--format", "json", "-q"])
    assert rc == 0 and json.loads(capsys.readouterr().out)["tiers"][0]["success"] == 1.0
    bad = tmp_path / "bad.yaml"
    bad.write_text("solver: {}\n")
    assert main(["run", str(gt(1, "task_001")), "--sim-params", str(bad), "-q"]) == 2  # a bad option file is a usage error (README)
    err = capsys.readouterr().err
    assert str(bad) in err and "missing section(s) contact" in err
    assert main(["run", str(gt(1, "task_001")), "--sim-params", str(tmp_path / "nope.yaml")]) == 2


def test_run_and_render_never_overwrite_without_force(gt, tmp_path, capsys):
    task = str(gt(1, "task_001"))
    final = tmp_path / "tier1" / "task_001.final.yaml"
    final.parent.mkdir(parents=True)
    final.write_text("mine")
    assert main(["run", task, "-o", str(tmp_path), "-q"]) == 2
    assert str(final) in capsys.readouterr().err and final.read_text() == "mine"
    assert main(["run", task, "-o", str(tmp_path), "-q", "--force"]) == 0
    assert final.read_text() != "mine"
    png = tmp_path / "t.png"
    png.write_bytes(b"mine")
    assert main(["render", task, "-o", str(png), "--width", "80", "--height", "60"]) == 2
    assert png.read_bytes() == b"mine"


def test_run_task_refuses_an_existing_output_before_simulating(gt, profile, tmp_path):
    from wbm_gen.sim import run_task

    (tmp_path / "tier1").mkdir()
    (tmp_path / "tier1" / "task_001.run.json").write_text("{}")
    rec = run_task(gt(1, "task_001"), profile=profile, out_dir=tmp_path, force=False)
    assert rec.status == "error" and "exists; not overwritten" in rec.error and rec.sim_s == 0.0


def test_wbm_gen_score_reads_the_folder_wbm_gen_run_writes(gt, tmp_path, capsys):
    import shutil

    truth = tmp_path / "truth" / "tier1"
    truth.mkdir(parents=True)
    shutil.copy(gt(1, "task_001"), truth / "task_001.yaml")  # a temporary copy, never committed
    out = tmp_path / "out"
    assert main(["run", str(truth), "-o", str(out), "-q"]) == 0
    assert (out / "tier1" / "task_001.run.json").is_file()
    capsys.readouterr()
    rc = main(["score", "--ground-truth", str(tmp_path / "truth"), "--final-states", str(out), "--format", "json"])
    doc = json.loads(capsys.readouterr().out)
    assert rc == 0
    (task,) = doc["tasks"]  # the .run.json record is not taken for a final state
    assert task["task"] == "tier1/task_001" and task["status"] == "scored" and task["success"] is True


def test_a_sim_parameter_file_missing_a_brick_type_is_one_located_error(tmp_path, gt, capsys):
    from importlib import resources

    import yaml

    doc = yaml.safe_load(resources.files("wbm_gen.data").joinpath("sim.yaml").read_text())
    doc["brick"]["tube_interference"] = {"brick_2x2": 0.0001}  # no brick_4x2, no default
    f = tmp_path / "sim.yaml"
    f.write_text(yaml.safe_dump(doc))
    rc = main(["run", str(gt(1, "task_001")), "--sim-params", str(f), "-q"])
    out = capsys.readouterr()
    assert rc == 1 and "Traceback" not in out.err + out.out
    assert "$.brick.tube_interference" in out.err and "no value for 'brick_4x2'" in out.err


def test_run_a_release_layout_folder_runs_each_task_once(dataset, tmp_path, capsys):
    import shutil

    root = tmp_path / "rel"
    keys = ["tier1/task_001", "tier1/task_002", "tier1/task_003", "tier2/task_001"]
    for k in keys:  # temporary copies in the release layout, never committed
        for part in ("benchmark_tasks", "ground_truth"):
            (root / part / k).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(dataset / part / f"{k}.yaml", root / part / f"{k}.yaml")
    rc = main(["run", str(root), "--workers", "2", "-o", str(tmp_path / "out"), "--format", "json", "-q"])
    doc = json.loads(capsys.readouterr().out)
    # 8 files, 4 tasks: each ran once, from its ground truth, with its own outputs
    assert rc == 0 and [t["task"] for t in doc["tasks"]] == keys
    assert all(t["status"] == "ran" and "ground_truth" in t["path"] for t in doc["tasks"])
    assert sorted(p.relative_to(tmp_path / "out").as_posix() for p in (tmp_path / "out").rglob("*.final.yaml")) == \
        [f"{k}.final.yaml" for k in keys]


def test_a_run_whose_outputs_cannot_be_written_leaves_none_of_them(gt, tmp_path, monkeypatch):
    import errno

    from wbm_gen.model import io
    from wbm_gen.sim import run_task

    real = io.os.replace
    calls = []

    def second_rename_fails(src, dst):  # the final state lands, then the disk fills up
        calls.append(dst)
        if len(calls) == 2:
            raise OSError(errno.ENOSPC, "No space left on device")
        return real(src, dst)

    monkeypatch.setattr(io.os, "replace", second_rename_fails)
    rec = run_task(gt(1, "task_001"), out_dir=tmp_path)
    assert rec.status == "error" and "outputs not written" in rec.error and "space" in rec.error
    assert sorted(p.name for p in tmp_path.rglob("*") if p.is_file()) == []  # neither file, no temp


def test_run_with_noisy_perception_records_it_and_says_so(gt, capsys):
    rc = main(["run", str(gt(1, "task_001")), "--perception", "noisy", "--pose-bias-mm", "0.5",
               "--yaw-bias-deg", "0.4", "--pose-jitter-mm", "0.2", "--format", "json", "-q"])
    doc = json.loads(capsys.readouterr().out)
    (task,) = doc["tasks"]
    assert rc == 0 and task["robot"] == "panda"  # the default robot
    p = task["perception"]
    # what is not given takes the defaults: a 0.3 deg yaw jitter
    assert (p["name"], p["bias_mm"], p["yaw_bias_deg"], p["jitter_mm"], p["yaw_jitter_deg"], p["seed"]) == \
        ("noisy", 0.5, 0.4, 0.2, 0.3, 0)
    # the perception's accuracy is recorded (a diagnostic): every report's error, summarised
    acc = p["accuracy"]
    assert acc["reports"] > 0 and 0.0 < acc["planar_mm"]["median"] <= acc["planar_mm"]["p95"]
    rc = main(["run", str(gt(1, "task_001")), "--perception", "noisy", "-q"])
    text = capsys.readouterr().out
    assert rc == 0 and "perception: noisy: a per-brick bias of 1 mm per axis and 1 deg" in text
    assert "perception mm p50/p95" in text


def test_noise_without_the_noisy_perception_or_out_of_range_is_a_usage_error(gt, capsys):
    task = str(gt(1, "task_001"))
    assert main(["run", task, "--pose-bias-mm", "1", "-q"]) == 2
    assert "add --perception noisy" in capsys.readouterr().err
    for flag in ("--pose-bias-mm", "--yaw-bias-deg", "--pose-jitter-mm", "--yaw-jitter-deg"):
        for bad in ("nan", "-1", "inf", "101"):
            assert main(["run", task, "--perception", "noisy", flag, bad, "-q"]) == 2
    assert main(["run", task, "--perception", "sonar", "-q"]) == 2


def test_the_robot_options_of_run_and_render_are_the_runners_robots():
    """The CLI spells the robots and the default as literals (parsing stays light); they must be the runner's."""
    import argparse

    from wbm_gen.cli.main import build_parser
    from wbm_gen.sim.run.runner import ROBOT, ROBOTS

    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    for cmd in ("run", "render"):
        (opt,) = [a for a in sub.choices[cmd]._actions if "--robot" in a.option_strings]
        assert set(opt.choices) == set(ROBOTS) and opt.default == ROBOT == "panda", cmd
