"""``wbm-gen generate`` (also a bare ``wbm-gen --tier N -n K --seed S``): write new tasks of a tier."""

from __future__ import annotations

import argparse

from ..model.errors import UsageError

HELP = "generate new tasks of a tier in the released layout (bare 'wbm-gen --tier N ...' means this)"


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("generate", help=HELP, description=HELP + ".")
    p.add_argument("--tier", type=int, choices=(1, 2, 3, 4), required=True)
    p.add_argument("-n", type=int, default=100, metavar="K", help="number of tasks (default: %(default)s)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("-o", "--out", default="tasks/generated", metavar="DIR")
    p.add_argument("--force", action="store_true")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    # The tier generators are their own issue (they need the ABD solver to certify
    # every task they write); until they land, say so instead of writing anything.
    raise UsageError("the tier generators are not implemented yet in this version; "
                     "'wbm-gen validate', 'graph', 'stats', 'solve' and 'check-plan' are available")
