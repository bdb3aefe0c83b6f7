"""Failure triage: which part of the system a failed run points at (planner, physics, control, executor).

A run record (:meth:`.runner.RunRecord.to_dict`) that did not succeed is put in one class, by the first
rule that holds, in this order:

1. ``planner``: the planner certified the task infeasible (it was not run), or the plan could not be used.
2. ``physics``: MuJoCo reported a warning (the physics diverged, e.g. ``bad_qacc``), or every step placed its
   brick as observed and the structure moved afterwards with no robot touching it (drift, clutch creep).
3. ``control``: the arm's controller missed a goal (an ``unreachable`` event: out of reach, or stopped by a joint
   limit) up to the end of the first failed step: the executor asked for a pose the arm did not take.
4. ``executor``: the rest: a grasp that failed, a brick that did not seat or landed off its target, a placed
   brick knocked over by the robot's own motion (``hand_contact``), as the executor's step record says.

The class is a pointer for the person who reads the failure, not a proof: the line also carries the step
and the events it rests on.
"""

from __future__ import annotations

from typing import Any

PLANNER, PHYSICS, CONTROL, EXECUTOR = "planner", "physics", "control", "executor"
#: The classes, in the order their rules are tried.
CLASSES = (PLANNER, PHYSICS, CONTROL, EXECUTOR)
#: Controller events (``events.EventMonitor.finish``) that make a failure the controller's (a ``joint_limit`` hit
#: whose goal was still reached does not).
CONTROL_EVENTS = ("unreachable",)


def first_bad_step(record: dict[str, Any]) -> dict[str, Any] | None:
    """The first step whose brick was not placed as observed, or that knocked a placed brick out of tolerance."""
    return next((s for s in record.get("steps") or () if s["status"] != "placed" or s.get("disturbed")), None)


def triage(record: dict[str, Any]) -> tuple[str, str] | None:
    """(class, one-line reason) of a run that did not succeed; None for a success or a run that errored.

    Args:
        record: A run record as a dict (``RunRecord.to_dict()`` or its JSON).
    """
    status = record.get("status")
    if status == "infeasible":
        return PLANNER, f"certified infeasible: {record.get('error')}"
    if status != "ran" or not record.get("score") or record["score"].get("success"):
        return None
    warn = record.get("physics_warnings") or {}
    if warn:
        return PHYSICS, "MuJoCo warnings " + ", ".join(f"{k} x{v}" for k, v in sorted(warn.items()))
    events = record.get("events") or []
    bad = first_bad_step(record)
    if bad is None:
        touched = [e for e in events if e["kind"] == "hand_contact"]
        if not touched:
            return PHYSICS, "every step placed as observed; the structure moved afterwards, untouched"
        return EXECUTOR, f"every step placed as observed; the robot touched {touched[0]['brick']} afterwards"
    end = float(bad.get("sim_time") or 0.0)
    ctl = [e for e in events if e["kind"] in CONTROL_EVENTS and e["t0"] <= end]
    if ctl:
        e = ctl[0]
        return CONTROL, (f"{e['kind']} ({e['brick'] or 'no joint on a limit'}, goal missed by {e['value'] * 1000:.1f} mm) "
                         f"at {e['t0']:.2f} s ({e['state']}), before step {bad['step']} failed")
    return EXECUTOR, f"step {bad['step']} ({bad['name']}): {bad['status']}"
