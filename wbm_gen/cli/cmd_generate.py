"""``wbm-gen generate`` (also a bare ``wbm-gen --tier N -n K --seed S``): write new tasks of a tier."""

from __future__ import annotations

import argparse
import time

from ..generators import generate
from .common import EXIT_OK, out

HELP = "generate new, validated and certified tasks of a tier in the released layout"


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("generate", help=HELP + " (a bare 'wbm-gen --tier N ...' means this)",
                       description=HELP + ". Writes DIR/benchmark_tasks/tierN/task_NNN.yaml, "
                                          "DIR/ground_truth/tierN/task_NNN.yaml and DIR/manifest_tierN.json; "
                                          "the same arguments give byte-identical files for any --workers.")
    p.add_argument("--tier", type=int, required=True, metavar="N", help="tier 1-4")
    p.add_argument("-n", type=int, default=100, metavar="K", help="number of tasks (default: %(default)s)")
    p.add_argument("--seed", type=int, default=0, metavar="S", help="random seed, >= 0 (default: %(default)s)")
    p.add_argument("-o", "--out", default="generated", metavar="DIR", help="output folder (default: %(default)s)")
    p.add_argument("--start", type=int, default=1, metavar="I", help="index of the first task (default: 1)")
    p.add_argument("--workers", type=int, default=1, metavar="N", help="processes (default: 1)")
    p.add_argument("--count-orders", action="store_true", help="record each task's number of assembly orders")
    p.add_argument("--profile", metavar="FILE", help="workspace profile YAML (default: the shipped one)")
    p.add_argument("--force", action="store_true", help="overwrite existing files")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    t0 = time.perf_counter()
    res = generate(args.tier, args.n, args.seed, args.out, profile_path=args.profile, workers=args.workers,
                   force=args.force, count_orders=args.count_orders, start=args.start)
    sizes = sorted(len(t.task.blocks) for t in res.tasks)
    out(f"wrote {len(res.tasks)} tier-{args.tier} tasks ({sizes[0]}-{sizes[-1]} bricks, median "
        f"{sizes[len(sizes) // 2]}) to {res.out_dir}/benchmark_tasks/tier{args.tier} and "
        f"{res.out_dir}/ground_truth/tier{args.tier} in {time.perf_counter() - t0:.1f} s; "
        f"every task passes 'wbm-gen validate' and is certified by the ABD solver")
    return EXIT_OK
