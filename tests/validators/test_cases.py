"""Data-driven cases: every file in tests/data/invalid raises its finding; tests/data/valid raises none."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from wbm_gen.validators import expand_paths, validate_file

DATA = Path(__file__).resolve().parents[1] / "data"
CASES = json.loads((DATA / "invalid_cases.json").read_text())


def test_every_invalid_file_has_a_case():
    files = {p.relative_to(DATA / "invalid").as_posix() for p in expand_paths([DATA / "invalid"])}
    assert files == set(CASES)


@pytest.mark.parametrize("name", sorted(CASES))
def test_invalid_case_raises_its_finding(name, profile):
    case = CASES[name]
    report = validate_file(DATA / "invalid" / name, profile)
    errors = report.errors
    assert errors, f"{name}: no error"
    assert {f.check for f in errors} == {case["check"]}, [f.message for f in errors]
    if case["bricks"]:
        named = {b for f in errors for b in f.bricks}
        assert named == set(case["bricks"]), [f.message for f in errors]
    if "message" in case:
        assert any(case["message"] in f.message for f in errors), [f.message for f in errors]
    for f in errors:
        assert f.location and f.location.startswith("$")


@pytest.mark.parametrize("path", sorted(expand_paths([DATA / "valid"])), ids=lambda p: p.name)
def test_valid_case_has_no_error(path, profile):
    report = validate_file(path, profile)
    assert report.valid, [f.message for f in report.errors]


def test_unknown_keys_are_warnings_with_lines(profile):
    report = validate_file(DATA / "valid" / "unknown_key.yaml", profile)
    warns = [f for f in report.findings if f.check == "schema"]
    assert {f.location for f in warns} == {"$.comment", "$.blocks[0].mass"}
    assert all(f.severity == "warning" and f.line for f in warns)
