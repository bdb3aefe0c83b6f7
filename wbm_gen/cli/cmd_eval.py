"""``wbm-gen eval``: run a policy on the Gymnasium environment for every task, write final states, score per tier.

A thin shell over :func:`wbm_gen.env.evaluate`: each task (a release root, ``tierN`` folder, files or
globs; twins once, from the ground truth) is laid out in ``wbm_gen/Assembly-v0`` and the policy
(``scripted``: the honest executor as a closed-loop policy; ``random``; or ``module:attr`` on the
Python path) acts until success, the tier's step budget, or the policy is done. The end state is
scored with the scorer and printed per tier in the paper's Table 2 layout; with ``-o DIR`` each
episode's ``.final.yaml`` (``wbm-gen score`` reads it), ``.run.json`` (record and step log) and with
``--video`` ``.mp4`` are written.

``--format json`` prints the scorer's results document with an ``episodes`` list
(:meth:`wbm_gen.env.evaluate.EpisodeRecord.to_dict`).

Exit codes: 0 every episode ran (whatever its score), 1 any could not, 2 usage or an existing output.
"""

from __future__ import annotations

import argparse

from .common import (EXIT_FAIL, EXIT_OK, WORKERS, add_assumed_noise_arg, add_backend_args, add_perception_args, assumed_from_args,
                     perception_from_args, int_range, out, progress_from_args)


def run(args: argparse.Namespace) -> int:
    from ..env.evaluate import ERROR, evaluate, render_report

    show = progress_from_args(args)
    spec, assumed = perception_from_args(args), assumed_from_args(args)
    records = evaluate(args.paths, args.policy, episodes_per_task=args.episodes_per_task, obs_mode=args.obs,
                       workers=args.workers, out_dir=args.output, video=args.video, seed=args.seed, force=args.force,
                       progress=show, image_size=args.image_size, max_steps=args.max_steps,
                       perception=spec, backend=args.backend, ray_address=args.ray_address, assumed=assumed)
    out(render_report(records, args.format))
    return EXIT_FAIL if any(r.status == ERROR for r in records) else EXIT_OK


def register(subparsers) -> None:
    p = subparsers.add_parser("eval", help="run a policy in the Gymnasium environment on tasks and score it per tier",
                              description="Run a policy (scripted, random or module:attr) in wbm_gen/Assembly-v0 on "
                                          "each task, write final states and step logs, and score them with the "
                                          "scorer (Table 2 layout). rgb observations and --video need MUJOCO_GL=egl "
                                          "(or osmesa) without a display. Exit 0 when every episode ran, 1 if any "
                                          "could not, 2 on usage errors.")
    p.add_argument("paths", nargs="+", metavar="PATH", help="ground-truth task files, folders, release roots or globs")
    p.add_argument("--policy", default="scripted", metavar="scripted|random|MODULE:ATTR",
                   help="the policy: the honest plan executor as a closed-loop policy (scripted), uniform random "
                        "actions (random), or an object / class / function on the Python path (default: %(default)s)")
    p.add_argument("--episodes-per-task", type=int_range(1, 1000), default=1, metavar="K",
                   help="episodes per task; K > 1 writes DIR/episode_<k>/... (default: 1)")
    p.add_argument("--obs", choices=("state", "rgb"), default="state",
                   help="observations: proprioception + perceived brick poses (state, never renders), or camera "
                        "images + proprioception (rgb) (default: %(default)s)")
    p.add_argument("--image-size", type=int_range(8, 4096), default=128, metavar="PX",
                   help="camera image height and width for rgb and --video (default: 128)")
    p.add_argument("--max-steps", type=int_range(1), default=None, metavar="N",
                   help="step budget per episode (default: the tier's, from the tier profile)")
    p.add_argument("--workers", type=WORKERS, default=1, metavar="N", help="worker processes (default: 1)")
    add_backend_args(p, "episode")
    p.add_argument("-o", "--output", metavar="DIR", help="write final states, step logs and videos here")
    p.add_argument("--video", action="store_true", help="with -o, an mp4 of the agent view per episode")
    p.add_argument("--seed", type=int_range(0), default=None, metavar="S",
                   help="run seed: each episode's draws and pick-layout jitter come from its own seed, so episode i "
                        "replays episode i of 'wbm-gen demos --seed S' (default: no jitter, draws from 0)")
    add_perception_args(p, "the state observation's brick poses")
    add_assumed_noise_arg(p, "the scripted policy")
    p.add_argument("--format", choices=("text", "json", "markdown"), default="text",
                   help="output format (default: %(default)s)")
    p.add_argument("--force", action="store_true", help="overwrite existing final states, step logs and videos")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)
