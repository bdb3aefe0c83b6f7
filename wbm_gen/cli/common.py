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
    """``--perception oracle|noisy|camera`` and the noisy one's ``--pose-bias-mm``, ``--yaw-bias-deg``,
    ``--pose-jitter-mm``, ``--yaw-jitter-deg`` (``run``, ``eval``); ``whose`` says what the brick poses are for
    (e.g. "the executor's brick poses")."""
    p.add_argument("--perception", choices=("oracle", "noisy", "camera"), default="oracle",
                   help=f"where {whose} come from: exact (oracle); with a pose estimator's errors, a bias per brick "
                        "held while it stays put plus per-look jitter (noisy; drawn from --seed, default 0, and the "
                        "task key); or estimated from rendered RGB-D images (camera) (default: %(default)s)")
    for flag, what, unit, default in (("--pose-bias-mm", "bias per brick, per planar axis", "mm", 1),
                                      ("--yaw-bias-deg", "bias per brick of the yaw", "deg", 1),
                                      ("--pose-jitter-mm", "per-look jitter, per planar axis", "mm", 0.3),
                                      ("--yaw-jitter-deg", "per-look jitter of the yaw", "deg", 0.3)):
        p.add_argument(flag, type=finite_float(0.0, 100.0), default=None, metavar=unit.upper()[0],
                       help=f"noisy perception: standard deviation of the {what}, {unit} (default: {default:g})")


def perception_from_args(args: argparse.Namespace):
    """The :class:`~wbm_gen.sim.sensors.perception.PerceptionSpec` the flags ask for; an error given without
    ``--perception noisy`` is a usage error (it would be silently ignored)."""
    from ..sim.sensors.perception import perception_spec

    errors = {"bias_mm": args.pose_bias_mm, "yaw_bias_deg": args.yaw_bias_deg, "jitter_mm": args.pose_jitter_mm,
              "yaw_jitter_deg": args.yaw_jitter_deg}
    if args.perception != "noisy" and any(v is not None for v in errors.values()):
        raise UsageError("--pose-bias-mm, --yaw-bias-deg, --pose-jitter-mm and --yaw-jitter-deg set the noisy "
                         "perception's errors: add --perception noisy")
    return perception_spec(args.perception, **errors)


def add_assumed_noise_arg(p: argparse.ArgumentParser, who: str) -> None:
    """``--assumed-bias-mm`` and ``--assumed-jitter-mm`` (``run``, ``eval``, ``demos``): the perception errors
    ``who`` assumes."""
    p.add_argument("--assumed-bias-mm", type=finite_float(0.0, 100.0), default=None, metavar="B",
                   help=f"the perception bias per brick {who} assumes (an error more looks do not average away), mm "
                        "per axis; never the perception's true one (default: executor.assumed_pose_bias in "
                        "sim.yaml, 1 mm)")
    p.add_argument("--assumed-jitter-mm", type=finite_float(0.0, 100.0), default=None, metavar="J",
                   help=f"the per-look jitter {who} assumes, mm per axis: it decides how many looks to take and how "
                        "to weigh them (default: executor.assumed_pose_jitter in sim.yaml, 0.3 mm)")


def assumed_from_args(args: argparse.Namespace):
    """The :class:`~wbm_gen.sim.sensors.perception.AssumedNoise` the flags give (what is not given from the
    simulation parameters, ``--sim-params`` or the shipped ones), or None when neither flag is given."""
    if args.assumed_bias_mm is None and args.assumed_jitter_mm is None:
        return None
    from ..sim.sensors.perception import assumed_noise
    from ..sim.world.params import load_sim_params

    params = load_option_file("--sim-params", load_sim_params, getattr(args, "sim_params", None))
    return assumed_noise(params, args.assumed_bias_mm, args.assumed_jitter_mm)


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
