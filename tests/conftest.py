"""Shared fixtures: the released set, reached through WBM_DATASET only."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DATA = Path(__file__).resolve().parent / "data"


def dataset_root() -> Path | None:
    """The released WorkBenchMark set: $WBM_DATASET, else ../shared/workbenchmark-dataset if it exists."""
    from wbm_gen.model.dataset import default_dataset

    root = default_dataset()
    return root if os.environ.get("WBM_DATASET") or root.exists() else None


def _dataset_missing() -> Path | None:
    """The path looked at when the released set is not there, else None."""
    from wbm_gen.model.dataset import default_dataset

    root = dataset_root()
    if root is not None and (root / "benchmark_tasks").is_dir():
        return None
    return root or default_dataset()


def pytest_report_header(config) -> list[str]:
    """Where the released set comes from (shown without -q; a missing set is reported after collection)."""
    missing = _dataset_missing()
    return [] if missing else [f"released set: {dataset_root()}"]


def pytest_report_collectionfinish(config, start_path, items) -> list[str]:
    """A missing released set, once and loudly, with how many collected tests need it (shown even with -q)."""
    missing = _dataset_missing()
    if missing is None:
        return []
    n = sum(1 for item in items if "dataset" in getattr(item, "fixturenames", ()))
    fate = "will FAIL (CI=true)" if os.environ.get("CI") else "will skip"
    return [f"!!! released set NOT FOUND at {missing}: {n} tests {fate}; set WBM_DATASET"]


@pytest.fixture(scope="session")
def dataset() -> Path:
    """Path of the released set. In CI (CI=true) its absence is a failure, never a skip."""
    root = dataset_root()
    if root is None or not (root / "benchmark_tasks").is_dir():
        if os.environ.get("CI"):
            pytest.fail(f"released set not found (WBM_DATASET={os.environ.get('WBM_DATASET')!r})")
        pytest.skip("released set not available; set WBM_DATASET")
    return root


@pytest.fixture(scope="session")
def released_files(dataset: Path) -> list[Path]:
    files = sorted(dataset.glob("*/tier*/task_*.yaml"))
    assert len(files) == 800
    return files


@pytest.fixture(scope="session")
def profile():
    from wbm_gen.model import load_profile

    return load_profile()
