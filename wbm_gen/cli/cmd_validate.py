"""``wbm-gen validate``: check task files and folders; exit 1 on any error finding."""

from __future__ import annotations

import argparse
from dataclasses import replace

from ..model import load_tier_profile
from ..model.errors import UsageError
from ..validators import validate
from .common import (EXIT_FAIL, EXIT_OK, add_format_arg, add_profile_arg, finite_float, int_range, load_option_file, out,
                     profile_from_args)
from .render import render_validation_json, render_validation_text

HELP = "check task files (schema, bounds, scene-goal, clearance, connectivity, overlap, support, gripper access, tier)"


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("validate", help=HELP, description=HELP + ". Exit 0 when no error finding, 1 when any.")
    p.add_argument("paths", nargs="+", metavar="PATH", help="task files or folders (searched recursively)")
    p.add_argument("--tier", type=int_range(1), metavar="N", help="check every file against tier N (default: tierN folder)")
    p.add_argument("--tier-profile", default="released", metavar="NAME|FILE",
                   help="tier rules: 'released' (measured on the release; default), 'paper', or a YAML file")
    p.add_argument("--min-gap", type=finite_float(0.0), metavar="M", help="pick clearance limit in metres (default: profile, 0.03)")
    p.add_argument("--min-support", type=finite_float(0.0, 1.0), metavar="F", help="support ratio limit (default: profile, 0.5)")
    add_profile_arg(p)
    add_format_arg(p)
    p.add_argument("-q", "--quiet", action="store_true", help="text: print error findings only (no warnings or summary)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    profile = profile_from_args(args)
    tiers = load_option_file("--tier-profile", load_tier_profile, args.tier_profile)
    limits = profile.limits
    if args.min_gap is not None:
        limits = replace(limits, min_pick_gap=args.min_gap)
    if args.min_support is not None:
        limits = replace(limits, min_support=args.min_support)
    report = validate(args.paths, profile, limits, tier=args.tier, tier_profile=tiers)
    if not report.files:
        raise UsageError(f"no task files (*.yaml, *.yml, *.json) under {', '.join(args.paths)}")
    if args.format == "json":
        out(render_validation_json(report))
    else:
        text = render_validation_text(report, quiet=args.quiet)
        if text:
            out(text)
    return EXIT_OK if report.valid else EXIT_FAIL
