"""Executor and runner: the state machine places bricks, bad plans are diagnosed, files are written and scored."""

from __future__ import annotations

import json
from dataclasses import replace

import yaml

from wbm_gen.model import load_task
from wbm_gen.model.final_state import load_final_state
from wbm_gen.planner import solve
from wbm_gen.sim import run_task

# a step observes, centres the brick and picks it, carries it, looks at it in the hand, places and presses it,
# then observes the structure again
STATES = ["observe", "pregrasp", "centre", "open", "descend", "grasp", "lift", "move", "observe_held", "press",
          "release", "observe"]


def test_tier1_task_runs_end_to_end_and_every_brick_is_at_its_target(gt, profile, tmp_path):
    path = gt(1, "task_001")
    rec = run_task(path, out_dir=tmp_path, profile=profile)
    assert rec.status == "ran" and rec.plan_source == "solved"
    assert [s.status for s in rec.steps] == ["placed", "placed"]
    # a seat press that stops at press_force_max short of the seat is followed by a press at the press location
    assert all(s.states in (STATES, STATES + ["repress", "observe"]) for s in rec.steps)
    assert all(s.repressed == (s.states != STATES) for s in rec.steps)
    task = load_task(path)
    final = load_final_state(rec.final_state)
    by_name = {b.name: b for b in final.blocks}
    for b in task.blocks:
        o = by_name[b.name]
        assert abs(o.pos[0] - b.pos[0]) < 1e-3 and abs(o.pos[1] - b.pos[1]) < 1e-3
        assert abs(o.pos[2] - b.pos[2]) < 5e-4  # seated, not resting on stud tops (+4.5 mm)
    assert rec.score["success"] is True and rec.score["accuracy"] == 1.0
    assert final.timing.wall_s > 0 and final.robot_contact is False
    from wbm_gen.scoring import validate_final_state

    assert validate_final_state(yaml.safe_load(open(rec.final_state))) == []
    run = json.loads((tmp_path / "tier1" / "task_001.run.json").read_text())
    assert run["perception"]["name"] == "oracle" and run["robot"] == "panda" and run["sim_s"] > 5
    assert final.system.endswith("oracle perception)") and run["events"] == []
    # the true state agrees with what the executor observed (oracle): recorded as diagnostics
    assert all(s["truth"]["within_tolerance"] for s in run["steps"])


def test_plan_placing_a_brick_before_its_support_scores_low_and_names_the_step(gt, profile):
    path = gt(1, "task_001")
    plan = solve(load_task(path), profile)
    bad = replace(plan, steps=tuple(reversed(plan.steps)))
    rec = run_task(path, bad, profile=profile)
    assert rec.status == "ran"
    first = rec.first_failed_step()
    assert first is not None and first.step == plan.steps[-1].step and first.name == plan.steps[-1].name
    # set down with nothing under it, the brick drops to the plate: high, off, or tipped, as it happens to land
    assert first.status in ("not_seated", "misplaced", "tilted") and first.detail
    assert rec.score["success"] is False and rec.score["accuracy"] < 1.0


def test_corrupt_plan_file_is_one_clear_error(gt, profile, tmp_path):
    bad = tmp_path / "task_001.plan.yaml"
    bad.write_text("format: wbm-plan/1\nsteps: [1, 2\n")
    rec = run_task(gt(1, "task_001"), bad, profile=profile)
    assert rec.status == "error" and str(bad) in rec.error and rec.steps == []


def test_plan_for_another_task_is_refused(gt, profile, tmp_path):
    other = solve(load_task(gt(2, "task_004")), profile)
    rec = run_task(gt(1, "task_001"), other, profile=profile)
    assert rec.status == "error" and "blocks_sha256" in rec.error


def test_certified_infeasible_task_is_reported_not_run(gt, profile):
    rec = run_task(gt(4, "task_001"), profile=profile)
    assert rec.status == "infeasible" and rec.steps == [] and rec.error


def test_seed_jitters_the_initial_layout_reproducibly_and_none_leaves_it(gt, profile):
    from wbm_gen.sim.run.runner import jitter_initial

    task = load_task(gt(1, "task_001"))
    assert jitter_initial(task, None, profile) is task
    a, b = jitter_initial(task, 3, profile), jitter_initial(task, 3, profile)
    assert a.initial_blocks == b.initial_blocks != task.initial_blocks
    moved = [abs(x.pos[0] - y.pos[0]) for x, y in zip(a.initial_blocks, task.initial_blocks)]
    assert 0 < max(moved) <= 1e-3


def test_a_tipped_cantilever_is_pressed_back_down_where_it_rests(gt, profile):
    # tier2/task_079: a 4x2 half on a 2x2 (a cantilever), then a 2x2 seated on the overhang;
    # seating tips the 4x2, so the executor presses its rested end down again
    rec = run_task(gt(2, "task_079"), profile=profile)
    last = rec.steps[-1]
    assert last.status == "placed"
    assert "straighten" in last.states and last.straightened[0] == "4x2_brick_3"
    assert rec.score["success"] is True, rec.score["failures"]


def _executor(task, profile, noise=(0.0, 0.0)):
    """An executor on a fresh scene of ``task`` (its robot state never updated: these tests drive no robot)."""
    from wbm_gen.sim import Executor, build_scene, load_sim_params
    from wbm_gen.sim.control.driver import RobotState

    scene = build_scene(task, profile)
    return Executor(RobotState(0.05, 0.08), task, profile, load_sim_params(), noise=noise), scene


def _observe(ex, perception) -> None:
    from sim_helpers import observe_with

    observe_with(ex, perception)


def test_support_point_is_over_the_rested_studs_farthest_from_the_overhang(gt, profile):
    task = load_task(gt(2, "task_079"))
    ex, _ = _executor(task, profile)
    ex.placed = {b.name: b for b in task.blocks}
    # 4x2_brick_3 (centre x 0) rests on 2x2_brick_2 (x -0.032..0): press over its studs at x -0.024
    x, y, z = ex._support_point("4x2_brick_3")
    assert (round(x, 4), round(y, 4), round(z, 4)) == (-0.024, 0.148, 0.0573)
    # a brick resting fully is pressed at its centre, on top of what stands on it there
    x, y, z = ex._support_point("4x2_brick_1")
    assert (round(x, 4), round(y, 4), round(z, 4)) == (0.0, 0.148, 0.0573)


def test_a_generated_task_runs_with_its_generated_plan_which_records_no_planning_time(profile):
    from pathlib import Path

    ref = Path(__file__).resolve().parents[2] / "tasks" / "reference"
    plan = ref / "plans" / "tier1" / "task_001.plan.yaml"
    assert yaml.safe_load(plan.read_text())["planning_ms"] is None  # generated plans are reproducible bytes
    rec = run_task(ref / "ground_truth" / "tier1" / "task_001.yaml", plan, profile=profile)
    assert rec.status == "ran" and rec.planning_s is None and rec.score["success"] is True
    assert rec.to_dict()["planning_s"] is None


def test_a_brick_is_aimed_at_where_its_supporters_are_perceived(gt, profile):
    import numpy as np

    from wbm_gen.sim.sensors.perception import Observed
    from wbm_gen.sim.world.scene import import_mujoco

    mujoco = import_mujoco()

    task = load_task(gt(2, "task_079"))
    plan = solve(task, profile)
    ex, sc = _executor(task, profile)
    steps = {s.name: s for s in plan.steps}
    assert ex._support_shift(steps["4x2_brick_1"]) == (0.0, 0.0)  # on the plate
    ex.placed = {b.name: b for b in task.blocks if b.name == "2x2_brick_2"}
    adr = sc.model.jnt_qposadr[sc.model.body_jntadr[sc.bricks["2x2_brick_2"]]]
    # put the supporter where its target is, 0.6 mm off in y (as a sagging cantilever would be)
    sc.data.qpos[adr:adr + 3] = np.add(task.blocks[1].pos, (0.0, 0.0006, 0.0))
    mujoco.mj_forward(sc.model, sc.data)
    from wbm_gen.sim import Perception

    _observe(ex, Perception(sc))
    sx, sy = ex._support_shift(steps["4x2_brick_3"])
    assert abs(sx) < 1e-9 and abs(sy - 0.0006) < 1e-9
    # the aim follows the perception, not the simulator: a perceived 0.3 mm in x is what counts
    ex.seen["2x2_brick_2"] = Observed(np.add(task.blocks[1].pos, (0.0003, 0.0, 0.0)), 0.0, 0.0)
    sx, sy = ex._support_shift(steps["4x2_brick_3"])
    assert abs(sx - 0.0003) < 1e-9 and abs(sy) < 1e-9
    # a supporter far off (it fell) does not drag the aim along: the shift is capped
    ex.seen["2x2_brick_2"] = Observed(np.add(task.blocks[1].pos, (0.05, 0.0, 0.0)), 0.0, 0.0)
    assert ex._support_shift(steps["4x2_brick_3"])[0] == 0.002  # executor.support_shift_max in sim.yaml


def test_with_noisy_perception_a_supporter_shift_counts_only_beyond_four_standard_errors(gt, profile):
    import numpy as np

    from wbm_gen.runtime.seeds import perception_generator
    from wbm_gen.sim.sensors.perception import NoisyPerception, perception_spec

    task = load_task(gt(2, "task_079"))
    plan = solve(task, profile)
    ex, scene = _executor(task, profile, noise=(0.0, 0.001))  # a jitter alone: looks average it away
    steps = {s.name: s for s in plan.steps}
    sup = task.blocks[1]  # 2x2_brick_2, what 4x2_brick_3 rests on
    ex.placed = {sup.name: sup}
    _observe(ex, NoisyPerception(scene, perception_generator(0), perception_spec("noisy")))
    # one look 1.5 mm off: within 4 standard errors (4 x 1 mm): noise, not a sag
    ex.tracked[sup.name] = (np.add(sup.pos[:2], (0.0, 0.0015)), 1)
    assert ex._support_shift(steps["4x2_brick_3"]) == (0.0, 0.0)
    # 100 looks averaging 0.6 mm off: the standard error is 0.1 mm, so the shift is real
    ex.tracked[sup.name] = (np.add(sup.pos[:2], (0.0, 0.0006)), 100)
    sx, sy = ex._support_shift(steps["4x2_brick_3"])
    assert sx == 0.0 and abs(sy - 0.0006) < 1e-12
    # an assumed 1 mm bias does not average away: 4 standard errors are 4 mm, beyond any sag (and the cap)
    biased, _ = _executor(task, profile, noise=(0.001, 0.0003))
    biased.placed, biased.seen, biased.tracked = ex.placed, ex.seen, ex.tracked
    assert biased._support_shift(steps["4x2_brick_3"]) == (0.0, 0.0)


def test_the_set_down_aims_away_from_placed_neighbours_on_its_layer(gt, profile):
    """Hand-derived: tier3/task_004's 2x2_brick_1 at y 0.164 sits one body gap beside 2x2_brick_2 at y 0.132
    (2x2 bodies 31.8 mm on a 32 mm pitch): with brick 2 placed it is aimed +y, away from it, by the clearance."""
    from wbm_gen.model.task import Brick, Task
    from wbm_gen.sim import Executor, load_sim_params
    from wbm_gen.sim.control.driver import RobotState

    prm = load_sim_params()
    task = load_task(gt(3, "task_004"))
    state = RobotState(0.05, 0.08)
    # exact perception: the looks at the held brick leave nothing to clear
    assert Executor(state, task, profile, prm)._neighbour_shift("2x2_brick_1") == (0.0, 0.0)
    # 2 mm jitter, 20 looks: 0.447 mm averaged, with the grasp's 0.4 mm estimate 0.298 mm; twice that tops the 0.4 mm
    c = float(prm.executor["neighbour_clearance"])
    assert float(prm.executor["held_creep"]) == 0.0004 and 2 * 0.298e-3 > c
    ex = Executor(state, task, profile, prm, noise=(0.0, 0.002))
    targets = {b.name: b for b in task.blocks}
    assert ex._neighbour_shift("2x2_brick_1") == (0.0, 0.0)  # nothing placed yet
    ex.placed["2x2_brick_2"] = targets["2x2_brick_2"]
    assert ex._neighbour_shift("2x2_brick_1") == (0.0, c)
    # the layer above rests on them: it is not beside them
    ex.placed["2x2_brick_1"] = targets["2x2_brick_1"]
    assert ex._neighbour_shift("2x2_brick_3") == (0.0, 0.0)
    # a brick between two placed ones along x: the pushes cancel; with one of them only, it is pushed away from it
    row = [Brick(f"b{i}", "brick_2x2", "red", (0.032 * i, 0.148, 0.0), (0, 0, 0)) for i in range(3)]
    ex = Executor(state, Task(tuple(row), None, None), profile, prm, noise=(0.0, 0.002))
    ex.placed = {"b0": row[0], "b2": row[2]}
    assert ex._neighbour_shift("b1") == (0.0, 0.0)
    # between two neighbours there is no side to aim away from: the held brick is looked at longer
    looks, between = int(prm.executor["held_looks"]), int(prm.executor["held_looks_between"])
    assert between > looks and ex._looks("b1") == between
    del ex.placed["b2"]
    assert ex._neighbour_shift("b1") == (c, 0.0) and ex._looks("b1") == looks
    # with exact perception one look is as good as many, neighbours or not
    exact = Executor(state, Task(tuple(row), None, None), profile, prm)
    exact.placed = {"b0": row[0], "b2": row[2]}
    assert exact._looks("b1") == 1
