"""Fixtures of the environment tests: a headless GL default and the release's first tier-1 task."""

from __future__ import annotations

import os

import pytest

os.environ.setdefault("MUJOCO_GL", "egl")  # before anything imports mujoco


@pytest.fixture(scope="session")
def tier1(dataset):
    """tier1/task_001's ground truth: two green/yellow 4x2 bricks stacked at the plate centre."""
    return dataset / "ground_truth" / "tier1" / "task_001.yaml"
