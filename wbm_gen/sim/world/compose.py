"""The task's world as an ``MjSpec``: solver options, table, studded plates, the bricks, lights and world cameras (no robot)."""

from __future__ import annotations

import os
from typing import Any, Sequence

import numpy as np

from ...model.errors import TaskError, UsageError
from ...model.geometry import cell_center, cells
from ...model.profile import WorkspaceProfile
from ...model.task import Brick, Task
from .bricks import STUD_MESH, add_brick, add_stud_mesh, brick_geometry
from .common import add_classes, g6, g6v, import_mujoco
from .params import SimParams

INITIAL, TARGET = "initial", "target"
#: The offscreen framebuffer (pixels): the largest picture a renderer of the scene may make.
OFFSCREEN = (1920, 1080)
#: x of the table's and the floor's centre (m), between the robot's base and the plates.
TABLE_X = 0.3


def spawned_bricks(task: Task, spawn: str) -> list[Brick]:
    """The bricks a scene starts with: the task's ``initial_blocks`` (``initial``) or its ``blocks`` (``target``).

    Raises:
        UsageError: unknown ``spawn``.
        TaskError: ``initial`` on a task without ``initial_blocks``.
    """
    if spawn not in (INITIAL, TARGET):
        raise UsageError(f"spawn must be {INITIAL!r} or {TARGET!r}, not {spawn!r}")
    bricks = task.initial_blocks if spawn == INITIAL else task.blocks
    if bricks is None:
        raise TaskError("the task has no initial_blocks (a solver-input file); spawn='target' or use ground truth",
                        file=task.path, path="$")
    return list(bricks)


def look_at(pos: Sequence[float], target: Sequence[float]) -> np.ndarray:
    """``xyaxes`` (right, then up: 6 numbers) of a camera at ``pos`` looking at ``target`` with world z up."""
    fwd = np.asarray(target, float) - np.asarray(pos, float)
    fwd /= np.linalg.norm(fwd)
    right = np.cross(fwd, (0, 0, 1.0))
    right /= np.linalg.norm(right)
    up = np.cross(right, fwd)
    return np.concatenate([right, up])


def _plate_cells(task: Task, profile: WorkspaceProfile, margin: int) -> set[tuple[int, int]]:
    """Assembly-plate cells whose studs get collision: under layer-0 targets, plus a margin."""
    out: set[tuple[int, int]] = set()
    for b in task.blocks:
        if abs(b.pos[2] - profile.assembly_z) < profile.layer_height / 2:
            for i, j in cells(b, profile):
                for di in range(-margin, margin + 1):
                    for dj in range(-margin, margin + 1):
                        out.add((i + di, j + dj))
    return out


def _set_options(spec: Any, task: Task, params: SimParams) -> None:
    """Model name, compiler, ``solver`` options and the offscreen buffer."""
    mj = import_mujoco()
    s = params.solver
    spec.modelname = f"wbm:{os.path.basename(task.path or 'task')}"
    spec.compiler.degree, spec.compiler.autolimits = False, True
    o = spec.option
    o.timestep, o.impratio = float(s["timestep"]), float(s["impratio"])
    o.cone = {"elliptic": mj.mjtCone.mjCONE_ELLIPTIC, "pyramidal": mj.mjtCone.mjCONE_PYRAMIDAL}[s["cone"]]
    o.iterations, o.ls_iterations = int(s["iterations"]), int(s["ls_iterations"])
    o.noslip_iterations = int(s.get("noslip_iterations", 0))
    o.gravity = g6v(s["gravity"])
    o.integrator = mj.mjtIntegrator.mjINT_IMPLICITFAST
    o.sleep_tolerance = float(s.get("sleep_tolerance", 1e-4))
    sleep = int(mj.mjtEnableBit.mjENBL_SLEEP)
    o.enableflags = o.enableflags | sleep if s.get("sleep") else o.enableflags & ~sleep
    spec.visual.global_.offwidth, spec.visual.global_.offheight = OFFSCREEN
    spec.visual.quality.shadowsize = 2048


def _add_lights_and_cameras(world: Any, profile: WorkspaceProfile, params: SimParams) -> None:
    """Two directional lights; cameras ``external`` (the whole scene), ``top`` and ``target`` (the assembly plate)."""
    directional = import_mujoco().mjtLightType.mjLIGHT_DIRECTIONAL
    for name, direction, diffuse in (("sun", (-0.3, 0.4, -1), 0.7), ("fill", (0.3, -0.2, -1), 0.35)):
        world.add_light(name=name, type=directional, pos=[0.0, 0.0, 2.0], dir=list(direction), diffuse=[diffuse] * 3,
                        castshadow=False)
    rd = params.render
    world.add_camera(name="external", pos=g6v(rd["camera_pos"]), xyaxes=g6v(look_at(rd["camera_pos"], rd["camera_target"])),
                     fovy=float(rd["fovy"]))
    ap = profile.assembly_plate
    acx, acy = (ap.xmin + ap.xmax) / 2, (ap.ymin + ap.ymax) / 2
    world.add_camera(name="top", pos=[float(f"{acx:.4g}"), float(f"{acy:.4g}"), 0.9], xyaxes=[1.0, 0, 0, 0, 1.0, 0],
                     fovy=35.0)
    # close on the assembly plate (render.closeup_offset from its centre), seeing the bricks
    centre = np.array([acx, acy, profile.assembly_z])
    look = centre + (0.0, 0.0, float(rd["closeup_look_z"]))
    pos = centre + np.asarray(rd["closeup_offset"], float)
    world.add_camera(name="target", pos=g6v(pos), xyaxes=g6v(look_at(pos, look)), fovy=float(rd["closeup_fovy"]))


def _add_table_and_plates(world: Any, task: Task, profile: WorkspaceProfile, params: SimParams,
                          classes: dict[str, Any], plate_cells: set[tuple[int, int]] | None) -> None:
    """The floor, the table, the assembly plate with its studs (live ones collide) and the pick plates."""
    mj = import_mujoco()
    box, static = mj.mjtGeom.mjGEOM_BOX, classes["static"]
    pt = float(params.plate["thickness"])
    z0 = profile.assembly_z
    table_top = z0 - pt
    tx, ty, tz = (float(v) for v in params.table["size"])
    # a floor under the table, so a dropped brick lands instead of falling for ever
    world.add_geom(static, name="floor", type=mj.mjtGeom.mjGEOM_PLANE,
                   pos=[TABLE_X, 0.0, g6(table_top - float(params.table["floor_depth"]))],
                   size=[g6(4 * tx), g6(4 * ty), 0.1], rgba=g6v(params.table["floor_color"]))
    world.add_geom(static, name="table", type=box, pos=[TABLE_X, 0.0, g6(table_top - tz)], size=[tx, ty, tz],
                   rgba=g6v(params.table["color"]))
    ap = profile.assembly_plate
    acx, acy = (ap.xmin + ap.xmax) / 2, (ap.ymin + ap.ymax) / 2
    rgba = g6v(params.plate["color"])
    plate = world.add_body(name="assembly_plate", pos=g6v((acx, acy, z0)))
    plate.add_geom(static, name="assembly_plate", type=box, pos=[0.0, 0.0, g6(-pt / 2)],
                   size=g6v(((ap.xmax - ap.xmin) / 2, (ap.ymax - ap.ymin) / 2, pt / 2)), rgba=rgba)
    live = plate_cells if plate_cells is not None else _plate_cells(task, profile,
                                                                     int(params.plate["collision_margin_studs"]))
    p = profile.stud_pitch
    ox, oy = profile.lattice_origin
    i0, j0 = int(round((ap.xmin - ox) / p)), int(round((ap.ymin - oy) / p))
    nx, ny = int(round((ap.xmax - ap.xmin) / p)), int(round((ap.ymax - ap.ymin) / p))
    for i in range(i0, i0 + nx):
        for j in range(j0, j0 + ny):
            cx, cy = cell_center((i, j), profile)
            plate.add_geom(static if (i, j) in live else classes["visual"], type=mj.mjtGeom.mjGEOM_MESH,
                           meshname=STUD_MESH, pos=[g6(cx - acx), g6(cy - acy), 0.0], rgba=rgba)
    h = (profile.pick_z - table_top) / 2
    for k, pl in enumerate(profile.pick_plates):
        world.add_geom(static, name=f"pick_plate{k}", type=box,
                       pos=g6v(((pl.xmin + pl.xmax) / 2, (pl.ymin + pl.ymax) / 2, table_top + h)),
                       size=g6v(((pl.xmax - pl.xmin) / 2, (pl.ymax - pl.ymin) / 2, h)),
                       rgba=g6v(params.pick_plate["color"]))


def compose_world(task: Task, profile: WorkspaceProfile, params: SimParams, spawn: str = INITIAL,
                  plate_cells: set[tuple[int, int]] | None = None) -> Any:
    """The ``MjSpec`` of a task's world, without a robot: a robot attaches itself to it before it is compiled.

    Args:
        task: The task; ``spawn`` picks which of its sections the bricks start in.
        profile: Workspace profile (plate poses, grid).
        params: Simulation parameters.
        spawn: ``initial`` (bricks on the pick plates, to be assembled) or ``target`` (spawned assembled).
        plate_cells: Assembly-plate cells with collision studs (default: under the target, with the margin).

    Raises:
        UsageError: unknown ``spawn``.
        TaskError: ``initial`` on a task without ``initial_blocks``.
    """
    bricks = spawned_bricks(task, spawn)
    spec = import_mujoco().MjSpec()
    _set_options(spec, task, params)
    add_stud_mesh(spec, profile, params)
    classes = add_classes(spec, params)
    world = spec.worldbody
    _add_lights_and_cameras(world, profile, params)
    _add_table_and_plates(world, task, profile, params, classes, plate_cells)
    geos = {name: brick_geometry(bt.studs, profile, params, name) for name, bt in profile.brick_types.items()}
    for b in bricks:
        add_brick(world, b, geos[b.type], classes)
    return spec
