"""Failure triage: each class's rule, on run records built by hand, and on a real failed run."""

from __future__ import annotations

from dataclasses import replace

import pytest

from wbm_gen.sim.run.triage import CONTROL, EXECUTOR, PHYSICS, PLANNER, triage


def _record(steps, *, success=False, events=(), warnings=None, status="ran"):
    return {"task": "tier1/task_001", "status": status, "error": None, "steps": list(steps),
            "score": {"success": success, "accuracy": 0.5}, "events": list(events),
            "physics_warnings": warnings or {}}


def _step(n, status="placed", t=10.0, disturbed=()):
    return {"step": n, "name": f"b{n}", "status": status, "sim_time": t, "disturbed": list(disturbed), "detail": ""}


def _event(kind, t, brick="", value=0.01, state="move b2"):
    return {"kind": kind, "brick": brick, "t0": t, "t1": t, "value": value, "state": state}


def test_a_success_or_an_error_has_no_class():
    assert triage(_record([_step(1)], success=True)) is None
    assert triage(_record([], status="error")) is None


def test_certified_infeasible_is_the_planners():
    rec = _record([], status="infeasible")
    rec["error"] = "no brick can be removed"
    assert triage(rec) == (PLANNER, "certified infeasible: no brick can be removed")


def test_mujoco_warnings_are_physics_whatever_the_steps_say():
    rec = _record([_step(1, "grasp_failed")], warnings={"bad_qacc": 3},
                  events=[_event("unreachable", 1.0)])
    assert triage(rec)[0] == PHYSICS and "bad_qacc x3" in triage(rec)[1]


def test_every_step_placed_then_the_structure_moved_untouched_is_physics_touched_is_the_executor():
    steps = [_step(1), _step(2)]
    assert triage(_record(steps))[0] == PHYSICS
    touched = _record(steps, events=[_event("hand_contact", 30.0, "b1", 4, "park")])
    assert triage(touched) == (EXECUTOR, "every step placed as observed; the robot touched b1 afterwards")


def test_a_missed_goal_up_to_the_failed_step_is_the_controllers():
    steps = [_step(1, t=10.0), _step(2, "misplaced", t=20.0)]
    assert triage(_record(steps, events=[_event("unreachable", 15.0, "joint4")]))[0] == CONTROL
    # after the failed step ended it cannot have caused it
    assert triage(_record(steps, events=[_event("unreachable", 25.0)]))[0] == EXECUTOR
    # a joint on its clamp with the goal still reached is not a missed goal
    assert triage(_record(steps, events=[_event("joint_limit", 15.0, "joint7")]))[0] == EXECUTOR


def test_the_first_bad_step_names_the_executor_class():
    steps = [_step(1), _step(2, "placed", disturbed=["b1"]), _step(3, "not_seated")]
    assert triage(_record(steps)) == (EXECUTOR, "step 2 (b2): placed")
    assert triage(_record([_step(1, "grasp_failed")])) == (EXECUTOR, "step 1 (b1): grasp_failed")


def test_a_real_failed_run_is_triaged_in_its_record_and_on_its_failure_line(gt, profile):
    from wbm_gen.planner import solve
    from wbm_gen.model import load_task
    from wbm_gen.sim.run.runner import render_table, run_task

    path = gt(1, "task_001")
    plan = solve(load_task(path), profile)
    # the top brick first: it has nothing to sit on, so it is not seated where it belongs
    bad = replace(plan, steps=tuple(reversed(plan.steps)))
    rec = run_task(path, bad, profile=profile, robot="hand").to_dict()
    assert rec["score"]["success"] is False
    assert rec["triage"]["class"] == EXECUTOR and rec["triage"]["why"].startswith(f"step {plan.steps[-1].step} ")
    assert f"{rec['task']}: failed [executor]" in render_table([rec])


@pytest.mark.parametrize("kind", ["unreachable", "joint_limit"])
def test_the_monitor_adds_controller_events_with_the_state_they_happened_in(kind, gt, profile):
    from wbm_gen.model import load_task
    from wbm_gen.sim.control.arm import ControlEvent
    from wbm_gen.sim.run.events import EventMonitor
    from wbm_gen.sim.world.scene import build_scene

    scene = build_scene(load_task(gt(1, "task_001")), profile)
    mon = EventMonitor(scene)
    mon.phase("move", "4x2_brick_1")
    scene.run_for(0.1)
    mon.phase("press", "4x2_brick_1")
    reached = kind == "joint_limit"
    evs = [ControlEvent(kind, 0.05, ("joint7",), 0.004, "", reached),
           ControlEvent(kind, 0.06, ("joint7",), 0.006, "", reached)]  # 10 ms apart: one event
    (ev,) = [e for e in mon.finish({}, evs) if e.kind == kind]
    assert (ev.brick, ev.t0, ev.t1, ev.value, ev.state) == ("joint7", 0.05, 0.06, 0.006, "move 4x2_brick_1")
