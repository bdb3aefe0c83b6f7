"""The released set: every task gets a verdict, every plan passes the verifier, small tasks match brute force."""

from __future__ import annotations

import json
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
