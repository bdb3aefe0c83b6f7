"""Plan data class: round trip, malformed documents, and the JSON Schema contract."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest

from planner_cases import CASES, DATA
from planner_helpers import PROFILE
from wbm_gen.model import load_task
from wbm_gen.model.errors import PlanError
from wbm_gen.model.io import load_yaml_text
from wbm_gen.model.plan import load_plan, plan_from_dict
from wbm_gen.planner import solve

SCHEMA = json.loads((Path(__file__).resolve().parents[2] / "schema" / "plan.schema.json").read_text())
VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)


def test_schema_is_valid_draft_2020_12():
    jsonschema.Draft202012Validator.check_schema(SCHEMA)


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_emitted_plans_match_the_schema_and_round_trip(case, tmp_path):
    task = load_task(DATA / f"{case.name}.yaml")
    for count in (False, True):
        plan = solve(task, PROFILE, count_orders=count)
        for fmt, suffix in (("yaml", ".plan.yaml"), ("json", ".plan.json")):
            p = tmp_path / f"{case.name}{suffix}"
            p.write_text(plan.dumps(fmt), encoding="utf-8")
            doc = load_yaml_text(p.read_text()) if fmt == "yaml" else json.loads(p.read_text())
            data = doc.data if fmt == "yaml" else doc
            assert not list(VALIDATOR.iter_errors(data))
            assert load_plan(p) == plan


def test_plan_records_task_identity_and_solver():
    task = load_task(DATA / "tight_layer.yaml")
    d = solve(task, PROFILE).to_dict()
    import wbm_gen

    assert d["task"]["blocks_sha256"] == task.blocks_sha256()
    assert d["solver"]["version"] == wbm_gen.__version__
    assert d["press_model"] == "supported" and d["status"] == "certified"


@pytest.mark.parametrize("mutate, where", [
    (lambda d: d.pop("status"), "$"),
    (lambda d: d.update(status="maybe"), "$.status"),
    (lambda d: d.update(press_model="hard"), "$.press_model"),
    (lambda d: d["steps"][0].update(pos=[0, 1]), "$.steps[0].pos"),
    (lambda d: d["steps"][1]["grasp"].pop("axis"), "$.steps[1].grasp"),
    (lambda d: d.update(format="other/9"), "$.format"),
])
def test_malformed_plans_raise_plan_error_with_path(mutate, where):
    task = load_task(DATA / "tight_layer.yaml")
    d = solve(task, PROFILE).to_dict()
    mutate(d)
    with pytest.raises(PlanError) as exc:
        plan_from_dict(d, "x.plan.yaml")
    assert exc.value.path == where
    assert list(VALIDATOR.iter_errors(d))  # the schema rejects it too


def test_infeasible_without_reason_is_rejected():
    d = solve(load_task(DATA / "boxed_square.yaml"), PROFILE).to_dict()
    d["reason"] = None
    with pytest.raises(PlanError):
        plan_from_dict(d)
    assert list(VALIDATOR.iter_errors(d))
