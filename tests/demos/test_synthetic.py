"""The kinematic producer: its actions are the controller commands that move the hand along its states."""

from __future__ import annotations

import numpy as np

from wbm_gen.demos.synthetic import MAX_STEP, OPEN, synthetic_episode
from wbm_gen.model import load_task
from wbm_gen.model.taskset import load_taskset


def test_actions_move_the_hand_along_the_states_and_seeds_matter(dataset):
    ref = load_taskset(dataset / "ground_truth" / "tier3" / "task_002.yaml")[0]
    ep = synthetic_episode(ref, 5, ("agentview",), 32, 20)
    assert ep.success and ep.problems(("agentview",), 32) == []
    pos, act = ep.state[:, :3].astype(np.float64), ep.action.astype(np.float64)
    # OSC_POSE semantics: the translation command times its 5 cm scale is the next frame's displacement
    assert np.allclose(act[:-1, :3] * MAX_STEP, np.diff(pos, axis=0), atol=1e-6)
    assert np.abs(act[:, :6]).max() <= 1.0
    closed = ep.state[:, 4] < OPEN
    assert np.array_equal(act[:-1, 6] > 0, closed[1:])  # grip +1 exactly when the next frame is closed
    # every brick of the plan is grasped once: one closing per step
    assert int(np.sum(np.diff(closed.astype(int)) == 1)) == len(load_task(ref.path).blocks)
    again = synthetic_episode(ref, 5, ("agentview",), 32, 20)
    other = synthetic_episode(ref, 6, ("agentview",), 32, 20)
    assert np.array_equal(again.state, ep.state) and np.array_equal(again.images["agentview"], ep.images["agentview"])
    assert not np.array_equal(other.state, ep.state)
    frames = ep.images["agentview"]
    assert len(np.unique(frames.reshape(-1, 3), axis=0)) > 10  # a picture, not a blank


def test_an_infeasible_task_is_a_failed_episode_with_its_plan(dataset):
    ref = load_taskset(dataset / "ground_truth" / "tier4" / "task_001.yaml")[0]  # certified infeasible (README)
    ep = synthetic_episode(ref, 0, (), 32, 20)
    assert not ep.success and ep.plan["status"] == "infeasible" and ep.length == 0
