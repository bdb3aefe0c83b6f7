"""The final-state format: build, dump, load, quaternions, and located errors for malformed files."""

from __future__ import annotations

import json
import math

import pytest

from wbm_gen.model import Brick, UsageError
from wbm_gen.model.final_state import (FinalState, FinalStateError, Timing, load_final_state, quat_to_rpy,
                                       final_state_from_document)
from wbm_gen.model.io import load_yaml_text
from wbm_gen.scoring import validate_final_state

BRICKS = [Brick("a", "brick_4x2", "red", (0.0, 0.148, 0.0), (0, 0, 90)),
          Brick("b", "brick_2x2", "blue", (0.0, 0.148, 0.0191), (0.5, -0.25, 3.0))]


@pytest.mark.parametrize("fmt,suffix", [("yaml", ".yaml"), ("json", ".json")])
def test_round_trip_and_schema(tmp_path, fmt, suffix):
    fs = FinalState(task="tier1/task_001", blocks=BRICKS, timing={"planning_s": 1.5, "wall_s": 9.0},
                    perceived_initial=BRICKS[:1], robot_contact=False, system="test-rig")
    assert isinstance(fs.timing, Timing) and isinstance(fs.blocks, tuple)
    path = tmp_path / f"fs{suffix}"
    path.write_text(fs.dumps(fmt))
    back = load_final_state(path)
    assert back == fs
    assert validate_final_state(fs.to_dict()) == []


def test_from_bricks_minimal_document_validates():
    fs = FinalState.from_bricks("tier2/task_003", BRICKS, wall_s=3.0)
    d = fs.to_dict()
    assert d["timing"] == {"wall_s": 3.0} and "robot_contact" not in d
    assert validate_final_state(d) == []


def test_quat_is_converted_and_name_optional():
    text = ("task: t\nblocks:\n- type: brick_4x2\n  color: red\n  pos: [0, 0.148, 0]\n"
            f"  quat: [{math.cos(math.pi / 4)}, 0, 0, {math.sin(math.pi / 4)}]\n")
    fs = final_state_from_document(load_yaml_text(text, "hand.yaml"))
    assert fs.blocks[0].name == "brick_1"
    assert fs.blocks[0].rotation == pytest.approx((0, 0, 90))
    assert validate_final_state(load_yaml_text(text).data) == []


def test_quat_to_rpy_matches_composed_rotation():
    # roll 20 about x then pitch -15 about y then yaw 70 about z (R = Rz Ry Rx), as a product of quaternions
    def q(axis, deg):
        h = math.radians(deg) / 2
        v = [0.0, 0.0, 0.0]
        v["xyz".index(axis)] = math.sin(h)
        return [math.cos(h), *v]

    def mul(a, b):
        w1, x1, y1, z1 = a
        w2, x2, y2, z2 = b
        return [w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2]

    assert quat_to_rpy(mul(mul(q("z", 70), q("y", -15)), q("x", 20))) == pytest.approx((20, -15, 70))


# Per case: the document, the loader's error location and words, and the schema's verdict: the one
# location schema/final_state.schema.json reports, or None where JSON Schema cannot say it (a quaternion's
# norm is arithmetic; uniqueItems compares whole items, not one field of them), which is why the loader
# checks those two itself.
@pytest.mark.parametrize("text,path,words,schema_path", [
    ("task: t\nblocks:\n- {type: brick_4x2, color: red, pos: [0, 0], rotation: [0, 0, 0]}\n", "$.blocks[0].pos",
     "3 finite", "$.blocks[0].pos"),
    ("task: t\nblocks:\n- {type: brick_4x2, color: red, pos: [0, 0, 0]}\n", "$.blocks[0]", "exactly one of",
     "$.blocks[0]"),
    ("task: t\nblocks:\n- {type: brick_4x2, color: red, pos: [0, 0, 0], quat: [0, 0, 0, 0]}\n", "$.blocks[0].quat",
     "zero norm", None),
    ("task: t\nblocks: []\ntiming: {planning_s: -1}\n", "$.timing.planning_s", "non-negative",
     "$.timing.planning_s"),
    ("task: t\nblocks: []\nrobot_contact: maybe\n", "$.robot_contact", "true or false", "$.robot_contact"),
    ("task: t\n", "$", "missing 'blocks'", "$"),
    ("task: 3\nblocks: []\n", "$.task", "non-empty string", "$.task"),
    ("task: t\nblocks:\n- {name: x, type: brick_4x2, color: red, pos: [0, 0, 0], rotation: [0, 0, 0]}\n"
     "- {name: x, type: brick_4x2, color: red, pos: [0, 0, 0], rotation: [0, 0, 0]}\n", "$.blocks[1].name", "duplicate",
     None),
])
def test_malformed_documents_name_file_and_field(text, path, words, schema_path):
    with pytest.raises(FinalStateError) as info:
        final_state_from_document(load_yaml_text(text, "bad.yaml"))
    assert info.value.path == path and info.value.file == "bad.yaml"
    assert words in str(info.value) and "bad.yaml" in str(info.value)
    # the schema (other tools check with it) refuses the same document at the same place, or cannot
    schema = validate_final_state(load_yaml_text(text).data)
    if schema_path is None:
        assert schema == []
    else:
        assert [e.split(": ", 1)[0] for e in schema] == [schema_path], schema


def test_lenient_on_task_and_unknown_keys():
    text = "blocks:\n- {type: brick_2x2, color: red, pos: [0, 0.148, 0], rotation: [0, 0, 0], id: 7}\nnote: x\n"
    fs = final_state_from_document(load_yaml_text(text, "runs/tier1/task_009.yaml"))
    assert fs.task == "task_009" and len(fs.blocks) == 1
    assert validate_final_state(load_yaml_text(text).data) != []  # the canonical form has no extra keys


def test_unknown_type_is_a_located_error(profile, gt):
    from wbm_gen.scoring import score_task

    fs = FinalState(task="t", blocks=[Brick("a", "brick_6x2", "red", (0, 0.148, 0), (0, 0, 0))])
    with pytest.raises(FinalStateError, match=r"\$\.blocks\[0\]\.type: unknown type 'brick_6x2'"):
        score_task(gt("tier1/task_001"), fs, profile)


def test_blocks_must_be_bricks():
    with pytest.raises(UsageError):
        FinalState(task="t", blocks=[{"type": "brick_4x2"}])
    json.dumps(FinalState(task="t").to_dict())  # an empty final state is still a document
