"""Fixtures of the dataset tests: release tasks copied into a 'generated' set, episodes of the kinematic producer."""

from __future__ import annotations

import shutil

import pytest

#: Small pictures keep the video tests fast (a 2x2 brick is still ~3 px wide in the agentview picture).
SIZE = 48
CAMERAS = ("agentview", "eye_in_hand")
FPS = 20


@pytest.fixture(scope="session")
def tier1_set(dataset, tmp_path_factory):
    """Two release tier-1 tasks (both twins) copied into a folder laid out like a generated set."""
    root = tmp_path_factory.mktemp("gen") / "t1"
    for role in ("benchmark_tasks", "ground_truth"):
        (root / role / "tier1").mkdir(parents=True)
        for name in ("task_001", "task_002"):
            shutil.copy(dataset / role / "tier1" / f"{name}.yaml", root / role / "tier1" / f"{name}.yaml")
    return root


@pytest.fixture(scope="session")
def tier1_episodes(tier1_set):
    """One kinematic episode (two cameras) of each of the two tier-1 tasks."""
    from wbm_gen.demos.synthetic import synthetic_episode
    from wbm_gen.model.taskset import load_taskset

    return [synthetic_episode(ref, 1000 + k, CAMERAS, SIZE, FPS) for k, ref in enumerate(load_taskset(tier1_set))]


@pytest.fixture(scope="session")
def tier1_dataset(tier1_episodes, tmp_path_factory):
    """The two tier-1 episodes written by the writer."""
    from wbm_gen.demos.lerobot import write_dataset

    out = tmp_path_factory.mktemp("ds") / "demos"
    write_dataset(out, tier1_episodes, fps=FPS, cameras=CAMERAS, size=SIZE)
    return out
