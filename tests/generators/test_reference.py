"""The committed reference set (tasks/reference) is exactly what the generators write today."""

from __future__ import annotations

import hashlib
from pathlib import Path

import networkx as nx
import raw_tasks

from wbm_gen.generators import generate
from wbm_gen.model import load_yaml_file
from wbm_gen.validators import validate

REF = Path(__file__).resolve().parents[2] / "tasks" / "reference"


def _files(root: Path) -> dict[str, bytes]:
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_reference_set_regenerates_byte_for_byte(tmp_path):
    """A determinism and drift check, not a correctness check.

    It proves that the generators, the solver and the profiles still write exactly the
    committed files for seed 2026 (so a change that alters any task shows up here), and
    that the uncommitted benchmark_tasks views match the manifest's sha256s. It does not
    prove the tasks are right: the committed files were written by the same code, so a bug
    present when they were made is in both. test_reference_set_holds_by_hand_counts below
    and tests/generators/test_fidelity.py check the content independently.
    """
    for tier in (1, 2, 3, 4):
        generate(tier, 100, 2026, tmp_path, workers=2)
    fresh = _files(tmp_path)
    committed = _files(REF)
    assert set(committed) == {k for k in fresh if not k.startswith("benchmark_tasks/")}
    changed = [k for k in committed if committed[k] != fresh[k]]
    assert changed == [], f"{len(changed)} files differ, e.g. {changed[:3]}; see tasks/README.md"
    # the benchmark_tasks views are not committed (tasks/README.md), but the manifest pins them
    runs = load_yaml_file(REF / "manifest.yaml").data["runs"]
    for run in runs.values():
        for e in run["tasks"]:
            assert hashlib.sha256(fresh[e["benchmark_task"]]).hexdigest() == e["sha256"]["benchmark_task"]


def test_reference_set_is_valid():
    report = validate([REF])
    assert len(report.files) == 400 and report.valid


def test_reference_set_holds_by_hand_counts():
    """Each committed task, from its raw YAML (tests/raw_tasks.py, no wbm_gen code): one structure
    through shared stud cells (networkx), no two bricks of a layer on one cell, every upper brick
    on >= 50 % of its studs, inside the 24x24 plate, and the tier's size and shape."""
    for tier, (lo, hi) in raw_tasks.TIER_BRICKS.items():
        files = sorted((REF / "ground_truth" / f"tier{tier}").glob("task_*.yaml"))
        assert len(files) == 100
        for f in files:
            data = raw_tasks.read(f)
            blocks = data["blocks"]
            assert lo <= len(blocks) <= hi, f
            assert sorted(b["name"] for b in data["initial_blocks"]) == sorted(b["name"] for b in blocks), f
            assert nx.is_connected(raw_tasks.stud_graph(blocks)), f
            assert raw_tasks.shared_cells(blocks) == [], f
            sup = [s for s in raw_tasks.support(blocks) if s is not None]
            assert all(s[1] >= 0.5 and s[2] >= 1 for s in sup), f
            # plate centre (0, 0.148), 24 studs: x cells -12..11, y cells (0.148 - 0.192 - 0.004) / 0.016 = -3 .. 20
            cells = set().union(*(raw_tasks.cells(b) for b in blocks))
            assert all(-12 <= i <= 11 and -3 <= j <= 20 for i, j in cells), f
            if tier == 1:  # a centred two-brick stack of one type and yaw
                assert len({b["type"] for b in blocks}) == 1 and len({b["rotation"][2] for b in blocks}) == 1, f
                assert all(b["pos"][:2] == [0.0, 0.148] for b in blocks), f
            if tier == 2:  # one brick per layer
                assert len({raw_tasks.layer(b) for b in blocks}) == len(blocks), f
            if tier == 4:  # at least one overhang
                assert any(s[1] < 1 for s in sup), f
