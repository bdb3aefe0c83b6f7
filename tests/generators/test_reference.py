"""The committed reference set (tasks/reference) is exactly what the generators write today."""

from __future__ import annotations

import hashlib
from pathlib import Path

from wbm_gen.generators import generate
from wbm_gen.model import load_yaml_file
from wbm_gen.validators import validate

REF = Path(__file__).resolve().parents[2] / "tasks" / "reference"


def _files(root: Path) -> dict[str, bytes]:
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_reference_set_regenerates_byte_for_byte(tmp_path):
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
