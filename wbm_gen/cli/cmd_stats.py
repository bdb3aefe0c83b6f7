"""``wbm-gen stats``: per-tier statistics of a task set, optionally compared with another.

See :mod:`wbm_gen.analysis.stats` for the features, the twin rule for release
roots, the comparison test and the JSON shape.
"""

from __future__ import annotations

import argparse

from ..analysis.stats import collect_stats, compare_stats, render_text, to_json_dict
from ..model.io import dump_json
from .common import EXIT_FAIL, EXIT_OK, add_format_arg, add_profile_arg, err, out, profile_from_args


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "stats", help="per-tier statistics of a task set (and a two-sample comparison with --compare)",
        description="Per-tier statistics of a task set: bricks per task, layers, support ratios, supporters "
                    "per brick, type/colour/yaw mix, footprint span and minimum pick clearance. PATH is a task "
                    "set: a file, a folder (recursive over *.yaml, *.yml, *.json), a release root or a glob; the "
                    "tier is taken from a 'tierN' folder in each file's path ('unknown' otherwise). A task's "
                    "benchmark_tasks and ground_truth twins are counted once, via the ground truth. With --compare, each feature and tier gets the total-variation distance between the "
                    "two sets and a chi-square two-sample p-value.",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("path", metavar="PATH", help="task file, folder, release root or glob")
    p.add_argument("--compare", metavar="PATH", help="a second task file or folder to compare with")
    add_format_arg(p)
    add_profile_arg(p)
    p.set_defaults(func=run)


def _collect(path, profile):
    stats = collect_stats(path, profile)
    for line in stats.warnings:
        err(line)
    return stats


def run(args: argparse.Namespace) -> int:
    paths = [args.path] + ([args.compare] if args.compare else [])  # each a task set (missing: usage error)
    profile = profile_from_args(args)
    sets = [_collect(p, profile) for p in paths]
    empty = [s for s in sets if s.tasks == 0]
    for s in empty:
        err(f"wbm-gen stats: error: {s.label}: no task could be read "
            f"({s.files} candidate file(s), {s.skipped} skipped)")
    if empty:
        return EXIT_FAIL
    comparison = compare_stats(sets[0], sets[1]) if len(sets) == 2 else None
    if args.format == "json":
        out(dump_json(to_json_dict(sets, comparison)))
    else:
        out(render_text(sets, comparison))
    return EXIT_OK
