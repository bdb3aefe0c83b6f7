"""The ABD search: exactness against brute force, hand-made cases, counting, determinism."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from planner_cases import CASES, DATA, case_text
from planner_helpers import PROFILE, brute_force_count, drop_stack, grid_brick
from wbm_gen.model import load_task, make_task
from wbm_gen.model.plan import PRESS_MODELS
from wbm_gen.planner import solve
from wbm_gen.planner.search import Search
from wbm_gen.planner.verify import check_plan, order_problems
from wbm_gen.planner.voxel import Structure

KINDS = ("brick_2x2", "brick_4x2")

# Random stacks: bricks dropped on a small grid land on whatever is under them (>= 50 % support).
# Even cell offsets on a 6x6 patch pack layers tightly, so grasp blocking and boxed-in layers occur;
# odd offsets give overhangs and cantilevers for the press models.
brick_spec = st.tuples(st.sampled_from(KINDS), st.sampled_from((0, 90)), st.integers(0, 4), st.integers(0, 4))
stack = st.lists(brick_spec, min_size=1, max_size=7)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(specs=stack, model=st.sampled_from(PRESS_MODELS))
def test_verdict_and_count_equal_brute_force(specs, model):
    task = drop_stack(specs)
    plan = solve(task, PROFILE, model, count_orders=True)
    expected = brute_force_count(task, model)
    assert plan.stats.orders == expected
    assert plan.certified == (expected > 0)
    if plan.certified:
        assert check_plan(task, plan, PROFILE).valid
    else:
        assert plan.reason.blocking


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(specs=st.lists(st.tuples(st.sampled_from(KINDS), st.sampled_from((0, 90)),
                                st.integers(0, 2).map(lambda v: 2 * v), st.integers(0, 2).map(lambda v: 2 * v)),
                      min_size=3, max_size=7),
       model=st.sampled_from(PRESS_MODELS))
def test_packed_layers_equal_brute_force(specs, model):
    task = drop_stack(specs)
    plan = solve(task, PROFILE, model, count_orders=True)
    assert plan.stats.orders == brute_force_count(task, model)


def test_case_files_are_generated_from_code():
    for case in CASES:
        assert (DATA / f"{case.name}.yaml").read_text(encoding="utf-8") == case_text(case), case.name


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
@pytest.mark.parametrize("model", PRESS_MODELS)
def test_hand_made_cases(case, model):
    task = load_task(DATA / f"{case.name}.yaml")
    plan = solve(task, PROFILE, model, count_orders=True)
    assert plan.certified == case.certified[model]
    assert check_plan(task, plan, PROFILE).valid
    if plan.certified:
        assert plan.stats.orders == brute_force_count(task, model)
        if "orders" in case.extra:
            assert plan.stats.orders == case.extra["orders"]
    else:
        r = plan.reason
        assert r.check == case.check
        assert set(case.blocking) == set(r.blocking)
        if case.never_placed is not None:
            assert set(r.never_placed) == set(case.never_placed)
        assert plan.stats.orders == 0 == brute_force_count(task, model)
    if case.file_order_fails:
        by_layer = [b.name for b in sorted(task.blocks, key=lambda b: b.pos[2])]
        assert order_problems(task, by_layer, PROFILE, model)


def test_boxed_square_witness_names_the_square_and_its_grasps():
    task = load_task(DATA / "boxed_square.yaml")
    r = solve(task, PROFILE, "supported").reason
    assert set(r.dead_end) == {"2x2_brick_1", "2x2_brick_2", "2x2_brick_3", "2x2_brick_4"}
    assert r.exhaustive
    for c in r.candidates:
        assert c.fails == ("reachable",)
        assert set(c.blockers) == {"x", "y"} and all(c.blockers.values())
    assert "2x2_brick_5" not in r.never_placed and "4x2_brick_6" not in r.never_placed


def test_cantilever_tip_fails_press_only():
    task = load_task(DATA / "cantilever_tip.yaml")
    r = solve(task, PROFILE, "center").reason
    (cand,) = r.candidates
    assert cand.brick == "2x2_brick_3" and cand.fails == ("press_stable",)


def test_half_overhang_is_on_the_boundary_and_stable_under_center():
    # a 2x2 shifted by one stud on a 2x2: its centre lies exactly over the lower brick's edge
    task = make_task([grid_brick(1, "brick_2x2", 0, 0, 0), grid_brick(2, "brick_2x2", 1, 0, 1)])
    assert solve(task, PROFILE, "center").certified


def test_plan_is_deterministic_and_in_assembly_order():
    task = load_task(DATA / "pinned_middle.yaml")
    a, b = solve(task, PROFILE), solve(task, PROFILE)
    assert a.order == b.order
    names = [s.name for s in a.steps]
    assert sorted(names) == sorted(x.name for x in task.blocks)
    pos = {n: i for i, n in enumerate(names)}
    for s in a.steps:
        assert all(pos[d] < pos[s.name] for d in s.depends_on)


def test_counting_refused_beyond_the_limit_with_a_note():
    specs = [("brick_2x2", 0, 3 * i, 0) for i in range(6)]
    task = drop_stack(specs)
    plan = solve(task, PROFILE, count_orders=True, max_count_bricks=5)
    assert plan.certified and plan.stats.orders is None and "limited to 5" in plan.stats.note
    full = solve(task, PROFILE, count_orders=True)
    assert full.stats.orders == math.factorial(6)  # six separate bricks: any order
    assert full.stats.orders_per_brick == pytest.approx(math.factorial(6) ** (1 / 6), rel=1e-5)


def test_mean_branching_of_independent_bricks():
    # k separate bricks: the feasible states are all subsets; a state with m bricks has m choices
    k = 4
    task = drop_stack([("brick_2x2", 0, 3 * i, 0) for i in range(k)])
    plan = solve(task, PROFILE, count_orders=True)
    states = [m for m in range(1, k + 1) for _ in range(math.comb(k, m))]
    assert plan.stats.mean_branching == pytest.approx(sum(states) / len(states))


def test_single_column_has_one_order():
    task = drop_stack([("brick_4x2", 0, 0, 0)] * 5)
    plan = solve(task, PROFILE, count_orders=True)
    assert plan.stats.orders == 1 and plan.stats.mean_branching == 1.0
    assert [s.layer for s in plan.steps] == [0, 1, 2, 3, 4]


def test_dead_state_pruning_is_sound():
    # the relaxed closure must never call a feasible state dead: check it on every state of a few stacks
    for specs in ([("brick_2x2", 0, 0, 0), ("brick_4x2", 0, 0, 0), ("brick_2x2", 0, 3, 0), ("brick_2x2", 90, 2, 2)],
                  [("brick_2x2", 0, 0, 0), ("brick_2x2", 0, 2, 0), ("brick_2x2", 0, 0, 2), ("brick_2x2", 0, 2, 2),
                   ("brick_4x2", 0, 1, 1)]):
        task = drop_stack(specs)
        for model in PRESS_MODELS:
            s = Search(Structure.of(task, PROFILE), model)
            for state in range(1, s.structure.full + 1):
                if s.feasible(state):
                    assert s.closure_ok(state), (specs, model, state)


def test_empty_task_is_certified():
    plan = solve(make_task([]), PROFILE)
    assert plan.certified and plan.steps == ()


def test_unknown_press_model_is_refused():
    from wbm_gen.model.errors import UsageError

    with pytest.raises(UsageError, match="sideways"):
        solve(make_task([]), PROFILE, "sideways")


@pytest.mark.parametrize("name", ["boxed_square", "cantilever_tip", "floating"])
def test_cheap_witness_without_exploration_is_still_checkable(name):
    # witness_budget=0 skips the exploration (for callers that only need the verdict): the fallback
    # witness is flagged non-exhaustive, names provably never-placed bricks, and passes check-plan
    task = load_task(DATA / f"{name}.yaml")
    full = solve(task, PROFILE, "center")
    cheap = solve(task, PROFILE, "center", witness_budget=0)
    assert not cheap.certified and not cheap.reason.exhaustive
    assert set(cheap.reason.never_placed) <= set(full.reason.never_placed)
    assert cheap.reason.blocking
    assert check_plan(task, cheap, PROFILE).valid
