"""``wbm-gen run``: execute tasks in the bundled MuJoCo runner, write final states, score them per tier.

Each task (a release root, ``tierN`` folder, files or globs: a task's ``benchmark_tasks`` /
``ground_truth`` twins run once, from the ground truth) is built as a physical scene,
its plan (from ``--plans``, else solved on the fly) is executed by the Franka Panda
arm (``--robot panda``, the default) or the idealised mocap hand (``--robot hand``),
whose executor sees brick poses only through a perception module
(``--perception oracle``: exact; ``noisy``: a seeded bias per brick plus per-look
jitter, ``--pose-bias-mm`` etc.; ``camera``: from rendered RGB-D images), the scene
settles, and ``<out>/<tierN>/<task>.final.yaml`` (scoring format) and
``<task>.run.json`` (per-step outcomes, sim/planning/wall time) are written and
scored. Tasks certified infeasible are reported, not run.

``--format json`` prints ``{"tasks": [RunRecord.to_dict() ...], "tiers": [row ...]}``
(see :func:`wbm_gen.sim.run.runner.summary_rows`).

Existing outputs are not overwritten without ``--force``: the command stops
before simulating anything (exit 2).

Exit codes: 0 every task ran (whatever its score) or was certified infeasible
(reported in the table, not run), 1 any task could not run (unreadable task,
corrupt, missing or mismatched plan), 2 usage or an existing output.
"""

from __future__ import annotations

import argparse
import json

from .common import (EXIT_FAIL, EXIT_OK, WORKERS, add_assumed_noise_arg, add_backend_args, add_perception_args, assumed_from_args,
                     add_profile_arg, perception_from_args, existing_paths, int_range, load_option_file, out,
                     profile_from_args, progress_from_args)


def run(args: argparse.Namespace) -> int:
    from ..model.errors import UsageError
    from ..sim.run.runner import ERROR, render_table, run_files, summary_rows

    profile_from_args(args)
    if args.plans is not None:
        existing_paths([args.plans])
    if args.sim_params is not None:
        from ..sim.world.params import load_sim_params

        existing_paths([args.sim_params])
        load_option_file("--sim-params", load_sim_params, args.sim_params)  # exit 2 before any task runs
    if args.render and not args.output:
        raise UsageError("--render writes pictures next to the final states: give -o DIR")
    spec, assumed = perception_from_args(args), assumed_from_args(args)
    show = progress_from_args(args)
    records = run_files(args.paths, args.plans, workers=args.workers, out_dir=args.output, render=args.render,
                        seed=args.seed, profile_path=args.profile, force=args.force, progress=show,
                        sim_params_path=args.sim_params, perception=spec, robot=args.robot,
                        backend=args.backend, ray_address=args.ray_address, assumed=assumed)
    if args.format == "json":
        out(json.dumps({"tasks": [r.to_dict() for r in records], "tiers": summary_rows(records)}, indent=2))
    else:
        out(render_table(records, args.format))
    return EXIT_FAIL if any(r.status == ERROR for r in records) else EXIT_OK


def register(subparsers) -> None:
    p = subparsers.add_parser("run", help="execute tasks in the MuJoCo runner and score them per tier",
                              description="Build each task's physical scene, execute its plan with the simulated "
                                          "gripper (brick poses through the chosen perception), write final "
                                          "states and score them. "
                                          "Rendering needs MUJOCO_GL=egl (or osmesa) without a display. "
                                          "Exit 0 when every task ran or was certified infeasible, 1 if any "
                                          "could not run, 2 on usage errors.")
    p.add_argument("paths", nargs="+", metavar="PATH", help="ground-truth task files, folders, release roots or globs")
    p.add_argument("--plans", metavar="DIR", help="plan files as written by 'wbm-gen solve -o DIR' (default: solve)")
    p.add_argument("--workers", type=WORKERS, default=1, metavar="N", help="worker processes (default: 1)")
    add_backend_args(p, "task")
    p.add_argument("-o", "--output", metavar="DIR", help="write final states, run records and pictures here")
    p.add_argument("--render", action="store_true",
                   help="with -o, a before|after picture per task (the whole scene, then close on the product)")
    p.add_argument("--seed", type=int_range(0), default=None, metavar="S",
                   help="jitter the initial layout by up to 1 mm / 1 deg (default: no randomness)")
    p.add_argument("--robot", choices=("panda", "hand"), default="panda",  # sim.runner.ROBOT(S); a test keeps them equal
                   help="what executes the plan: the Franka Panda arm through its 20 Hz delta-pose controller, or "
                        "the mocap-driven idealised hand (faster) (default: %(default)s)")
    add_perception_args(p, "the executor's brick poses")
    add_assumed_noise_arg(p, "the executor")
    p.add_argument("--format", choices=("text", "json", "markdown"), default="text",
                   help="output format (default: %(default)s)")
    p.add_argument("--sim-params", metavar="FILE", default=None,
                   help="simulation parameters shaped like wbm_gen/data/sim.yaml (default: the shipped ones; "
                        "e.g. 'solver: {sleep: false, ...}' keeps every brick awake)")
    p.add_argument("--force", action="store_true", help="overwrite existing final states, run records and pictures")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    add_profile_arg(p)
    p.set_defaults(func=run)
