"""The independent verifier: accepts solver plans, rejects every kind of broken plan."""

from __future__ import annotations

import dataclasses

import pytest

from planner_cases import DATA
from planner_helpers import PROFILE
from wbm_gen.model import load_task
from wbm_gen.model.plan import PlanGrasp
from wbm_gen.planner import check_plan, solve


@pytest.fixture(scope="module")
def pinned():
    task = load_task(DATA / "pinned_middle.yaml")
    return task, solve(task, PROFILE)


def _checks(task, plan, **kw):
    res = check_plan(task, plan, PROFILE, **kw)
    return {(v.step, v.check) for v in res.violations}, res


def _renumber(steps):
    return tuple(dataclasses.replace(s, step=i) for i, s in enumerate(steps, start=1))


def test_solver_plan_is_valid(pinned):
    task, plan = pinned
    res = check_plan(task, plan, PROFILE)
    assert res.valid and res.steps == len(task.blocks)


def test_reversed_order_is_rejected_at_the_first_bad_step(pinned):
    task, plan = pinned
    bad = dataclasses.replace(plan, steps=_renumber(reversed(plan.steps)))
    found, res = _checks(task, bad)
    assert not res.valid
    assert (1, "supported") not in found and (1, "order") in found  # the top brick first: its supporters missing


def test_blocked_grasp_is_rejected(pinned):
    task, plan = pinned
    # the middle brick 2x2_brick_5 blocks the x-grasp of its x-neighbours (1, 2) and the y-grasp of its
    # y-neighbours (3, 4); at least two of them come after it: name the blocked axis for each of those
    order = [s.name for s in plan.steps]
    toward = {"2x2_brick_1": "x", "2x2_brick_2": "x", "2x2_brick_3": "y", "2x2_brick_4": "y"}
    later = [k for k, nm in enumerate(order) if nm in toward and k > order.index("2x2_brick_5")]
    assert len(later) >= 2
    for k in later:
        s = plan.steps[k]
        steps = list(plan.steps)
        steps[k] = dataclasses.replace(s, grasp=PlanGrasp(toward[s.name], s.grasp.opening, s.grasp.approach))
        found, res = _checks(task, dataclasses.replace(plan, steps=tuple(steps)))
        assert (k + 1, "grasp") in found
        assert any("2x2_brick_5" in v.message for v in res.violations)


def test_wrong_identity_and_numbers_are_rejected(pinned):
    task, plan = pinned
    s0 = plan.steps[0]
    steps = list(plan.steps)
    steps[0] = dataclasses.replace(s0, color="purple", type="brick_4x2" if s0.type != "brick_4x2" else "brick_2x2",
                                   grasp=PlanGrasp(s0.grasp.axis, s0.grasp.opening + 0.01, (1.0, 0.0, 0.0)),
                                   depends_on=("4x2_brick_6",))
    found, _ = _checks(task, dataclasses.replace(plan, steps=tuple(steps)))
    assert {(1, "identity"), (1, "grasp"), (1, "order")} <= found


def test_missing_and_duplicate_steps(pinned):
    task, plan = pinned
    dup = plan.steps[:-1] + (dataclasses.replace(plan.steps[0], step=len(plan.steps)),)
    found, _ = _checks(task, dataclasses.replace(plan, steps=dup))
    assert (len(plan.steps), "identity") in found and (None, "identity") in found


def test_press_location_is_checked():
    task = load_task(DATA / "cantilever_tip.yaml")
    plan = solve(task, PROFILE, "none")
    assert check_plan(task, plan, PROFILE).valid
    found, _ = _checks(task, plan, press_model="center")
    assert (3, "press") in found
    steps = list(plan.steps)
    x, y, z = steps[0].press_location
    steps[0] = dataclasses.replace(steps[0], press_location=(x + 0.1, y, z))  # off the brick
    found, _ = _checks(task, dataclasses.replace(plan, steps=tuple(steps)))
    assert (1, "press") in found


def test_plan_for_another_task_is_rejected(pinned):
    task, plan = pinned
    other = load_task(DATA / "tight_layer.yaml")
    found, _ = _checks(other, plan)
    assert (None, "task") in found


def test_infeasible_witness_is_confirmed_and_a_fake_one_is_not():
    task = load_task(DATA / "boxed_square.yaml")
    plan = solve(task, PROFILE)
    res = check_plan(task, plan, PROFILE)
    assert res.valid and res.note
    fake_state = dataclasses.replace(plan.reason, dead_end=plan.reason.dead_end + ("2x2_brick_5",))
    found, _ = _checks(task, dataclasses.replace(plan, reason=fake_state))
    assert (None, "reason") in found
    # claiming a brick that can be placed last is a dead end
    fake = dataclasses.replace(plan.reason, dead_end=("4x2_brick_6", "2x2_brick_7"),
                               candidates=plan.reason.candidates[:0])
    found, _ = _checks(task, dataclasses.replace(plan, reason=fake))
    assert (None, "reason") in found
