"""``wbm-gen solve``: certify tasks with the ABD solver and write their plans.

A task is solved once however many files hold it: a release root's ``benchmark_tasks`` and
``ground_truth`` twins are one task (see :mod:`wbm_gen.model.taskset`); plans go to
``-o DIR/<task key>.plan.yaml`` (``DIR/tier1/task_001.plan.yaml``).

Text output: one line per task (status, plan length, orders, time), then one
row per tier with counts and medians. ``--format json`` prints one object:
``{"press_model", "count_orders", "tasks": [{"task" (tierN/task_NNN), "path", "tier", "status"
(certified | infeasible | error), "error", "plan_file", "bricks", "steps",
"planning_ms", "orders", "orders_log10", "mean_branching", "orders_per_brick",
"states_explored", "note", "reason"}], "tiers": [{"tier" (int | null |
"total"), "tasks", "certified", "infeasible", "errors", "median_orders",
"median_planning_ms", "median_steps"}]}`` (see
:meth:`wbm_gen.planner.batch.BatchResult.to_dict`).

``--robot panda`` then checks, for each certified task, that the Franka Panda at the profile's
``robot`` base reaches every pick and place pose and each one's pre-grasp
(:mod:`wbm_gen.sim.robots.reach`): text output adds the tasks with unreachable poses and per-tier counts,
JSON a ``"reach"`` object (:meth:`wbm_gen.sim.robots.reach.ReachBatch.to_dict`).

Exit codes: 0 every task certified (and, with ``--robot``, every pose reached), 1 any infeasible,
unreadable or unreachable, 2 usage.
"""

from __future__ import annotations

import argparse
import json

from typing import TYPE_CHECKING

from ..model.errors import UsageError
from ..model.plan import CERTIFIED, DEFAULT_PRESS_MODEL, PRESS_MODELS
from ..model.table import render_table

if TYPE_CHECKING:
    from ..planner.batch import BatchResult
from .common import (EXIT_FAIL, EXIT_OK, WORKERS, add_backend_args, add_format_arg, add_profile_arg, out,
                     profile_from_args)


def _fmt(v, spec: str = "") -> str:
    return "-" if v is None else format(v, spec)


def render_text(batch: "BatchResult") -> str:
    """The human-readable report of a batch."""
    lines = []
    for o in batch.outcomes:
        p = o.plan
        name = o.input.key
        if p is None:
            lines.append(f"{name}  error  {o.error}")
            continue
        orders = p.stats.orders if p.stats.orders is not None else (p.stats.note and "n/a") or "-"
        line = f"{name}  {p.status}  {len(p.steps)}/{p.n_bricks} steps  orders {orders}  {p.planning_ms:.2f} ms"
        if p.reason is not None:
            line += f"  -- {p.reason.message}"
        lines.append(line)
    lines.append("")
    lines.append(f"press model: {batch.press_model}")
    rows = [["-" if r["tier"] is None else r["tier"], r["tasks"], r["certified"], r["infeasible"], r["errors"],
             _fmt(r["median_orders"], "g"), _fmt(r["median_planning_ms"], ".2f"), _fmt(r["median_steps"], "g")]
            for r in batch.summary()]
    lines += render_table(["tier", "tasks", "certified", "infeasible", "errors", "med.orders", "med.ms", "med.steps"],
                          rows, align="r")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    prof = profile_from_args(args)  # a bad --profile is a usage error, reported before any work
    if args.robot and prof.robot is None:
        raise UsageError(f"--robot {args.robot}: the workspace profile {prof.source} has no 'robot' section "
                         "(where the arm stands)", hint="copy the robot section of wbm_gen/data/workspace.yaml")
    from ..planner.batch import solve_files  # shapely: only when solving

    batch = solve_files(args.paths, out_dir=args.output, press_model=args.press_model,
                        count_orders=args.count_orders, workers=args.workers, force=args.force,
                        profile_path=args.profile, backend=args.backend, ray_address=args.ray_address)
    reach = _reach(batch, prof) if args.robot else None
    if args.format == "json":
        doc = batch.to_dict()
        if reach is not None:
            doc["reach"] = reach.to_dict()
        out(json.dumps(doc, indent=2))
    else:
        out(render_text(batch))
        if reach is not None:
            out("")
            out(reach.render_text())
    ok = batch.all_certified and (reach is None or reach.all_reached)
    return EXIT_OK if ok else EXIT_FAIL


def _reach(batch: "BatchResult", profile):
    """``--robot``: the reachability of every certified task's pick and place poses (wbm_gen.sim.robots.reach)."""
    from ..model.task import load_task
    from ..sim.robots.reach import check_reach_batch  # mujoco and mink: only when asked

    # the pick poses come from the ground truth (initial_blocks); a target-only task gets its places checked
    items = [(o.input.key, o.input.tier, load_task(o.input.path), o.plan) for o in batch.outcomes
             if o.plan is not None and o.plan.status == CERTIFIED]
    return check_reach_batch(items, profile)


def register(subparsers) -> None:
    p = subparsers.add_parser("solve", help="certify tasks with the ABD solver and write plans",
                              description="Certify that each task can be built (exhaustive ABD search) "
                                          "and write its plan. Exit 0 if every task is certified, 1 if any "
                                          "is infeasible or unreadable, 2 on usage errors.")
    p.add_argument("paths", nargs="+", metavar="PATH", help="task files, folders, release roots or globs (a task's benchmark_tasks/ground_truth "
                        "twins count once)")
    p.add_argument("-o", "--output", metavar="DIR", help="write plans here as DIR/tierN/task_NNN.plan.yaml")
    p.add_argument("--press-model", choices=PRESS_MODELS, default=DEFAULT_PRESS_MODEL,
                   help="press stability model (default: %(default)s)")
    p.add_argument("--count-orders", action="store_true",
                   help="count feasible assembly orders exactly (tasks up to 20 bricks)")
    p.add_argument("--workers", type=WORKERS, default=1, metavar="N", help="worker processes (default: 1)")
    add_backend_args(p, "task")
    p.add_argument("--force", action="store_true", help="overwrite existing plan files")
    p.add_argument("--robot", choices=("panda",), default=None,
                   help="also check that this arm, at the profile's robot base, reaches every pick and place "
                        "pose of each certified task with the hand pointing down (exit 1 if any is unreachable)")
    add_format_arg(p)
    add_profile_arg(p)
    p.set_defaults(func=run)
