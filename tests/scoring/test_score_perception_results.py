"""Perception accuracy from ``perceived_initial``, and the results document (schema, round trip)."""

from __future__ import annotations

from dataclasses import replace

import pytest

from wbm_gen.model import Brick
from wbm_gen.model.final_state import FinalState, results_from_dict
from wbm_gen.scoring import render, results_of, score_task, validate_results


def test_perception_errors_misses_and_false_positives(gt, profile, tolerances):
    task = gt("tier4/task_001")
    truth = list(task.initial_blocks)
    perceived = [replace(b, name=f"p{i}", pos=(b.pos[0] + 0.002, b.pos[1], b.pos[2]), rotation=(0, 0, 3.0))
                 for i, b in enumerate(truth[1:])]
    # one wrong-colour detection on top of a true brick, and one 5 cm off: neither counts as a match
    wrong = next(c for c in profile.colors if c != truth[0].color)
    perceived += [replace(truth[0], name="wrong", color=wrong),
                  replace(truth[1], name="far", pos=(truth[1].pos[0] + 0.05, truth[1].pos[1], truth[1].pos[2]))]
    fs = FinalState(task="t", blocks=task.blocks, perceived_initial=perceived)
    p = score_task(task, fs, profile, tolerances).perception
    assert (p.matched, p.missed, p.false_positives) == (len(truth) - 1, 1, 2)
    assert p.position_error_m == pytest.approx(0.002)
    assert p.yaw_error_deg == pytest.approx(3.0)
    assert p.recall == pytest.approx((len(truth) - 1) / len(truth))


def test_perception_absent_when_not_reported(gt, score):
    task = gt("tier1/task_001")
    assert score(task, task.blocks).perception is None


def test_results_document_validates_and_round_trips(gt, profile, tolerances):
    scores = []
    for k, key in enumerate(("tier1/task_001", "tier3/task_005", "tier4/task_010")):
        task = gt(key)
        blocks = list(task.blocks)
        if k == 1:
            blocks.append(Brick("stray", "brick_2x2", "red", (0.160, 0.308, 0.0), (0, 0, 0)))
        fs = FinalState(task=key, blocks=blocks, timing={"planning_s": 1.0 + k, "wall_s": 10.0},
                        perceived_initial=task.initial_blocks if k == 2 else None)
        scores.append(score_task(task, fs, profile, tolerances, task=key, tier=int(key[4])))
    res = results_of(scores, profile, tolerances)
    data = res.to_dict()
    assert validate_results(data) == []
    assert results_from_dict(data) == res
    assert [t.label for t in res.tiers] == ["Tier 1", "Tier 3", "Tier 4"]
    assert res.overall.metrics["planning_s"] == pytest.approx(2.0)
    assert res.overall.metrics["perception_recall"] == 1.0
    md = render(res, "markdown")
    assert "| Perception recall (%) | - | - | 100.0 | 100.0 |" in md
    broken = dict(data, tasks=[dict(data["tasks"][0], accuracy=1.5)])
    assert any("accuracy" in e for e in validate_results(broken))
