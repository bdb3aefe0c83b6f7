"""``wbm-gen render``: a picture of a task (target assembled, initial layout, or both), with the robot.

The initial layout is seen by the ``external`` camera (the whole scene: arm, pick area, plate), the
target by the ``target`` camera (close on the assembly plate, so the bricks show); ``--camera`` picks
one camera for every view. ``--robot`` chooses the arm in the picture (the Panda, or the idealised hand).

MuJoCo renders offscreen; without a display set ``MUJOCO_GL=egl`` (default
here when unset) or ``MUJOCO_GL=osmesa`` (``apt-get install libosmesa6``).
Exit codes: 0 written, 1 unreadable task or no OpenGL backend, 2 usage or an
existing image without ``--force``.
"""

from __future__ import annotations

import argparse

from .common import EXIT_OK, add_profile_arg, existing_paths, int_range, profile_from_args

#: Largest image: the scene's offscreen framebuffer (``OFFSCREEN`` in wbm_gen/sim/world/compose.py);
#: MuJoCo refuses a bigger renderer.
MAX_WIDTH, MAX_HEIGHT = 1920, 1080


def run(args: argparse.Namespace) -> int:
    from ..model import load_task
    from ..model.io import refuse_overwrite
    from ..model.errors import UsageError
    from ..sim.world.render import render_image, side_by_side, write_png
    from ..sim.run.runner import AFTER_CAMERA, BEFORE_CAMERA, make_scene
    from ..sim.world.scene import INITIAL, TARGET

    prof = profile_from_args(args)
    (path,) = existing_paths([args.task])  # a missing or unnameable TASK is a usage error, as in every command
    refuse_overwrite(args.output, args.force)  # before rendering, not after
    task = load_task(path)
    views = {"target": [TARGET], "initial": [INITIAL], "both": [INITIAL, TARGET]}[args.view]
    if INITIAL in views and task.initial_blocks is None:
        raise UsageError(f"{args.task}: has no initial_blocks; use --view target")
    # no OpenGL context is a SimError: main() prints it as one line, exit 1
    from ..sim.world.params import load_sim_params

    prm = load_sim_params()
    camera = {INITIAL: BEFORE_CAMERA, TARGET: AFTER_CAMERA}
    images = [render_image(make_scene(task, prof, prm, args.robot, spawn=v), args.camera or camera[v],
                           args.width, args.height) for v in views]
    write_png(args.output, side_by_side(images), force=args.force)
    return EXIT_OK


def register(subparsers) -> None:
    p = subparsers.add_parser("render", help="render a task's scene to a PNG (MuJoCo offscreen)",
                              description="Render a task: the target spawned assembled, the initial pick layout, "
                                          "or both side by side. Needs MUJOCO_GL=egl or osmesa without a display.")
    p.add_argument("task", metavar="TASK", help="task file")
    p.add_argument("-o", "--output", required=True, metavar="PNG", help="image file to write")
    p.add_argument("--view", choices=("target", "initial", "both"), default="target", help="what to show")
    p.add_argument("--camera", choices=("external", "target", "top"), default=None,
                   help="one camera for every view (default: external for the initial layout, target for the target)")
    p.add_argument("--robot", choices=("panda", "hand"), default="panda", help="the robot in the scene (default: panda)")
    p.add_argument("--width", type=int_range(1, MAX_WIDTH), default=None, help="pixels (default: sim.yaml render.width)")
    p.add_argument("--height", type=int_range(1, MAX_HEIGHT), default=None, help="pixels (default: sim.yaml render.height)")
    p.add_argument("--force", action="store_true", help="overwrite an existing image")
    add_profile_arg(p)
    p.set_defaults(func=run)
