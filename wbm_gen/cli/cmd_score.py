"""``wbm-gen score``: the paper's metrics for final states against ground truth, per task and per tier."""

from __future__ import annotations

import argparse

from ..model import write_atomic
from ..scoring.report import FORMATS
from .common import EXIT_FAIL, EXIT_OK, add_format_arg, add_profile_arg, err, load_option_file, out, profile_from_args

HELP = "score final states against ground truth (success, execution accuracy, stability violations, times)"


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "score", help=HELP,
        description=HELP + ". PATH is a file or a release-style folder (ground_truth/tierN/task_NNN.yaml paired "
        "with final_states/tierN/task_NNN.yaml). A task without a final state counts as a failure. Exit 0 when "
        "every task was scored (missing final states included), 1 when an input file was malformed (the rest "
        "is still scored and reported), 2 on usage errors.")
    p.add_argument("--ground-truth", required=True, metavar="PATH",
                   help="ground-truth task file, ground_truth folder, or release root")
    p.add_argument("--final-states", required=True, metavar="PATH",
                   help="final-state file, final_states folder, or a root holding final_states/")
    add_format_arg(p, FORMATS)
    p.add_argument("-o", "--output", metavar="FILE", help="write the report to FILE instead of stdout")
    p.add_argument("--force", action="store_true", help="overwrite --output if it exists")
    p.add_argument("--tolerances", metavar="FILE",
                   help="scoring tolerances YAML (default: the shipped wbm_gen/data/scoring.yaml)")
    p.add_argument("-v", "--verbose", action="store_true", help="text: list every task, not only the imperfect ones")
    add_profile_arg(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..scoring import load_tolerances, render, score_paths  # scipy: only when scoring

    profile = profile_from_args(args)
    tol = load_option_file("--tolerances", load_tolerances, args.tolerances)
    results = score_paths(args.ground_truth, args.final_states, profile, tol)
    text = render(results, args.format, verbose=args.verbose)
    if args.output:
        write_atomic(args.output, text, force=args.force)
    else:
        out(text)
    # one line per malformed file on stderr, whatever the format, so scripts notice them
    for t in results.errors:
        err(f"wbm-gen: error: {t.error}")
    # the rest of the set is scored and reported, but a malformed input is a failure of the run (README: 1)
    return EXIT_FAIL if results.errors else EXIT_OK
