"""The ``wbm-gen`` console script: :func:`wbm_gen.cli.main.main` behind a Ctrl-C guard.

Ctrl-C in the first moments of a run lands while Python is still importing the command line
and its libraries, before ``main`` can catch anything. This module imports nothing of its own
until it is inside the guard, so an early Ctrl-C is still one line and exit code 130.
"""

from __future__ import annotations

import signal
import sys

#: What an interrupted run prints, and its exit code (128 + SIGINT, what a shell reports).
INTERRUPTED = "wbm-gen: interrupted"
EXIT_INTERRUPTED = 130


def main() -> int:
    """Run ``wbm-gen`` with ``sys.argv``; Ctrl-C at any point gives one line and exit 130."""
    try:
        from .main import main as run

        code = run()
    except KeyboardInterrupt:
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second Ctrl-C must not cut the one line short
        sys.stderr.write(INTERRUPTED + "\n")
        return EXIT_INTERRUPTED
    # the work is done: Python restores SIGINT's default action as it shuts down, so a Ctrl-C now would
    # kill the process silently with SIGINT's status instead of the exit code just earned
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    return code


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
