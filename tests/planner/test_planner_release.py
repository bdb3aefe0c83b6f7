"""The released set: every task gets a verdict, every plan passes the verifier, small tasks match brute force."""

from __future__ import annotations

import json
import statistics
from pathlib import Path

import jsonschema
import pytest

from planner_helpers import brute_force_count
from wbm_gen.model import load_task
from wbm_gen.model.plan import PRESS_MODELS
from wbm_gen.planner import check_plan, solve

SCHEMA = json.loads((Path(__file__).resolve().parents[2] / "schema" / "plan.schema.json").read_text())


@pytest.fixture(scope="module")
def tasks(dataset):
    files = sorted((dataset / "benchmark_tasks").glob("tier*/task_*.yaml"))
    assert len(files) == 400
    return [(f, load_task(f)) for f in files]


@pytest.mark.parametrize("model", PRESS_MODELS)
def test_every_released_plan_passes_check_plan(tasks, profile, model):
    validator = jsonschema.Draft202012Validator(SCHEMA)
    for f, task in tasks:
        plan = solve(task, profile, model, task_path=str(f))
        assert not list(validator.iter_errors(plan.to_dict())), f
        res = check_plan(task, plan, profile)
        assert res.valid, (f, [str(v) for v in res.violations])
        if not plan.certified:
            assert plan.reason.exhaustive and plan.reason.blocking


def test_press_models_are_nested(tasks, profile):
    # none accepts everything supported accepts, which accepts everything center accepts
    for f, task in tasks:
        if int(f.parent.name[4:]) < 3:
            continue
        v = {m: solve(task, profile, m).certified for m in PRESS_MODELS}
        assert v["center"] <= v["supported"] <= v["none"], f


def test_small_released_tasks_match_brute_force(tasks, profile):
    n = 0
    for f, task in tasks:
        if len(task.blocks) > 6 or int(f.parent.name[4:]) < 3:
            continue
        for model in ("center", "supported"):
            assert solve(task, profile, model, count_orders=True).stats.orders == brute_force_count(task, model,
                                                                                                 profile), f
        n += 1
    assert n > 20


# ---------------------------------------------------------------- the README's figures
#
# README "Solve and check plans" states these; the test holds the code to them (and the README to the
# test: each figure must still be written there). Every certified plan behind them is replayed by
# check_plan above, which shares no code with the search.

README = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
CERTIFIED_PER_TIER = {"center": (100, 100, 99, 44), "supported": (100, 100, 99, 98), "none": (100, 100, 99, 99)}
# the named infeasible tasks: a boxed-in layer (all models), a cantilever past the ground bricks (not `none`)
NAMED_INFEASIBLE = {"center": {"tier3/task_079", "tier4/task_051", "tier4/task_001"},
                    "supported": {"tier3/task_079", "tier4/task_051", "tier4/task_001"},
                    "none": {"tier3/task_079", "tier4/task_051"}}
MEDIAN_ORDERS = (1, 1, 10, 155)


def _key(f: Path) -> str:
    return f"{f.parent.name}/{f.stem}"


@pytest.fixture(scope="module")
def counted(tasks, profile):
    """Supported-model plans with order counts, per task key."""
    return {_key(f): solve(task, profile, "supported", count_orders=True) for f, task in tasks}


@pytest.mark.parametrize("model", PRESS_MODELS)
def test_readme_certified_counts_and_infeasible_tasks(tasks, profile, model):
    plans = {_key(f): solve(task, profile, model) for f, task in tasks}
    per_tier = tuple(sum(1 for k, p in plans.items() if k.startswith(f"tier{t}/") and p.certified)
                     for t in (1, 2, 3, 4))
    assert per_tier == CERTIFIED_PER_TIER[model]
    assert f"`{model}` {'/'.join(map(str, per_tier))}" in README
    infeasible = {k for k, p in plans.items() if not p.certified}
    if model == "center":  # center rejects 56 tier-4 tasks, the two named ones among them
        assert NAMED_INFEASIBLE[model] <= infeasible and len(infeasible) == 400 - sum(per_tier)
    else:  # the named tasks are all there is
        assert infeasible == NAMED_INFEASIBLE[model]


def test_readme_names_the_infeasible_tasks():
    for k in NAMED_INFEASIBLE["supported"]:
        assert f"`{k}`" in README


def test_readme_median_orders(counted):
    medians = []
    for t in (1, 2, 3, 4):
        orders = sorted(p.stats.orders for k, p in counted.items() if k.startswith(f"tier{t}/") and p.certified)
        assert len(orders) == CERTIFIED_PER_TIER["supported"][t - 1] and all(o >= 1 for o in orders)
        medians.append(statistics.median(orders))
    assert tuple(medians) == MEDIAN_ORDERS
    assert "(supported): " + " / ".join(map(str, MEDIAN_ORDERS)) in README
    # tiers 1-2 are columns: one brick per layer, so exactly one order each
    assert {p.stats.orders for k, p in counted.items() if k[:5] in ("tier1", "tier2")} == {1}
