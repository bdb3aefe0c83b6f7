"""Shared pieces of the command line: exit codes, common options, output."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any, Callable

from ..model import WbmError, load_profile
from ..model.errors import UsageError

EXIT_OK = 0
EXIT_FAIL = 1   # findings, infeasible tasks, invalid plans, unreadable inputs
EXIT_USAGE = 2  # bad command line, refused overwrite


class Number:
    """An argparse ``type=``: a finite number (int or float) inside optional inclusive bounds.

    NaN and infinities never pass (a ``--min-gap nan`` would silently disable a
    check: every comparison with NaN is false), and neither does a value outside
    the bounds; argparse then exits 2 with one line, ``argument --opt: must be
    ..., got 'text'``. The bounds are attributes so tests can probe every option.

    Attributes:
        kind: ``int`` or ``float``.
        min: Smallest allowed value, or None.
        max: Largest allowed value, or None.
    """

    def __init__(self, kind: type, min: float | None = None, max: float | None = None):
        if kind not in (int, float):
            raise TypeError("kind must be int or float")
        self.kind, self.min, self.max = kind, min, max
        self.__name__ = kind.__name__  # argparse names the type in some messages

    @property
    def allowed(self) -> str:
        """What the option takes, in words (e.g. ``an integer >= 1``)."""
        noun = "an integer" if self.kind is int else "a finite number"
        lo, hi = (None if v is None else str(v) if self.kind is int else f"{v:g}" for v in (self.min, self.max))
        if lo is not None and hi is not None:
            return f"{noun} from {lo} to {hi}"
        if lo is not None:
            return f"{noun} >= {lo}"
        if hi is not None:
            return f"{noun} <= {hi}"
        return noun

    def __call__(self, text: str) -> int | float:
        try:
            value = self.kind(text)
        except (TypeError, ValueError, OverflowError):
            value = None
        if (value is None or (self.kind is float and not math.isfinite(value))
                or (self.min is not None and value < self.min) or (self.max is not None and value > self.max)):
            raise argparse.ArgumentTypeError(f"must be {self.allowed}, got {text!r}")
        return value

    def __repr__(self) -> str:  # shown by argparse for a bad default; keep it readable
        return f"Number({self.kind.__name__}, min={self.min}, max={self.max})"


def finite_float(min: float | None = None, max: float | None = None) -> Number:
    """``type=`` for a finite float in [min, max] (either bound optional)."""
    return Number(float, min, max)


def int_range(min: int | None = None, max: int | None = None) -> Number:
    """``type=`` for an integer in [min, max] (either bound optional)."""
    return Number(int, min, max)


#: Worker processes: at least one; each holds a profile and a solver or simulator, and more
#: processes than cores only compete (the machines this runs on have a few to a few dozen).
WORKERS = int_range(1, 256)


def load_option_file(option: str, loader: Callable[[Any], Any], value: Any) -> Any:
    """``loader(value)`` for a file named by a command-line option; a bad file is a usage error.

    Every option that names a file (``--profile``, ``--tier-profile``, ``--tolerances``,
    ``--sim-params``) goes through here, so each is refused the same way: exit 2 with
    one line, ``cannot use --option: <file:line what is wrong>``.

    Raises:
        UsageError: the loader raised any :class:`WbmError` (unreadable, not YAML, malformed).
    """
    try:
        return loader(value)
    except WbmError as exc:
        raise UsageError(f"cannot use {option}: {exc}") from None


def add_profile_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--profile", metavar="FILE", help="workspace profile YAML (default: the shipped WorkBenchMark profile)")


def add_format_arg(p: argparse.ArgumentParser, choices=("text", "json")) -> None:
    p.add_argument("--format", choices=choices, default=choices[0], help="output format (default: %(default)s)")


def add_perception_args(p: argparse.ArgumentParser, whose: str) -> None:
    """``--perception oracle|noisy``, ``--pose-noise-mm``, ``--yaw-noise-deg`` (``run``, ``eval``); ``whose``
    says what the brick poses are for (e.g. "the executor's brick poses")."""
    p.add_argument("--perception", choices=("oracle", "noisy"), default="oracle",
                   help=f"where {whose} come from: exact (oracle) or with seeded Gaussian errors per observation "
                        "(noisy; drawn from --seed, default 0, and the task key) (default: %(default)s)")
    p.add_argument("--pose-noise-mm", type=finite_float(0.0, 100.0), default=None, metavar="S",
                   help="noisy perception: standard deviation of the x and of the y error, mm (default: 1)")
    p.add_argument("--yaw-noise-deg", type=finite_float(0.0, 100.0), default=None, metavar="D",
                   help="noisy perception: standard deviation of the yaw error, deg (default: 1)")


def add_assumed_noise_arg(p: argparse.ArgumentParser, who: str) -> None:
    """``--assumed-noise-mm`` (``run``, ``eval``, ``demos``): the perception noise ``who`` assumes."""
    p.add_argument("--assumed-noise-mm", type=finite_float(0.0, 100.0), default=None, metavar="S",
                   help=f"the planar perception noise {who} assumes when it decides how many looks to take and how "
                        "to weigh them, mm per axis; never the perception's true noise (default: "
                        "executor.assumed_pose_sigma in sim.yaml, 1 mm)")


def check_perception_args(args: argparse.Namespace) -> None:
    """A noise given without ``--perception noisy`` is a usage error (it would be silently ignored)."""
    if args.perception != "noisy" and (args.pose_noise_mm is not None or args.yaw_noise_deg is not None):
        raise UsageError("--pose-noise-mm and --yaw-noise-deg set the noisy perception's errors: "
                         "add --perception noisy")


def profile_from_args(args: argparse.Namespace):
    """Load the ``--profile`` file, or the default; a bad profile is a usage error."""
    return load_option_file("--profile", load_profile, getattr(args, "profile", None))


def existing_paths(paths: list[str]) -> list[Path]:
    """The given paths, or a UsageError naming the first that does not exist (or cannot be named)."""
    from ..model.taskset import require_paths

    return require_paths(paths)


def out(text: str) -> None:
    """Write to stdout, ending with exactly one newline."""
    sys.stdout.write(text if text.endswith("\n") else text + "\n")


def err(text: str) -> None:
    """Write to stderr, ending with exactly one newline."""
    sys.stderr.write(text if text.endswith("\n") else text + "\n")


def add_backend_args(p: argparse.ArgumentParser, unit: str = "task") -> None:
    """``--backend local|ray`` and ``--ray-address`` (generate, solve, run, eval, demos): where the ``--workers``
    jobs run (:mod:`wbm_gen.runtime.pool`)."""
    p.add_argument("--backend", choices=("local", "ray"), default="local",
                   help=f"local worker processes, or one Ray task per {unit} (pip install -e '.[ray]') "
                        "(default: %(default)s)")
    p.add_argument("--ray-address", metavar="ADDR", default=None,
                   help="an existing Ray cluster (default: start a local one with --workers CPUs)")


def progress_from_args(args: argparse.Namespace):
    """The progress bar of a long command (run, eval, demos, generate): on a terminal, unless ``-q``; else None."""
    import sys

    if getattr(args, "quiet", False) or not sys.stderr.isatty():
        return None
    from ..generators.run import progress_bar

    return progress_bar()
