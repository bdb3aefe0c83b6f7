"""wbm_gen.runtime.pool: every job once, in job order however they finish; workers ended, refusals as usage errors."""

from __future__ import annotations

import os
import signal
import sys
import time

import pytest

from wbm_gen.model.errors import UsageError, WbmError
from wbm_gen.runtime.pool import check_backend, completed_jobs, map_jobs


def _slow_square(x: int) -> int:
    # the early jobs sleep longest, so with two workers they finish after later ones
    time.sleep(0.05 * (5 - x) if x < 5 else 0)
    return x * x


@pytest.mark.parametrize("start_method", ["spawn", "fork"])
@pytest.mark.parametrize("workers", [1, 2, 3])
def test_map_jobs_keeps_job_order_for_any_worker_count(workers, start_method):
    jobs = list(range(8))
    assert list(map_jobs(_slow_square, jobs, workers=workers, start_method=start_method)) == \
        [0, 1, 4, 9, 16, 25, 36, 49]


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


def _dies(x: int) -> int:
    if x == 1:
        os.kill(os.getpid(), signal.SIGKILL)  # what the OOM killer (or a segfault in native code) does
    time.sleep(0.2)
    return x


def test_a_worker_that_dies_is_one_error_not_a_hang():
    t0 = time.monotonic()
    with pytest.raises(WbmError, match="a worker process died while running a job"):
        list(map_jobs(_dies, [0, 1, 2, 3], workers=2, start_method="fork"))
    assert time.monotonic() - t0 < 30


def _pid_or_sleep(x: int) -> int:
    if x:
        time.sleep(60)
    return os.getpid()


def test_stopping_early_ends_the_workers_without_waiting_for_their_jobs():
    t0 = time.monotonic()
    jobs = completed_jobs(_pid_or_sleep, [0, 1, 1, 1], workers=2, start_method="fork")
    _, pid = next(jobs)  # the quick job; the other worker is 60 s into a slow one
    jobs.close()  # what Ctrl-C or an error in the caller does
    assert time.monotonic() - t0 < 30
    with pytest.raises(ProcessLookupError):
        os.kill(pid, 0)


def _sigint_handler(_: int) -> str:
    time.sleep(0.1)  # both jobs in flight at once: each worker answers for itself
    return repr(signal.getsignal(signal.SIGINT))


@pytest.mark.parametrize("start_method", ["spawn", "fork"])
def test_workers_leave_ctrl_c_to_the_parent(start_method):
    got = list(map_jobs(_sigint_handler, [0, 1], workers=2, start_method=start_method))
    assert got == [repr(signal.SIG_IGN)] * 2
    assert signal.getsignal(signal.SIGINT) is not signal.SIG_IGN  # the parent's own handler is untouched


def test_refusals(monkeypatch):
    with pytest.raises(UsageError, match="backend must be one of local, ray"):
        check_backend("dask", 1)
    with pytest.raises(UsageError, match="workers must be at least 1"):
        check_backend("local", 0)
    with pytest.raises(UsageError, match="add --backend ray"):
        check_backend("local", 1, "10.0.0.1:6379")
    with pytest.raises(UsageError, match="start method must be one of spawn, fork"):
        list(map_jobs(_slow_square, [1], start_method="forkserver"))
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


def test_generate_and_solve_take_the_backend_switch_and_write_the_same_files(dataset, tmp_path):
    if os.environ.get("CI"):
        import ray  # CI installs the extra (.ci/run): its absence there is a failure, not a skip
    else:
        ray = pytest.importorskip("ray")
    from wbm_gen.generators import generate
    from wbm_gen.planner.batch import solve_files

    tasks = [dataset / "benchmark_tasks" / "tier2" / f"task_00{i}.yaml" for i in (1, 2, 3)]
    local = generate(1, 3, 4, tmp_path / "local", workers=2)
    plans = solve_files(tasks, tmp_path / "plans-local", workers=2)
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        far = generate(1, 3, 4, tmp_path / "ray", workers=2, backend="ray")
        far_plans = solve_files(tasks, tmp_path / "plans-ray", workers=2, backend="ray")
    finally:
        ray.shutdown()
    files = sorted(p.relative_to(tmp_path / "local") for p in (tmp_path / "local").rglob("*.yaml"))
    assert len(files) == 3 * 3 + 1  # three files a task, and the manifest
    for rel in files:
        assert (tmp_path / "ray" / rel).read_bytes() == (tmp_path / "local" / rel).read_bytes(), rel
    assert [t.index for t in far.tasks] == [t.index for t in local.tasks] == [1, 2, 3]
    assert [o.plan.steps for o in far_plans.outcomes] == [o.plan.steps for o in plans.outcomes]
    assert all(o.plan.certified for o in plans.outcomes)
