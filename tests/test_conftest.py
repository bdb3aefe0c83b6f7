"""tests/conftest.py: a missing released set is said once, loudly, and fails instead of skipping in CI."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

CONFTEST = Path(__file__).resolve().parent / "conftest.py"

# two tests that need the released set (one directly, one through released_files) and one that does not
TESTS = '''
def test_needs_the_set(dataset):
    assert (dataset / "benchmark_tasks").is_dir()

def test_needs_it_indirectly(released_files):
    assert released_files

def test_needs_nothing():
    assert 1 + 1 == 2
'''


def _run(tmp_path: Path, dataset: str, ci: bool) -> subprocess.CompletedProcess:
    shutil.copy(CONFTEST, tmp_path / "conftest.py")
    (tmp_path / "test_sample.py").write_text(TESTS, encoding="utf-8")
    env = {k: v for k, v in os.environ.items() if k != "CI"}
    env["WBM_DATASET"] = dataset
    if ci:
        env["CI"] = "true"
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(tmp_path)],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)


def test_missing_set_is_announced_once_with_the_number_of_tests_that_skip(tmp_path):
    missing = tmp_path / "no-such-set"
    r = _run(tmp_path, str(missing), ci=False)
    line = f"released set NOT FOUND at {missing}: 2 tests will skip; set WBM_DATASET"
    assert r.stdout.count("NOT FOUND") == 1 and line in r.stdout, r.stdout
    assert r.returncode == 0 and "1 passed, 2 skipped" in r.stdout, r.stdout


def test_missing_set_fails_in_ci(tmp_path):
    missing = tmp_path / "no-such-set"
    r = _run(tmp_path, str(missing), ci=True)
    assert f"released set NOT FOUND at {missing}: 2 tests will FAIL (CI=true)" in r.stdout, r.stdout
    assert r.returncode == 1 and "skipped" not in r.stdout, r.stdout
    assert "1 passed, 2 errors" in r.stdout and "released set not found" in r.stdout, r.stdout


def test_present_set_says_nothing(tmp_path, dataset):
    r = _run(tmp_path, str(dataset), ci=True)
    assert "NOT FOUND" not in r.stdout and r.returncode == 0 and "3 passed" in r.stdout, r.stdout


@pytest.mark.parametrize("ci", [False, True])
def test_a_folder_without_benchmark_tasks_counts_as_missing(tmp_path, ci):
    (tmp_path / "empty-set").mkdir()
    r = _run(tmp_path, str(tmp_path / "empty-set"), ci=ci)
    assert "NOT FOUND" in r.stdout and r.returncode == (1 if ci else 0), r.stdout
