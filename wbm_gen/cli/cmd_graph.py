"""``wbm-gen graph``: print a task's assembly graph G = (V, E) as JSON or Graphviz DOT."""

from __future__ import annotations

import argparse

from ..model import assembly_graph, graph_to_dict, graph_to_dot, load_task
from ..model.io import dump_json
from .common import EXIT_OK, add_format_arg, add_profile_arg, existing_paths, out, profile_from_args

HELP = "print the assembly graph (v rests on u, with relative pose and shared studs)"


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("graph", help=HELP, description=HELP + ".")
    p.add_argument("task", metavar="TASK", help="a task file")
    add_format_arg(p, ("json", "dot"))
    add_profile_arg(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    profile = profile_from_args(args)
    (path,) = existing_paths([args.task])
    task = load_task(path)
    g = assembly_graph(task, profile)
    if args.format == "dot":
        out(graph_to_dot(g, title=args.task))
    else:
        out(dump_json({"task": args.task, **graph_to_dict(g)}))
    return EXIT_OK
