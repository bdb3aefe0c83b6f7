"""``wbm-gen run --robot panda``: the honest executor on the Franka Panda (the default), recorded as such; ``--robot hand``."""

from __future__ import annotations

import json

import numpy as np
import pytest

from wbm_gen.cli.main import main
from wbm_gen.model.errors import UsageError
from wbm_gen.model.final_state import load_final_state


def test_run_robot_panda_succeeds_on_tier1_and_records_the_robot(gt, tmp_path, capsys):
    rc = main(["run", str(gt(1, "task_001")), "--robot", "panda", "-o", str(tmp_path), "--format", "json", "-q"])
    doc = json.loads(capsys.readouterr().out)
    (task,) = doc["tasks"]
    assert rc == 0 and task["status"] == "ran" and task["score"]["success"] is True
    assert task["robot"] == "panda"
    on_disk = json.loads((tmp_path / "tier1" / "task_001.run.json").read_text())
    assert on_disk["robot"] == "panda"
    # the final state names the system that produced it: the arm, not the mocap hand
    assert "Panda" in load_final_state(tmp_path / "tier1" / "task_001.final.yaml").system
    # a 4x2 brick on a plate: the arm carries it without touching anything else
    assert [e for e in task["events"] if e["kind"] == "hand_contact"] == []
    from wbm_gen.sim.run.runner import render_table

    assert "\nrobot: panda (Franka Panda arm" in render_table(doc["tasks"])  # the text table names it too


def test_run_robot_hand_runs_the_idealised_hand(gt, tmp_path, capsys):
    rc = main(["run", str(gt(1, "task_001")), "--robot", "hand", "-o", str(tmp_path), "--format", "json", "-q"])
    (task,) = json.loads(capsys.readouterr().out)["tasks"]
    assert rc == 0 and task["robot"] == "hand"
    assert json.loads((tmp_path / "tier1" / "task_001.run.json").read_text())["robot"] == "hand"
    assert "mocap" in load_final_state(tmp_path / "tier1" / "task_001.final.yaml").system


def test_an_unknown_robot_is_a_usage_error_everywhere(gt, capsys):
    from wbm_gen.sim.run.runner import run_files, run_task

    assert main(["run", str(gt(1, "task_001")), "--robot", "ur5", "-q"]) == 2
    rec = run_task(gt(1, "task_001"), robot="ur5")
    assert rec.status == "error" and "robot must be one of hand, panda" in rec.error
    with pytest.raises(UsageError, match="robot must be one of hand, panda"):
        run_files([gt(1, "task_001")], robot="ur5")


@pytest.fixture(scope="module")
def panda_scene(dataset):
    from wbm_gen.model.profile import load_profile
    from wbm_gen.sim.robots.panda import build_panda_scene
    from wbm_gen.validators.precheck import load_checked_task

    prof = load_profile()
    task = load_checked_task(dataset / "ground_truth" / "tier1" / "task_001.yaml", prof)
    return build_panda_scene(task, prof)


def _brick_inside_link7(scene) -> str:
    """Put the first brick's centre at a colliding geom of link 7 (so they must touch) and recompute contacts."""
    from wbm_gen.sim.robots.kinematics import PREFIX
    from wbm_gen.sim.world.scene import import_mujoco

    mj = import_mujoco()
    m, d = scene.model, scene.data
    link7 = m.body(PREFIX + "panda0_link7").id
    g = next(g for g in range(m.ngeom) if m.geom_bodyid[g] == link7 and m.geom_contype[g])
    name = next(iter(scene.bricks))
    adr = m.jnt_qposadr[m.body_jntadr[scene.bricks[name]]]
    d.qpos[adr:adr + 3] = d.geom_xpos[g]
    mj.mj_forward(m, d)
    return name


def test_the_monitor_sees_an_arm_link_touching_a_brick_the_state_does_not_handle(panda_scene):
    from wbm_gen.sim.run.events import EventMonitor, robot_body_ids

    name = _brick_inside_link7(panda_scene)
    # the Panda's bodies, all of them (10: link0-7 and two fingers; the hand's names do not exist here)
    assert len(robot_body_ids(panda_scene)) == 10
    assert name in panda_scene.hand_touches()

    def seen(state: str, brick: str) -> list:
        mon = EventMonitor(panda_scene)
        mon.phase(state, brick)
        for _ in range(mon.every):  # one check
            mon()
        return [e for e in mon.events if e.kind == "hand_contact"]

    (ev,) = seen("move", "some_other_brick")
    assert ev.brick == name and ev.state == "move some_other_brick"
    # a press touches the brick it presses by design, and no other
    assert [e.brick for e in seen("press", "some_other_brick")] == [name]
    assert seen("press", name) == []
    assert seen("move", name) == []  # the brick the step handles is held


def test_robot_body_ids_of_the_hand_scene_are_the_hand_and_its_fingers(dataset):
    from wbm_gen.model.profile import load_profile
    from wbm_gen.sim.run.events import robot_body_ids
    from wbm_gen.sim.world.scene import build_scene
    from wbm_gen.validators.precheck import load_checked_task

    prof = load_profile()
    scene = build_scene(load_checked_task(dataset / "ground_truth" / "tier1" / "task_001.yaml", prof), prof)
    names = sorted(scene.model.body(int(i)).name for i in np.asarray(robot_body_ids(scene)))
    assert names == ["finger_left", "finger_right", "hand"]
