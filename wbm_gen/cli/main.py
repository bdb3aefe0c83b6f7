"""The ``wbm-gen`` command: parses arguments and dispatches to ``cmd_*`` modules.

Each sub-command lives in ``wbm_gen/cli/cmd_<name>.py`` with a ``register(subparsers)``
function that adds its parser and sets ``func`` (args -> exit code). A bare
``wbm-gen --tier N -n K --seed S`` means ``wbm-gen generate ...``.
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import re
import sys

from .. import __version__
from ..model import WbmError
from ..model.errors import OutputExistsError, UsageError
from .common import EXIT_FAIL, EXIT_USAGE, err
from .entry import EXIT_INTERRUPTED, INTERRUPTED

_HELP_FLAGS = {"-h", "--help", "--version"}


class _Parser(argparse.ArgumentParser):
    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        # argparse takes '-inf' or '-1e-3' for an option name ("expected one argument"); as values they
        # reach the option's type, which says what the option takes (no wbm-gen option looks like these)
        self._negative_number_matcher = re.compile(r"^-(\d|\.\d|inf(inity)?$|nan$)", re.IGNORECASE)

    def error(self, message: str):  # one line and exit 2, as argparse does, but with a hint
        self.print_usage(sys.stderr)
        err(f"{self.prog}: error: {message} (see '{self.prog} --help')")
        raise SystemExit(EXIT_USAGE)


def build_parser() -> argparse.ArgumentParser:
    """The full argument parser, with every ``cmd_*`` module's sub-command."""
    parser = _Parser(prog="wbm-gen",
                     description="Generate, validate, solve and score WorkBenchMark LEGO Duplo assembly tasks. "
                                 "A bare 'wbm-gen --tier N -n K --seed S' runs 'generate'.")
    parser.add_argument("--version", action="version", version=f"wbm-gen {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    from . import __path__ as cli_path

    for info in sorted(pkgutil.iter_modules(cli_path), key=lambda m: m.name):
        if info.name.startswith("cmd_"):
            importlib.import_module(f"{__package__}.{info.name}").register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run ``wbm-gen`` with ``argv`` (default: ``sys.argv[1:]``) and return the exit code."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0].startswith("-") and argv[0] not in _HELP_FLAGS:
        argv = ["generate", *argv]
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    if not getattr(args, "func", None):
        parser.print_help(sys.stderr)
        return EXIT_USAGE
    try:
        return int(args.func(args))
    except (UsageError, OutputExistsError) as exc:
        err(f"wbm-gen: error: {exc}")
        return EXIT_USAGE
    except WbmError as exc:
        err(f"wbm-gen: error: {exc}")
        return EXIT_FAIL
    except KeyboardInterrupt:
        err(INTERRUPTED)
        return EXIT_INTERRUPTED
    except BrokenPipeError:
        return EXIT_FAIL
    except OSError as exc:  # an OS failure no reader or writer located: still one line, never a traceback
        from ..model.io import os_reason

        reason, hint = os_reason(exc)
        where = f"{exc.filename}: " if exc.filename else ""
        err(f"wbm-gen: error: {where}{reason}" + (f" ({hint})" if hint else ""))
        return EXIT_FAIL


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
