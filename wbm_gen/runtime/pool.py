"""The worker pool every fanning-out command uses (generate, solve, run, eval, demos): local processes or Ray."""

from __future__ import annotations

import itertools
from contextlib import closing
from typing import Any, Callable, Hashable, Iterator, Sequence, TypeVar

from ..model.errors import UsageError, WbmError
from .signals import ignore_sigint, sigint_deferred

BACKENDS = ("local", "ray")
#: How local workers start: ``spawn`` (a fresh interpreter) or ``fork`` (a copy of the parent, where the
#: platform has it; else ``spawn``).
START_METHODS = ("spawn", "fork")
R = TypeVar("R")


def check_backend(backend: str, workers: int, ray_address: str | None = None) -> None:
    """Refuse a backend choice that cannot run.

    Args:
        backend: ``local`` or ``ray``.
        workers: Local processes, or the CPUs of a Ray cluster started here (>= 1).
        ray_address: An existing Ray cluster, or None.

    Raises:
        UsageError: an unknown backend, ``workers`` < 1, a Ray address without the ray backend, or the ray
            backend when Ray is not installed.
    """
    if backend not in BACKENDS:
        raise UsageError(f"backend must be one of {', '.join(BACKENDS)}, not {backend!r}")
    if not isinstance(workers, int) or isinstance(workers, bool) or workers < 1:
        raise UsageError(f"workers must be at least 1, got {workers!r}")
    if ray_address is not None and backend != "ray":
        raise UsageError("--ray-address names a Ray cluster: add --backend ray")
    if backend == "ray":
        _ray()


def completed_jobs(fn: Callable[[Any], R], jobs: Sequence[Any], *, backend: str = "local", workers: int = 1,
                   ray_address: str | None = None, order: Sequence[int] | None = None,
                   start_method: str = "spawn") -> Iterator[tuple[int, R]]:
    """``(k, fn(jobs[k]))`` for every job, as each finishes (for progress bars and journals).

    A job is a picklable argument of a picklable top-level function and carries its own seed, so what a
    command makes of the results does not depend on the backend or the worker count.

    - ``local``: ``workers`` processes of this machine, or this process for one worker or one job. Workers
      are ``spawn``-ed (they hold no state of the parent: a MuJoCo context or an EGL display is never
      shared) unless ``start_method`` is ``fork`` (quick to start; for pure-Python work: generate, solve).
    - ``ray``: one Ray task per job on the cluster at ``ray_address`` (an existing ``ray start`` head), or on
      a local cluster of ``workers`` CPUs started here and stopped again at the end. Ray is an optional extra
      (``pip install -e '.[ray]'``), imported only for this backend.

    Ctrl-C: workers ignore it (:func:`.signals.ignore_sigint`); the parent takes it, ends the work still
    running (local workers are terminated, not waited for) and lets ``KeyboardInterrupt`` go on to the
    command line, which exits 130. Closing the iterator early (an error in a job, a caller that stops
    reading) ends the work the same way.

    Args:
        fn: A picklable top-level function of one job.
        jobs: The jobs (picklable).
        backend: ``local`` or ``ray``.
        workers: Local processes, or the CPUs of a Ray cluster started here.
        ray_address: An existing Ray cluster (``ray://host:10001`` or ``host:6379``); None starts a local one.
        order: The order to submit jobs in (e.g. the longest first), default the job order.
        start_method: ``spawn`` or ``fork``, for local workers (see :data:`START_METHODS`).

    Yields:
        ``(k, result)`` pairs; with one local worker (or one job), in ``order``.

    Raises:
        UsageError: see :func:`check_backend`; an unknown ``start_method``.
        WbmError: a local worker process died (killed, out of memory, a crash in native code).
        Exception: whatever ``fn`` raised for a job, as soon as that job comes back (the rest is stopped).
    """
    check_backend(backend, workers, ray_address)
    if start_method not in START_METHODS:
        raise UsageError(f"start method must be one of {', '.join(START_METHODS)}, not {start_method!r}")
    order = list(range(len(jobs))) if order is None else list(order)
    if backend == "ray":
        yield from _ray_jobs(fn, jobs, order, workers, ray_address)
    elif workers <= 1 or len(jobs) <= 1:
        for k in order:
            yield k, fn(jobs[k])
    else:
        yield from _local_jobs(fn, jobs, order, min(workers, len(jobs)), start_method)


def map_jobs(fn: Callable[[Any], R], jobs: Sequence[Any], **how: Any) -> Iterator[R]:
    """``fn(job)`` for every job, yielded in job order whatever order they finish in.

    Args:
        fn: A picklable top-level function of one job.
        jobs: The jobs (picklable).
        **how: ``backend``, ``workers``, ``ray_address``, ``order``, ``start_method`` of :func:`completed_jobs`.

    Raises:
        See :func:`completed_jobs`.
    """
    pending: dict[int, R] = {}
    nxt = 0
    with closing(completed_jobs(fn, jobs, **how)) as done:
        for k, res in done:
            pending[k] = res
            while nxt in pending:
                yield pending.pop(nxt)
                nxt += 1


def _windowed(submit: Callable[[int], Hashable], wait_one: Callable[[dict], Hashable], get: Callable[[Any], Any],
              order: Sequence[int], window: int, pending: dict) -> Iterator[tuple[int, Any]]:
    """Keep at most ``window`` jobs in flight (``pending``: handle -> job index, the caller's to cancel), and
    yield ``(k, result)`` as each comes back."""
    queue = iter(order)
    for k in itertools.islice(queue, window):
        pending[submit(k)] = k
    while pending:
        handle = wait_one(pending)
        k = pending.pop(handle)
        res = get(handle)
        nxt = next(queue, None)
        if nxt is not None:
            pending[submit(nxt)] = nxt
        yield k, res


def _local_jobs(fn: Callable[[Any], R], jobs: Sequence[Any], order: list[int], workers: int,
                start_method: str) -> Iterator[tuple[int, R]]:
    pool = _Workers(fn, workers, start_method)
    finished = False
    try:
        yield from _windowed(lambda k: pool.submit(jobs[k]), pool.wait_one, pool.get, order, workers, {})
        finished = True
    finally:
        pool.stop(finished)


class _Workers:
    """``n`` worker processes running ``fn``, each with a pipe of its own (no shared queue, no helper thread):
    a worker that dies closes its pipe, so the parent hears of it at once and never waits for ever, and the
    parent ends its workers without a thread left to join at exit."""

    def __init__(self, fn: Callable[[Any], Any], n: int, start_method: str):
        import multiprocessing

        method = start_method if start_method in multiprocessing.get_all_start_methods() else "spawn"
        ctx = multiprocessing.get_context(method)
        self.procs: dict[Any, Any] = {}
        self.idle: list[Any] = []
        # forked workers inherit the holding handler, so a Ctrl-C before they ignore SIGINT is held (and dropped)
        # there instead of raising in a half-started worker; in the parent it takes effect once all are started
        try:
            with sigint_deferred():
                for _ in range(n):
                    parent, child = ctx.Pipe()
                    proc = ctx.Process(target=_serve, args=(fn, child), daemon=True, name="wbm-gen-worker")
                    self.procs[parent] = proc
                    proc.start()
                    child.close()
                    self.idle.append(parent)
        except BaseException:  # incl. the Ctrl-C held above, raised as the block ends: no worker outlives it
            self.stop(False)
            raise

    def submit(self, job: Any) -> Any:
        conn = self.idle.pop()
        conn.send(job)
        return conn

    def wait_one(self, pending: dict) -> Any:
        from multiprocessing.connection import wait

        ready = set(wait(list(pending)))
        return next(c for c in pending if c in ready)  # the earliest submitted of those ready

    def get(self, conn: Any) -> Any:
        try:
            ok, value, tb = conn.recv()
        except (EOFError, OSError):
            code = self.procs[conn].exitcode
            raise WbmError("a worker process died while running a job (" +
                           (f"signal {-code}" if code and code < 0 else f"exit code {code}") +
                           ": killed, out of memory, or a crash in native code); nothing more was run",
                           hint="run again with --workers 1 to see the failure in this process") from None
        self.idle.append(conn)
        if not ok:
            raise value from _RemoteTraceback(tb)
        return value

    def stop(self, finished: bool) -> None:
        """End every worker: idle ones of a finished run are told to, others terminated (they ignore SIGINT)."""
        for conn, proc in self.procs.items():
            if finished and conn in self.idle:
                try:
                    conn.send(None)
                    continue
                except OSError:
                    pass
            if proc.pid is not None and proc.is_alive():
                proc.terminate()
        for conn, proc in self.procs.items():
            if proc.pid is None:  # never started
                conn.close()
                continue
            proc.join(10)
            if proc.is_alive():
                proc.kill()
                proc.join()
            conn.close()


class _RemoteTraceback(Exception):
    """Where a job failed in its worker: the ``__cause__`` of the job's exception, raised again here."""

    def __init__(self, tb: str):
        super().__init__(tb)
        self.tb = tb

    def __str__(self) -> str:
        return self.tb


def _serve(fn: Callable[[Any], Any], conn: Any) -> None:
    """A worker's life: ignore Ctrl-C, then run each job the parent sends until it sends None or goes away."""
    import traceback

    ignore_sigint()
    while True:
        try:
            job = conn.recv()
        except (EOFError, OSError):
            return
        if job is None:
            return
        try:
            out = (True, fn(job), None)
        except Exception as exc:  # noqa: BLE001  (the job's failure is the parent's to raise)
            out = (False, exc, traceback.format_exc())
        try:
            conn.send(out)
        except Exception as exc:  # noqa: BLE001  (a result or an exception that does not pickle)
            conn.send((False, WbmError(f"a job's result could not be sent back from its worker: "
                                       f"{type(exc).__name__}: {exc}"), traceback.format_exc()))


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


def _ray_jobs(fn, jobs, order, workers, ray_address) -> Iterator[tuple[int, Any]]:
    ray = _ray()
    started = not ray.is_initialized()
    if started:
        if ray_address is None:
            ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
        else:
            ray.init(address=ray_address, log_to_driver=False)
    remote = ray.remote(num_cpus=1, max_retries=0)(_call)

    def wait_one(pending: dict) -> Any:
        done, _ = ray.wait(list(pending), num_returns=1)
        return done[0]

    def get(ref: Any) -> Any:
        try:
            return ray.get(ref)
        except ray.exceptions.RayTaskError as exc:  # the job's own exception, not Ray's wrapper of it
            cause = getattr(exc, "cause", None)
            if isinstance(cause, BaseException):
                raise cause from None
            raise

    pending: dict = {}
    try:
        # at most a few rounds of jobs in flight: a cluster of 2 CPUs need not hold 10,000 arguments at once
        window = max(4, 2 * workers if ray_address is None else 64)
        yield from _windowed(lambda k: remote.remote(fn, jobs[k]), wait_one, get, order, window, pending)
    finally:
        for ref in pending:
            try:
                ray.cancel(ref, force=True)
            except Exception:  # noqa: BLE001  (a task that finished meanwhile cannot be cancelled: fine)
                pass
        if started:
            ray.shutdown()


__all__ = ["BACKENDS", "START_METHODS", "check_backend", "completed_jobs", "map_jobs"]
