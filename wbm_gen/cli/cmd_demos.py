"""``wbm-gen demos``: demonstrations of tasks as a LeRobot v3.0 dataset; ``wbm-gen demos-info``: read one back.

``wbm-gen demos PATH... -o DIR`` runs ``--episodes-per-task`` episodes of every task (generated sets, e.g.
``wbm-gen --tier 3 -n 500 --seed 11``) with the producer (``--producer scripted``: the env's scripted policy;
``synthetic``: the plan flown without physics), keeps the successful ones (the failures are counted and
listed) and writes the dataset (see :mod:`wbm_gen.demos.lerobot`). Tasks whose target is that of a held-out
evaluation task (``--holdout PATH``, default the release) are refused unless ``--allow-overlap``.
``--backend ray`` runs one episode per Ray task; the dataset is the same for every backend and worker count.
Ctrl-C keeps the finished episodes in ``DIR.partial``; ``--resume`` completes the run.

Exit codes: 0 the dataset was written (or already complete), 1 no episode succeeded or a file could not be
read or written, 2 usage (bad options, overlapping tasks, an existing output without ``--force``).

``wbm-gen demos-info DIR`` prints episodes, frames, tasks per tier and the producer's success rate, and checks
every file against ``meta/info.json`` (exit 1 on a finding). ``--format json`` prints
:meth:`wbm_gen.demos.info.DemosInfo.to_dict`.
"""

from __future__ import annotations

import argparse
import functools
import json

from ..model.errors import UsageError
from .common import (EXIT_FAIL, EXIT_OK, WORKERS, add_assumed_noise_arg, add_backend_args, add_format_arg,
                     assumed_from_args,
                     existing_paths, int_range, out, progress_from_args)


def _cameras(text: str) -> tuple[str, ...]:
    if text.strip().lower() == "none":
        return ()
    return tuple(c.strip() for c in text.split(","))


def run_demos(args: argparse.Namespace) -> int:
    from ..demos.produce import PRODUCERS, make_dataset

    existing_paths(args.paths)
    holdout = None
    if args.holdout is not None:
        holdout = [] if args.holdout == ["none"] else existing_paths(args.holdout)
    show = progress_from_args(args)
    producer = PRODUCERS[args.producer]
    assumed = assumed_from_args(args)
    if assumed is not None:
        if args.producer != "scripted":
            raise UsageError("--assumed-bias-mm and --assumed-jitter-mm set the scripted policy's assumed perception "
                             "errors: use them with --producer scripted")
        # bound into the producer, so the journal's producer name carries it (a resume with another is refused)
        producer = functools.partial(producer, assumed=tuple(assumed))
    res = make_dataset(args.paths, args.output, producer, episodes_per_task=args.episodes_per_task,
                       cameras=_cameras(args.cameras), size=args.size, fps=args.fps, seed=args.seed,
                       backend=args.backend, workers=args.workers, ray_address=args.ray_address, resume=args.resume,
                       force=args.force, holdout=holdout, allow_overlap=args.allow_overlap, progress=show)
    w = res.written
    if args.format == "json":
        out(json.dumps({"out_dir": str(res.out_dir), "attempted": res.attempted, "episodes": res.episodes,
                        "resumed": res.resumed, "success_rate": res.success_rate,
                        "frames": None if w is None else w.frames, "codec": None if w is None else w.codec,
                        "failures": [f.to_dict() for f in res.failures],
                        "overlaps_allowed": [str(o) for o in res.overlaps], "seconds": round(res.seconds, 3)},
                       indent=2))
        return EXIT_OK
    rate = "-" if res.success_rate is None else f"{100 * res.success_rate:.1f}%"
    if w is None:
        lines = [f"{res.out_dir}: already complete ({res.episodes} episodes of {res.attempted}); nothing to do"]
    else:
        lines = [f"wrote {res.out_dir}: {w.episodes} episodes, {w.frames} frames, {w.tasks} "
                 f"instruction{'s' if w.tasks != 1 else ''}; "
                 f"{res.episodes} of {res.attempted} episodes succeeded ({rate})"
                 + (f", {res.resumed} from the interrupted run" if res.resumed else "")
                 + (f"; video {w.codec}" if w.codec else "; state only") + f"; {res.seconds:.1f} s"]
    lines += [f"{f.task} episode {f.task_episode} (seed {f.seed}): failed: {f.detail}" for f in res.failures]
    lines += [f"overlap allowed: {o}" for o in res.overlaps]
    out("\n".join(lines))
    return EXIT_OK


def run_info(args: argparse.Namespace) -> int:
    from ..demos.info import demos_info

    existing_paths([args.dir])
    info = demos_info(args.dir)
    out(json.dumps(info.to_dict(), indent=2) if args.format == "json" else info.render())
    return EXIT_FAIL if info.findings else EXIT_OK


def register(subparsers) -> None:
    p = subparsers.add_parser("demos", help="demonstration episodes of tasks, written as a LeRobot v3.0 dataset",
                              description="Run episodes of every task with the producer, keep the successful ones "
                                          "and write a LeRobot v3.0 dataset (parquet + mp4). Tasks whose target is "
                                          "a held-out evaluation task's are refused. Exit 0 written, 1 no episode "
                                          "succeeded or an I/O failure, 2 usage errors.")
    p.add_argument("paths", nargs="+", metavar="PATH", help="ground-truth task files, folders, generated sets or globs")
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="the dataset folder to write")
    p.add_argument("--episodes-per-task", type=int_range(1, 10**6), default=1, metavar="K",
                   help="episodes per task, each with its own seed (default: %(default)s)")
    p.add_argument("--cameras", default="agentview,eye_in_hand", metavar="LIST",
                   help="comma-separated cameras, one video each, or 'none' for a state-only dataset "
                        "(default: %(default)s)")
    p.add_argument("--size", type=int_range(16, 4096), default=128, metavar="PX",
                   help="image height and width (even; default: %(default)s)")
    p.add_argument("--fps", type=int_range(1, 1000), default=20, metavar="HZ",
                   help="control and recording rate (default: %(default)s)")
    p.add_argument("--seed", type=int_range(0), default=0, metavar="S",
                   help="run seed; episode i of task N of tier T draws from SeedSequence([S, T, N, i]) (its "
                        "perception and pick-layout jitter too), and 'wbm-gen eval --policy scripted --seed S' "
                        "replays it (default: %(default)s)")
    add_backend_args(p, "episode")
    p.add_argument("--workers", type=WORKERS, default=1, metavar="N", help="worker processes or CPUs (default: 1)")
    p.add_argument("--producer", choices=("scripted", "synthetic"), default="scripted",
                   help="where episodes come from: the env's scripted policy, or the plan flown without physics "
                        "(kinematic; for testing the pipeline) (default: %(default)s)")
    p.add_argument("--holdout", action="append", metavar="PATH", default=None,
                   help="an evaluation set whose targets are refused (repeatable; default: the release, "
                        "$WBM_DATASET, when present; 'none': no held-out set)")
    p.add_argument("--allow-overlap", action="store_true",
                   help="keep tasks whose target is a held-out task's (recorded in meta/wbm_gen/run.json)")
    add_assumed_noise_arg(p, "the scripted policy")
    p.add_argument("--resume", action="store_true", help="continue an interrupted run (its DIR.partial journal)")
    p.add_argument("--force", action="store_true", help="replace an existing dataset or journal")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    add_format_arg(p)
    p.set_defaults(func=run_demos)

    q = subparsers.add_parser("demos-info", help="summarise a demonstration dataset and check it against meta/info.json",
                              description="Print episodes, frames, tasks per tier and the success rate of the "
                                          "producer, and check every file against meta/info.json. Exit 0 when "
                                          "everything agrees, 1 on a finding, 2 usage errors.")
    q.add_argument("dir", metavar="DIR", help="a dataset folder")
    add_format_arg(q)
    q.set_defaults(func=run_info)
