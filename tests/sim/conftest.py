"""Fixtures of the simulation tests: released tasks by tier, a headless GL default."""

from __future__ import annotations

import os

import pytest

os.environ.setdefault("MUJOCO_GL", "egl")  # before anything imports mujoco


@pytest.fixture(scope="session")
def gt(dataset):
    """Path of a ground-truth task: gt(tier, name)."""
    return lambda tier, name: dataset / "ground_truth" / f"tier{tier}" / f"{name}.yaml"
