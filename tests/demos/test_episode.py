"""The episode record: what makes one unwritable, and its journal form read back exactly."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from wbm_gen.demos.episode import ACTION_NAMES, Episode


FINAL = {"format": "wbm-final-state/1", "task": "tier2/task_004", "robot_contact": False,
         "blocks": [{"name": "2x2_brick_1", "type": "brick_2x2", "color": "red", "pos": [0.0, 0.1, 0.0],
                     "rotation": [0.0, 0.0, 90.0]}]}


def _episode(t: int, s: int, cams: dict[str, np.ndarray] | None = None, final: dict | None = None) -> Episode:
    rng = np.random.default_rng(t * 31 + s)
    return Episode("build it", rng.normal(size=(t, s)).astype(np.float32), tuple(f"s{i}" for i in range(s)),
                   rng.uniform(-1, 1, (t, 7)).astype(np.float32), cams or {}, task_key="tier2/task_004", tier=2,
                   task_sha256="ab" * 32, plan={"steps": [{"name": "2x2_brick_1"}]}, task_episode=3, seed=77,
                   final_state=final)


@settings(max_examples=25, deadline=None)
@given(st.integers(1, 30), st.integers(1, 9), st.booleans(), st.booleans())
def test_journal_bytes_round_trip_exactly(t, s, with_camera, with_final):
    cams = {"agentview": np.random.default_rng(t).integers(0, 256, (t, 8, 8, 3), dtype=np.uint8)} if with_camera else {}
    ep = _episode(t, s, cams, FINAL if with_final else None)
    back = Episode.from_bytes(ep.to_bytes())
    assert back.meta() == ep.meta()
    assert back.final_state == (FINAL if with_final else None)
    assert ("final_state" in back.meta()) is with_final  # a producer without one writes no key
    assert np.array_equal(back.state, ep.state) and back.state.dtype == np.float32
    assert np.array_equal(back.action, ep.action)
    assert set(back.images) == set(cams) and all(np.array_equal(back.images[c], cams[c]) for c in cams)


def test_problems_name_what_is_wrong():
    ep = _episode(5, 3)
    assert ep.problems() == []
    assert ep.problems(("agentview",)) == ["cameras [] but the dataset records ['agentview']"]
    bad = _episode(5, 3)
    bad.state = bad.state.astype(np.float64)
    bad.action = bad.action[:4]
    assert bad.problems() == ["state must be float32 (T, S) with T >= 1, got float64 (5, 3)",
                              f"action must be float32 (5, {len(ACTION_NAMES)}), got float32 (4, 7)"]
    cams = {"agentview": np.zeros((5, 16, 16, 3), np.uint8)}
    assert _episode(5, 3, cams).problems(("agentview",), 16) == []
    assert _episode(5, 3, cams).problems(("agentview",), 32) == \
        ["camera agentview: frames must be uint8 (5, 32, 32, 3), got uint8 (5, 16, 16, 3)"]


def test_a_failure_has_no_frames():
    f = Episode.failure("dropped", task_key="tier1/task_001", tier=1)
    assert (f.success, f.length, f.detail, f.task_key) == (False, 0, "dropped", "tier1/task_001")
    with pytest.raises(ValueError):
        Episode.from_bytes(b"not an npz")
