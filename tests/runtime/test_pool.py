"""wbm_gen.runtime.pool: every job once, results in job order whatever order they finish in, refusals as usage errors."""

from __future__ import annotations

import sys
import time

import pytest

from wbm_gen.runtime.pool import check_backend, completed_jobs, map_jobs
from wbm_gen.model.errors import UsageError


def _slow_square(x: int) -> int:
    # the early jobs sleep longest, so with two workers they finish after later ones
    time.sleep(0.05 * (5 - x) if x < 5 else 0)
    return x * x


def test_map_jobs_keeps_job_order_with_two_workers():
    jobs = list(range(8))
    assert list(map_jobs(_slow_square, jobs, workers=2)) == [x * x for x in jobs]


def test_completed_jobs_yields_each_job_once_in_the_order_asked():
    jobs = list(range(6))
    got = list(completed_jobs(_slow_square, jobs, workers=1, order=[5, 4, 3, 2, 1, 0]))
    assert got == [(k, k * k) for k in (5, 4, 3, 2, 1, 0)]  # one worker: exactly the submission order
    two = list(completed_jobs(_slow_square, jobs, workers=2))
    assert sorted(two) == [(k, k * k) for k in jobs]


def _boom(x: int) -> int:
    raise UsageError(f"job {x} refused")


def test_a_job_error_reaches_the_caller_as_itself():
    with pytest.raises(UsageError, match="job [01] refused"):  # the first to come back
        list(map_jobs(_boom, [0, 1], workers=2))


def test_refusals(monkeypatch):
    with pytest.raises(UsageError, match="backend must be one of local, ray"):
        check_backend("dask", 1)
    with pytest.raises(UsageError, match="workers must be at least 1"):
        check_backend("local", 0)
    with pytest.raises(UsageError, match="add --backend ray"):
        check_backend("local", 1, "10.0.0.1:6379")
    monkeypatch.setitem(sys.modules, "ray", None)  # what Python does for a package that is not installed
    with pytest.raises(UsageError, match=r"pip install -e '\.\[ray\]'"):
        list(map_jobs(_slow_square, [1], backend="ray"))


def test_run_and_eval_take_the_same_backend_switch_and_give_the_same_records(dataset, tmp_path, capsys):
    """``wbm-gen run`` and ``wbm-gen eval`` on a local Ray cluster: the same final states as local processes."""
    import yaml

    from wbm_gen.cli.main import main

    task = str(dataset / "ground_truth" / "tier1" / "task_001.yaml")
    finals = {}
    for backend in ("local", "ray"):
        for cmd in (["run", task, "--robot", "hand"], ["eval", task, "--policy", "random", "--max-steps", "20"]):
            out = tmp_path / f"{cmd[0]}-{backend}"
            assert main([*cmd, "--backend", backend, "--workers", "1", "-o", str(out), "-q", "--format", "json"]) == 0
            capsys.readouterr()
            final = yaml.safe_load((out / "tier1" / "task_001.final.yaml").read_text())
            final.pop("timing", None)  # wall time differs
            finals[cmd[0], backend] = final
    assert finals["run", "local"] == finals["run", "ray"]
    assert finals["eval", "local"] == finals["eval", "ray"]
