"""Fuzzing: arbitrary YAML documents and mutated released files never raise out of the CLI."""

from __future__ import annotations

import json

import yaml
from hypothesis import HealthCheck, given, settings, strategies as st

from wbm_gen.cli.main import main
from wbm_gen.model.io import dump_yaml

scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**20, 10**20), st.integers(-10**400, 10**400), st.floats(allow_nan=True),
                    st.text(max_size=12), st.sampled_from(["brick_4x2", "brick_2x2", "red", "blue", "blocks"]))
values = st.recursive(scalars, lambda c: st.one_of(st.lists(c, max_size=5),
                                                   st.dictionaries(st.one_of(st.text(max_size=8), st.sampled_from(
                                                       ["blocks", "initial_blocks", "name", "type", "color", "pos",
                                                        "rotation"])), c, max_size=5)), max_leaves=30)

SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


def _check(tmp_path, capsys, text: str, name="t.yaml"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    for fmt in ("text", "json"):
        code = main(["validate", "--format", fmt, str(p)])
        cap = capsys.readouterr()
        assert code in (0, 1), cap.err
        assert "Traceback" not in cap.err
        if fmt == "json":
            json.loads(cap.out)


@SETTINGS
@given(values)
def test_arbitrary_documents(tmp_path, capsys, doc):
    _check(tmp_path, capsys, yaml.safe_dump(doc))


@SETTINGS
@given(st.text(max_size=200))
def test_arbitrary_text(tmp_path, capsys, text):
    _check(tmp_path, capsys, text)


mutations = st.lists(st.tuples(st.integers(0, 11), st.sampled_from(["name", "type", "color", "pos", "rotation", "drop",
                                                                    "extra"]), values), min_size=1, max_size=4)


@SETTINGS
@given(st.sampled_from([f"tier{t}/task_{i:03d}.yaml" for t in (1, 2, 3, 4) for i in (1, 7, 50, 99)]),
       st.sampled_from(["blocks", "initial_blocks"]), mutations, st.integers(-3, 3))
def test_mutated_released_files(tmp_path, capsys, dataset, name, section, muts, shift):
    doc = yaml.safe_load((dataset / "ground_truth" / name).read_text())
    bricks = doc[section]
    for idx, key, value in muts:
        b = bricks[idx % len(bricks)]
        if key == "drop":
            b.pop(list(b)[idx % len(b)], None) if b else None
        elif key == "extra":
            b[f"x{idx}"] = value
        elif (key in ("pos", "rotation") and isinstance(value, (int, float)) and not isinstance(value, bool)
              and isinstance(b.get(key), list) and len(b[key]) == 3):
            # an earlier mutation may have replaced or dropped the list; then this one replaces it whole
            b[key][idx % 3] = value  # a numeric mutation keeps the shape, so geometry checks run
        else:
            b[key] = value
    for b in doc["blocks"]:
        if isinstance(b, dict) and isinstance(b.get("pos"), list) and b["pos"] and isinstance(b["pos"][0], float):
            b["pos"][0] += shift * 0.0123
    _check(tmp_path, capsys, dump_yaml(doc))
