"""Ctrl-C's one rule: the parent process takes it and ends its workers, which ignore it."""

from __future__ import annotations

import signal

# the model writes files atomically and needs the hold itself (it cannot import this layer): one rule, kept there
from ..model.io import sigint_deferred


def ignore_sigint() -> None:
    """Leave Ctrl-C (SIGINT) to the parent: what every worker process of :mod:`.pool` runs first.

    The parent takes the interrupt, terminates its workers and records what finished (exit 130). A worker
    that took it mid-job could die holding the pool's queue lock and leave the parent waiting for ever.
    A Ctrl-C that reaches a forked worker before this runs is held by :func:`sigint_deferred` (the pool
    forks inside it) and dropped here.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)


__all__ = ["ignore_sigint", "sigint_deferred"]
