"""The released set under the validators: what is true of its 800 files."""

from __future__ import annotations

import pytest

from wbm_gen.validators import validate

#: Layers that no parallel gripper with fingers thicker than the 0.2 mm body gap can
#: build: four 2x2 bricks packed into a closed 4x4-stud square on one layer.
BOXED_IN = {"tier3/task_079.yaml": {"4x2_brick_4", "2x2_brick_5", "4x2_brick_6", "2x2_brick_7"},
            "tier4/task_051.yaml": {"2x2_brick_7", "2x2_brick_9", "2x2_brick_10", "2x2_brick_11"}}


@pytest.fixture(scope="module")
def release_report(dataset, profile):
    return validate([dataset], profile)


def test_release_has_no_error_but_gripper_access(release_report):
    assert len(release_report.files) == 800
    others = [(fr.path, f.message) for fr in release_report.files for f in fr.errors if f.check != "gripper_access"]
    assert others == []
    assert not any(f.severity == "warning" for fr in release_report.files for f in fr.findings)


def test_gripper_access_conflicts_are_the_known_boxed_in_layers(release_report):
    found: dict[str, set[str]] = {}
    for fr in release_report.files:
        for f in fr.errors:
            key = "/".join(fr.path.split("/")[-2:])
            found.setdefault(key, set()).update(f.bricks)
            assert "/benchmark_tasks/" in fr.path or "/ground_truth/" in fr.path
    assert found == BOXED_IN
    assert sum(not fr.valid for fr in release_report.files) == 4  # both twins of two tasks


def test_paper_tier_profile_flags_exactly_the_two_brick_tier2_tasks(dataset, profile):
    report = validate([dataset / "benchmark_tasks"], profile, tier_profile="paper")
    flagged = {fr.path for fr in report.files for f in fr.errors if f.check == "tier"}
    assert len(flagged) == 20
    assert all("/tier2/" in p for p in flagged)
    two = {str(p) for p in (dataset / "benchmark_tasks/tier2").glob("*.yaml") if p.read_text().count("- name:") == 2}
    assert flagged == two
