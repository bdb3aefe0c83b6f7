"""Where independent jobs run: this machine's worker processes, or a Ray cluster (``--backend local|ray``).

One switch for every per-task command that fans out (``run``, ``demos``, later ``eval``). A job is a
picklable argument of a picklable top-level function; the result of a job does not depend on where it ran
(each job carries its own seed), so a command's output is the same for every backend and worker count.

- ``local`` (the default): ``workers`` processes of this machine (``spawn``, so a worker holds no state of the
  parent: a MuJoCo context or an EGL display is never shared), or this process for one worker or one job.
- ``ray``: one Ray task per job on the cluster at ``ray_address`` (an existing ``ray start`` head, or None:
  a local cluster of ``workers`` CPUs started here and stopped again at the end). Ray is an optional extra
  (``pip install -e '.[ray]'``), imported only here and only for this backend.
"""

from __future__ import annotations

from typing import Any, Callable, Iterator, Sequence, TypeVar

from .model.errors import UsageError

BACKENDS = ("local", "ray")
R = TypeVar("R")


def check_backend(backend: str, workers: int, ray_address: str | None = None) -> None:
    """Refuse a backend choice that cannot run.

    Raises:
        UsageError: an unknown backend, ``workers`` < 1, a Ray address without the ray backend, or the ray
            backend when Ray is not installed.
    """
    if backend not in BACKENDS:
        raise UsageError(f"backend must be one of {', '.join(BACKENDS)}, not {backend!r}")
    if not isinstance(workers, int) or workers < 1:
        raise UsageError(f"workers must be at least 1, got {workers!r}")
    if ray_address is not None and backend != "ray":
        raise UsageError("--ray-address names a Ray cluster: add --backend ray")
    if backend == "ray":
        _ray()


def _ray():
    try:
        import ray
    except ImportError:
        raise UsageError("the ray backend needs Ray, which is not installed",
                         hint="pip install -e '.[ray]' (or pip install 'ray==2.60.0'), or use --backend local") \
            from None
    return ray


def _call(fn: Callable[[Any], R], job: Any) -> R:
    return fn(job)


def _ignore_sigint() -> None:
    """Worker start: Ctrl-C is the parent's to handle (it terminates the workers); a worker that took it
    mid-task could die holding the pool's queue lock and leave the parent waiting for ever."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _indexed(item: tuple[Callable[[Any], R], int, Any]) -> tuple[int, R]:
    fn, k, job = item
    return k, fn(job)


def completed_jobs(fn: Callable[[Any], R], jobs: Sequence[Any], *, backend: str = "local", workers: int = 1,
                   ray_address: str | None = None, order: Sequence[int] | None = None) -> Iterator[tuple[int, R]]:
    """``(k, fn(jobs[k]))`` for every job, as each finishes (for progress and journals).

    Args:
        fn: A picklable top-level function of one job.
        jobs: The jobs (picklable).
        backend: ``local`` or ``ray`` (see the module).
        workers: Local processes, or the CPUs of a Ray cluster started here.
        ray_address: An existing Ray cluster (``ray://host:10001`` or ``host:6379``); None starts a local one.
        order: The order to submit jobs in (e.g. the longest first), default the job order.

    Closing the iterator early (Ctrl-C, an error in a job) stops the work still running.

    Raises:
        UsageError: see :func:`check_backend`.
        Exception: whatever ``fn`` raised for a job, as soon as that job comes back (the rest is stopped).
    """
    check_backend(backend, workers, ray_address)
    order = list(range(len(jobs))) if order is None else list(order)
    if backend == "ray":
        yield from _ray_jobs(fn, jobs, order, workers, ray_address)
        return
    if workers <= 1 or len(jobs) <= 1:
        for k in order:
            yield k, fn(jobs[k])
        return
    import multiprocessing as mp

    with mp.get_context("spawn").Pool(min(workers, len(jobs)), initializer=_ignore_sigint) as pool:
        yield from pool.imap_unordered(_indexed, [(fn, k, jobs[k]) for k in order])


def map_jobs(fn: Callable[[Any], R], jobs: Sequence[Any], *, backend: str = "local", workers: int = 1,
             ray_address: str | None = None, order: Sequence[int] | None = None) -> Iterator[R]:
    """``fn(job)`` for every job, yielded in job order (whatever order they finish in); arguments as for
    :func:`completed_jobs`."""
    pending: dict[int, R] = {}
    nxt = 0
    for k, res in completed_jobs(fn, jobs, backend=backend, workers=workers, ray_address=ray_address, order=order):
        pending[k] = res
        while nxt in pending:
            yield pending.pop(nxt)
            nxt += 1


def _ray_jobs(fn, jobs, order, workers, ray_address) -> Iterator[tuple[int, Any]]:
    ray = _ray()
    started = not ray.is_initialized()
    if started:
        if ray_address is None:
            ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
        else:
            ray.init(address=ray_address, log_to_driver=False)
    remote = ray.remote(num_cpus=1, max_retries=0)(_call)
    pending: dict[Any, int] = {}
    try:
        # at most a few rounds of jobs in flight: a cluster of 2 CPUs need not hold 10,000 arguments at once
        window = max(4, 2 * workers if ray_address is None else 64)
        queue = iter(order)
        for k in queue:
            pending[remote.remote(fn, jobs[k])] = k
            if len(pending) >= window:
                break
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            k = pending.pop(done[0])
            try:
                res = ray.get(done[0])
            except ray.exceptions.RayTaskError as exc:  # the job's own exception, not Ray's wrapper of it
                cause = getattr(exc, "cause", None)
                if isinstance(cause, BaseException):
                    raise cause from None
                raise
            nxt = next(queue, None)
            if nxt is not None:
                pending[remote.remote(fn, jobs[nxt])] = nxt
            yield k, res
    finally:
        for ref in pending:
            try:
                ray.cancel(ref, force=True)
            except Exception:  # noqa: BLE001  (a task that finished meanwhile cannot be cancelled: fine)
                pass
        if started:
            ray.shutdown()


__all__ = ["BACKENDS", "check_backend", "completed_jobs", "map_jobs"]
