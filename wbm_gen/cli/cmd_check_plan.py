"""``wbm-gen check-plan TASK PLAN``: verify a plan by forward replay, independently of the solver.

Text output: ``valid`` or one line per violation, located by step. ``--format
json`` prints :meth:`wbm_gen.planner.verify.PlanCheck.to_dict` plus ``task``
and ``plan`` paths: ``{"task", "plan", "valid", "status", "press_model",
"steps", "violations": [{"step", "brick", "check", "message"}], "note"}``.

Exit codes: 0 valid, 1 invalid (or an unreadable/malformed file), 2 usage.
"""

from __future__ import annotations

import argparse
import json

from ..model.plan import PRESS_MODELS, load_plan
from ..model.task import load_task
from .common import EXIT_FAIL, EXIT_OK, add_format_arg, add_profile_arg, existing_paths, out, profile_from_args


def run(args: argparse.Namespace) -> int:
    task_path, plan_path = existing_paths([args.task, args.plan])
    prof = profile_from_args(args)
    task = load_task(task_path)
    plan = load_plan(plan_path)
    from ..planner.verify import check_plan  # shapely: only when checking

    res = check_plan(task, plan, prof, args.press_model)
    if args.format == "json":
        out(json.dumps({"task": str(task_path), "plan": str(plan_path), **res.to_dict()}, indent=2))
    else:
        head = (f"{plan_path}: {'valid' if res.valid else 'INVALID'} ({res.status}, {res.steps} steps, "
                f"press model {res.press_model})")
        lines = [head] + [f"  {v}" for v in res.violations]
        if res.note:
            lines.append(f"  note: {res.note}")
        out("\n".join(lines))
    return EXIT_OK if res.valid else EXIT_FAIL


def register(subparsers) -> None:
    p = subparsers.add_parser("check-plan", help="verify a plan by replaying it forward",
                              description="Replay PLAN forward from an empty plate with the model geometry "
                                          "(not the solver's code) and check every step. Exit 0 valid, "
                                          "1 invalid, 2 usage.")
    p.add_argument("task", metavar="TASK", help="the task file the plan solves")
    p.add_argument("plan", metavar="PLAN", help="the plan file (YAML or JSON)")
    p.add_argument("--press-model", choices=PRESS_MODELS, default=None,
                   help="check under this press model instead of the plan's")
    add_format_arg(p)
    add_profile_arg(p)
    p.set_defaults(func=run)
