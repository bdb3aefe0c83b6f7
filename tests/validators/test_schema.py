"""The ``schema`` check: the fast conformance walk agrees with jsonschema; errors are located."""

from __future__ import annotations

import json

from hypothesis import given, settings, strategies as st
from jsonschema import Draft202012Validator

from wbm_gen.model import load_yaml_text
from wbm_gen.validators.schema import check_schema, conforms, load_schema, schema_name_for

NUM = st.one_of(st.integers(-5, 5), st.floats(-1, 1), st.integers(-10**500, 10**500), st.floats(-1e5, 1e5), st.booleans(), st.none(), st.text(max_size=2),
                st.floats(allow_nan=True, allow_infinity=True))
VEC = st.one_of(st.lists(NUM, min_size=2, max_size=4), st.just([0.0, 0.1, 0.0]), st.text(max_size=2))
BRICK = st.fixed_dictionaries(
    {"name": st.one_of(st.sampled_from(["4x2_brick_1", "a", "", "bad name", "x\n", "-x"]), st.text(max_size=5)),
     "type": st.sampled_from(["brick_4x2", "brick_2x2", "brick_6x2", 3]),
     "color": st.sampled_from(["red", "blue", "green", "yellow", "pink", None]),
     "pos": VEC, "rotation": VEC},
    optional={"extra": NUM})
DOC = st.one_of(
    st.fixed_dictionaries({"blocks": st.lists(BRICK, max_size=3)},
                          optional={"initial_blocks": st.lists(BRICK, max_size=3), "notes": NUM}),
    st.lists(BRICK, max_size=2), NUM)


@settings(max_examples=400, deadline=None)
@given(DOC)
def test_fast_walk_equals_jsonschema(profile, doc):
    name = "ground_truth" if isinstance(doc, dict) and "initial_blocks" in doc else "task"
    errors = list(Draft202012Validator(load_schema(name)).iter_errors(doc))
    fast = conforms(doc, name, profile.brick_types.keys(), set(profile.colors))
    finite = "NaN" not in json.dumps(doc) and "Infinity" not in json.dumps(doc)
    assert fast == (not errors and finite)


def test_released_files_conform(released_files, profile):
    from wbm_gen.model.io import load_yaml_file

    for p in released_files[::37]:
        doc = load_yaml_file(p)
        assert conforms(doc.data, schema_name_for(doc), profile.brick_types.keys(), set(profile.colors))
        assert not list(Draft202012Validator(load_schema(schema_name_for(doc))).iter_errors(doc.data))


def test_errors_are_located_with_lines(profile):
    doc = load_yaml_text("blocks:\n- name: a\n  type: brick_4x2\n  color: purple\n  pos: [0, 0, 0]\n"
                         "  rotation: [0, 0]\n", "t.yaml")
    found = {(f.location, f.severity) for f in check_schema(doc, profile)}
    assert found == {("$.blocks[0].color", "error"), ("$.blocks[0].rotation", "error")}
    assert {doc.line_of(f.location) for f in check_schema(doc, profile)} == {4, 6}


def test_schemas_are_valid_draft_2020_12():
    for name in ("task", "ground_truth"):
        Draft202012Validator.check_schema(load_schema(name))
