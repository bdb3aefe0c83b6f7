"""Loading and dumping: byte-exact round trips of the release, and safe refusal of bad files."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from wbm_gen.model import LoadError, OutputExistsError, load_task, load_yaml_text, loads_task, write_atomic
from wbm_gen.model.io import MAX_FILE_BYTES, dump_yaml, load_yaml_file


def test_every_released_file_round_trips_byte_for_byte(released_files):
    for path in released_files:
        text = path.read_text()
        assert load_task(path).dumps() == text, path


def test_round_trip_keeps_both_sections(released_files):
    gt = [p for p in released_files if "ground_truth" in p.parts][0]
    task = load_task(gt)
    assert task.initial_blocks is not None and len(task.initial_blocks) == len(task.blocks)
    assert loads_task(task.dumps()).to_dict() == task.to_dict()


finite = st.floats(min_value=-10, max_value=10, allow_nan=False, allow_infinity=False)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(["brick_4x2", "brick_2x2"]), st.sampled_from(["red", "blue"]),
                          st.tuples(finite, finite, finite), st.sampled_from([0, 90, 180, 270])),
                min_size=1, max_size=8))
def test_dump_then_load_is_identity(items):
    from wbm_gen.model import Brick, make_task

    task = make_task(Brick(f"b{i}", t, c, p, (0, 0, y)) for i, (t, c, p, y) in enumerate(items))
    again = loads_task(task.dumps())
    assert again.to_dict() == task.to_dict()
    assert again.dumps() == task.dumps()


def test_lines_point_at_the_yaml_node():
    doc = load_yaml_text("blocks:\n- name: a\n  pos:\n  - 1.0\n  - 2.0\n")
    assert doc.line_of("$.blocks[0].pos") == 3
    assert doc.line_of("$.blocks[0].pos[1]") == 5
    assert doc.line_of("$.blocks[0].missing") == 2


@pytest.mark.parametrize("text, needle", [
    ("", "empty"),
    ("a: [1, 2\n", "not valid YAML"),
    ("a: 1\na: 2\n", "duplicate key"),
    ("a: &x [1]\nb: *x\n", "aliases"),
    ("base: &b {x: 1}\nc:\n  <<: *b\n", "merge keys"),
    ("--- 1\n--- 2\n", "not valid YAML"),
    ("? [1, 2]\n: 3\n", "plain scalars"),
])
def test_bad_yaml_is_a_load_error(text, needle):
    with pytest.raises(LoadError) as exc:
        load_yaml_text(text, "f.yaml")
    assert needle in str(exc.value)
    assert "f.yaml" in str(exc.value)


def test_huge_file_is_refused_unread(tmp_path):
    big = tmp_path / "big.yaml"
    with open(big, "wb") as fh:
        fh.truncate(50 * 1024 * 1024)  # 50 MB, sparse
    with pytest.raises(LoadError, match="over the .* MB limit"):
        load_yaml_file(big)
    assert MAX_FILE_BYTES < 50 * 1024 * 1024


def test_missing_and_folder_are_load_errors(tmp_path):
    with pytest.raises(LoadError, match="no such file"):
        load_yaml_file(tmp_path / "nope.yaml")
    with pytest.raises(LoadError, match="folder"):
        load_yaml_file(tmp_path)


def test_write_atomic_never_overwrites_without_force(tmp_path):
    p = tmp_path / "sub" / "out.yaml"
    write_atomic(p, "a: 1\n")
    with pytest.raises(OutputExistsError):
        write_atomic(p, "a: 2\n")
    assert p.read_text() == "a: 1\n"
    write_atomic(p, "a: 2\n", force=True)
    assert p.read_text() == "a: 2\n"
    assert [q.name for q in p.parent.iterdir()] == ["out.yaml"]  # no temp file left behind


def test_dump_style_matches_release():
    text = dump_yaml({"blocks": [{"name": "2x2_brick_1", "pos": [0.0, 0.148, 0.0191], "rotation": [0, 0, 90]}]})
    assert text == "blocks:\n- name: 2x2_brick_1\n  pos:\n  - 0.0\n  - 0.148\n  - 0.0191\n  rotation:\n  - 0\n  - 0\n  - 90\n"


def test_fast_and_pure_python_emitters_agree(released_files):
    import yaml

    for path in released_files[::50]:
        data = yaml.safe_load(path.read_text())
        assert dump_yaml(data) == yaml.dump(data, Dumper=yaml.SafeDumper, sort_keys=False, allow_unicode=True)
