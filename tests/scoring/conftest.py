"""Fixtures for the scoring tests: released ground truths and a scorer with the shipped tolerances."""

from __future__ import annotations

import pytest

from wbm_gen.model import load_task
from wbm_gen.model.final_state import FinalState
from wbm_gen.scoring import load_tolerances, score_task


@pytest.fixture(scope="session")
def tolerances():
    return load_tolerances()


@pytest.fixture(scope="session")
def gt(dataset):
    """gt("tier1/task_001") -> the released ground-truth Task."""
    cache = {}

    def load(key: str):
        if key not in cache:
            cache[key] = load_task(dataset / "ground_truth" / f"{key}.yaml")
        return cache[key]

    return load


@pytest.fixture(scope="session")
def score(profile, tolerances):
    """score(task, bricks, **final_state_kwargs) -> TaskScore."""

    def run(task, bricks, **kw):
        return score_task(task, FinalState(task="t", blocks=list(bricks), **kw), profile, tolerances)

    return run
