"""``wbm-gen generate`` (also a bare ``wbm-gen --tier N -n K --seed S``): write new certified tasks of a tier."""

from __future__ import annotations

import argparse
import sys

from ..generators import GenOptions, generate
from ..generators.pick import INITIAL_YAWS, LAYOUTS
from ..generators.task import MAX_ATTEMPTS
from ..model.plan import PRESS_MODELS
from ..model.table import render_table
from .common import (EXIT_OK, WORKERS, add_backend_args, int_range, load_option_file, out, profile_from_args,
                     progress_from_args)

#: Most tasks per run (and highest --start): the index list and one manifest entry per task are held
#: in memory, and 10^6 tier-4 tasks already take about a day on two cores.
MAX_TASKS = 1_000_000
#: Most distractors: the ground-truth schema holds at most 1000 initial bricks (and a pick area a few dozen).
MAX_DISTRACTORS = 1000

HELP = "generate new tasks of a tier like the release, each validated and certified buildable"


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("generate", help=HELP + " (a bare 'wbm-gen --tier N ...' means this)",
                       description=HELP + ". Writes OUT/benchmark_tasks/tierN/task_NNN.yaml, "
                                          "OUT/ground_truth/tierN/task_NNN.yaml, OUT/plans/tierN/task_NNN.plan.yaml "
                                          "and OUT/manifest.yaml; the same options give byte-identical files for "
                                          "any --workers.")
    p.add_argument("--tier", type=int_range(1), required=True, metavar="N", help="tier 1-4")
    p.add_argument("-n", type=int_range(1, MAX_TASKS), default=100, metavar="K", help="number of tasks (default: %(default)s)")
    p.add_argument("--seed", type=int_range(0), default=0, metavar="S", help="random seed, >= 0 (default: %(default)s)")
    p.add_argument("-o", "--out", metavar="DIR", help="output folder (default: generated/tier<N>-seed<S>)")
    p.add_argument("--start", type=int_range(1, MAX_TASKS), default=1, metavar="I", help="index of the first task (default: 1)")
    p.add_argument("--layout", choices=LAYOUTS, default="release",
                   help="pick area: the release's 12 jittered slots, or free placement (default: %(default)s)")
    p.add_argument("--initial-yaw", choices=INITIAL_YAWS, default="zero",
                   help="yaw of the initial bricks (random needs --layout free; default: %(default)s)")
    p.add_argument("--distractors", type=int_range(0, MAX_DISTRACTORS), default=0, metavar="K", help="extra pick-area bricks (default: 0)")
    p.add_argument("--press-model", choices=PRESS_MODELS, default=None,
                   help="press model the solver certifies under (default: the solver's)")
    p.add_argument("--max-attempts", type=int_range(1), default=MAX_ATTEMPTS, metavar="N",
                   help="draws per task before giving up (default: %(default)s)")
    p.add_argument("--workers", type=WORKERS, metavar="N", help="processes (default: CPU count, at most 4)")
    add_backend_args(p, "task")
    p.add_argument("--profile", metavar="FILE", help="workspace profile YAML (default: the shipped one)")
    p.add_argument("--tier-profile", default="released", metavar="NAME|FILE",
                   help="tier rules and generator settings (default: %(default)s)")
    p.add_argument("--force", action="store_true", help="overwrite existing files")
    p.add_argument("--resume", action="store_true", help="continue an interrupted run in OUT")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar and no summary")
    p.set_defaults(func=run)


def _check_tier_profile(name_or_path: str) -> None:
    from ..generators.families import check_families
    from ..generators.params import load_generator_params

    check_families(load_generator_params(name_or_path))


def run(args: argparse.Namespace) -> int:
    # the user's profile files: refuse a bad one, or a tier profile naming an unknown sampler (exit 2), before
    # the run starts
    profile_from_args(args)
    load_option_file("--tier-profile", _check_tier_profile, args.tier_profile)
    options = GenOptions(layout=args.layout, initial_yaw=args.initial_yaw, distractors=args.distractors,
                         press_model=args.press_model, max_attempts=args.max_attempts)
    show = progress_from_args(args)
    try:
        res = generate(args.tier, args.n, args.seed, args.out, profile_path=args.profile,
                       tier_profile=args.tier_profile, options=options, workers=args.workers, force=args.force,
                       start=args.start, resume=args.resume, backend=args.backend, ray_address=args.ray_address,
                       progress=show)
    except KeyboardInterrupt:
        if show:
            sys.stderr.write("\n")  # the interruption's line below the progress bar, not on it
        raise
    if not args.quiet:
        s = res.summary()
        acc = f"{s['acceptance']:.0%}" if s["acceptance"] is not None else "-"
        dash = lambda v: "-" if v is None else v  # noqa: E731
        lines = render_table(["tasks", "resumed", "attempts", "accepted", "med.bricks", "med.orders", "time"],
                             [[s["tasks"], s["resumed"], s["attempts"], acc, dash(s["median_bricks"]),
                               dash(s["median_orders"]), f"{s['seconds']:.1f}s"]], align="r")
        lines.append(f"tier {args.tier}: every task passes 'wbm-gen validate' and is certified by the ABD solver; "
                     f"written to {res.out_dir}")
        out("\n".join(lines))
    return EXIT_OK
