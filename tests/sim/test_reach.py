"""Reachability of pick and place poses by the Panda: IK against MuJoCo's own FK, far poses, the release, the CLI."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from wbm_gen.model import load_task
from wbm_gen.model.errors import TaskError
from wbm_gen.planner import solve
from wbm_gen.sim.robots.reach import (PICK, PLACE, POS_TOL, PREGRASP, ROT_TOL, PoseTarget, ReachSolver, check_reach,
                               task_targets)
from wbm_gen.sim.robots.kinematics import build_robot, forward, hand_down_quat


@pytest.fixture(scope="module")
def solver():
    return ReachSolver(build_robot())


def _rot_angle(R: np.ndarray, Rt: np.ndarray) -> float:
    return math.acos(max(-1.0, min(1.0, (np.trace(Rt.T @ R) - 1) / 2)))


def test_ik_reaches_a_hand_picked_pose_and_mujoco_fk_agrees(solver):
    import mujoco

    # 45 cm in front of the base, 10 cm over the table, fingers closing across the arm's heading
    b = solver.robot.base
    h = math.radians(b.base_yaw)
    pos = (b.base_pos[0] + 0.45 * math.cos(h), b.base_pos[1] + 0.45 * math.sin(h), 0.10)
    res = solver.reach(PoseTarget("b", PICK, "grasp", pos, (b.base_yaw + 90.0,)))
    assert res.reached and res.pos_error <= POS_TOL and res.rot_error <= ROT_TOL and res.joint_margin >= 0
    q = solver.robot.home.copy()
    q[solver.robot.arm_qpos] = res.qpos
    p, R = forward(solver.robot, q)  # a fresh MjData and mj_forward: nothing shared with the solver
    assert p == pytest.approx(pos, abs=POS_TOL)
    Rt = np.zeros(9)
    mujoco.mju_quat2Mat(Rt, hand_down_quat(res.yaw))
    assert _rot_angle(R, Rt.reshape(3, 3)) <= ROT_TOL
    lo, hi = solver.robot.limits[:, 0], solver.robot.limits[:, 1]
    assert np.all(np.asarray(res.qpos) >= lo - 1e-9) and np.all(np.asarray(res.qpos) <= hi + 1e-9)


def test_a_pose_three_metres_away_is_unreachable(solver):
    b = solver.robot.base
    pos = (b.base_pos[0] + 3.0, b.base_pos[1], 0.1)
    res = solver.reach(PoseTarget("far", PLACE, "grasp", pos, (0.0, 180.0)))
    # the Panda reaches 0.855 m (datasheet) plus a 0.26 m hand: the fingertips stay >= 1.8 m short
    assert not res.reached and res.pos_error > 1.8


def test_pose_targets_follow_the_executor(gt, profile):
    task = load_task(gt(3, "task_010"))
    plan = solve(task, profile)
    pairs = task_targets(task, plan, profile)
    assert len(pairs) == 2 * len(plan.steps)  # one pick and one place per step
    init = {b.name: b for b in task.initial_blocks}
    step = plan.steps[0]
    (pick, pick_pre), (place, place_pre) = pairs[0], pairs[1]
    b = init[step.name]
    # fingertips 12 mm (grip_depth) below the top face: z + 19.1 mm - 12 mm; pre-grasp 30 mm over the top face
    assert pick.pos == pytest.approx((b.pos[0], b.pos[1], b.pos[2] + 0.0191 - 0.012))
    assert pick_pre.pos == pytest.approx((b.pos[0], b.pos[1], b.pos[2] + 0.0191 + 0.03))
    assert place.pos == pytest.approx((step.pos[0], step.pos[1], step.pos[2] + 0.0071))
    assert pick_pre.stage == PREGRASP and place.kind == PLACE and place_pre.kind == PLACE
    # a place yaw and its half turn; a pick at every equivalent yaw of the brick (90 deg for a 2x2, 180 for a 4x2)
    axis_yaw = 0.0 if step.grasp.axis == "x" else 90.0
    # in [-180, 180): the half turn of 0 is -180
    assert sorted(place.yaws) == sorted({axis_yaw, axis_yaw - 180 if axis_yaw >= 0 else axis_yaw + 180})
    assert len(pick.yaws) == (4 if step.type == "brick_2x2" else 2)


def test_target_only_task_checks_its_places_and_says_so(solver, dataset, profile):
    task = load_task(dataset / "benchmark_tasks" / "tier2" / "task_017.yaml")
    plan = solve(task, profile)
    rep = check_reach(task, plan, solver, profile)
    assert rep.note is not None and "pick poses not checked" in rep.note
    assert len(rep.poses) == 2 * len(plan.steps) and {p.kind for p in rep.poses} == {PLACE}


def test_uncertified_plan_is_refused(gt, profile):
    task = load_task(gt(4, "task_001"))  # certified infeasible (README)
    plan = solve(task, profile)
    with pytest.raises(TaskError, match="certified"):
        check_reach(task, plan)


@pytest.mark.parametrize("tier, name", [(1, "task_001"), (2, "task_017"), (3, "task_042"), (4, "task_088")])
def test_one_released_task_per_tier_is_reachable(solver, gt, profile, tier, name):
    task = load_task(gt(tier, name))
    plan = solve(task, profile)
    rep = check_reach(task, plan, solver, profile, key=f"tier{tier}/{name}")
    # 2 poses (grasp + pre-grasp) at the pick and at the place of every step
    assert len(rep.poses) == 4 * len(plan.steps)
    assert rep.reached, [p.to_dict() for p in rep.unreached]
    assert all(p.pos_error <= POS_TOL and p.rot_error <= ROT_TOL and p.joint_margin >= 0 for p in rep.poses)


def test_solve_robot_panda_cli(gt, tmp_path, capsys):
    import yaml
    from importlib import resources

    from wbm_gen.cli.main import main

    f = str(gt(2, "task_017"))
    assert main(["solve", f, "--robot", "panda"]) == 0
    text = capsys.readouterr().out
    assert "reachability: franka-panda" in text and "12/12" in text  # 3 bricks x 4 poses
    # the same task with the arm standing 3 m away: every pose unreachable, exit 1, each pose named
    data = yaml.safe_load(resources.files("wbm_gen.data").joinpath("workspace.yaml").read_text())
    data["robot"]["base_pos"] = [3.0, 3.0, 0.0]
    far = tmp_path / "far.yaml"
    far.write_text(yaml.safe_dump(data))
    assert main(["solve", f, "--robot", "panda", "--profile", str(far), "--format", "json"]) == 1
    doc = json.loads(capsys.readouterr().out)
    reach = doc["reach"]
    assert reach["base_pos"] == [3.0, 3.0, 0.0] and reach["tiers"][-1]["reached"] == 0
    assert len(reach["tasks"][0]["unreached"]) == 12
    # a profile without a robot section is a usage error
    del data["robot"]
    bare = tmp_path / "bare.yaml"
    bare.write_text(yaml.safe_dump(data))
    assert main(["solve", f, "--robot", "panda", "--profile", str(bare)]) == 2
    assert "robot" in capsys.readouterr().err
    # no --robot: today's output, no reach section
    assert main(["solve", f, "--format", "json"]) == 0
    assert "reach" not in json.loads(capsys.readouterr().out)
