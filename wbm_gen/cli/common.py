"""Shared pieces of the command line: exit codes, common options, output."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..model import WbmError, load_profile
from ..model.errors import UsageError

EXIT_OK = 0
EXIT_FAIL = 1   # findings, infeasible tasks, invalid plans, unreadable inputs
EXIT_USAGE = 2  # bad command line, refused overwrite


def add_profile_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--profile", metavar="FILE", help="workspace profile YAML (default: the shipped WorkBenchMark profile)")


def add_format_arg(p: argparse.ArgumentParser, choices=("text", "json")) -> None:
    p.add_argument("--format", choices=choices, default=choices[0], help="output format (default: %(default)s)")


def profile_from_args(args: argparse.Namespace):
    """Load the ``--profile`` file, or the default; a bad profile is a usage error."""
    path = getattr(args, "profile", None)
    try:
        return load_profile(path)
    except WbmError as exc:
        raise UsageError(f"cannot use --profile: {exc}") from None


def existing_paths(paths: list[str]) -> list[Path]:
    """The given paths, or a UsageError naming the first that does not exist."""
    out = []
    for p in paths:
        q = Path(p)
        if not q.exists():
            raise UsageError(f"{p}: no such file or folder")
        out.append(q)
    return out


def out(text: str) -> None:
    """Write to stdout, ending with exactly one newline."""
    sys.stdout.write(text if text.endswith("\n") else text + "\n")


def err(text: str) -> None:
    sys.stderr.write(text if text.endswith("\n") else text + "\n")
