"""CI: one task per tier end to end through the runner (the cheapest certified task of each tier)."""

from __future__ import annotations

import pytest

from wbm_gen.sim import run_task

#: The cheapest certified ground-truth task of each tier (fewest bricks).
SMALL = {2: "task_004", 3: "task_004", 4: "task_002"}


@pytest.mark.parametrize("tier", [2, 3, 4])
def test_one_task_per_tier_succeeds(tier, gt, profile):
    # tier 1 runs in test_executor.py
    rec = run_task(gt(tier, SMALL[tier]), profile=profile)
    assert rec.status == "ran"
    failed = [(s.step, s.name, s.status, s.detail) for s in rec.steps if s.status != "placed"]
    assert failed == []
    assert rec.score["success"] is True, rec.score["failures"]
    assert rec.physics_warnings == {}  # no divergence, no contact-buffer overflow
    # transit rose clear of the structure: no hand contact outside a press, no brick flung or off the table
    assert rec.events == []
    assert all(s.moved == {} and s.disturbed == [] and s.truth["within_tolerance"] for s in rec.steps)
