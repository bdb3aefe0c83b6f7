"""Hollow Duplo bricks from the catalog: their collision geometry and their bodies in a scene spec."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from ...model.errors import ProfileError
from ...model.profile import WorkspaceProfile
from ...model.rotation import rpy_to_quat
from ...model.task import Brick
from .common import g6, g6v, import_mujoco
from .params import SimParams

#: RGBA of the catalog colours.
COLORS = {"red": (0.85, 0.12, 0.1, 1), "blue": (0.1, 0.3, 0.85, 1), "green": (0.1, 0.6, 0.2, 1),
          "yellow": (0.95, 0.8, 0.1, 1)}
#: Colour of a brick whose colour is not in :data:`COLORS`.
GREY = (0.7, 0.7, 0.7, 1)
#: Name of the stud mesh asset (bricks and plate studs).
STUD_MESH = "stud"


def stud_mesh_vertices(radius: float, height: float, chamfer: Sequence[float], segments: int) -> np.ndarray:
    """Vertices of a convex chamfered stud: a prism of ``radius`` narrowing by chamfer[0] over the top chamfer[1]."""
    cr, ch = chamfer
    out = []
    for k in range(segments):
        a = 2 * math.pi * (k + 0.5) / segments
        # the polygon's flats would sit inside the radius: scale so the flats touch it (the squeeze needs them)
        r = radius / math.cos(math.pi / segments)
        for rr, z in ((r, -0.0005), (r, height - ch), (r - cr, height)):
            out.append((rr * math.cos(a), rr * math.sin(a), z))
    return np.array(out)


def add_stud_mesh(spec: Any, profile: WorkspaceProfile, params: SimParams) -> None:
    """Add the stud mesh asset (:data:`STUD_MESH`) of the profile's stud size and ``brick.stud_*``."""
    stud = stud_mesh_vertices(profile.stud_radius, profile.stud_height, params.brick["stud_chamfer"],
                              int(params.brick["stud_segments"]))
    spec.add_mesh(name=STUD_MESH, uservert=g6v(stud.ravel()))


@dataclass
class BrickGeometry:
    """The collision boxes, tubes and studs of one catalog type, in the brick frame.

    Brick frame: origin at the footprint centre on the bottom face (the task's ``pos``), yaw about z.
    A brick is a top slab with studs (convex chamfered meshes), four side walls and underside tubes at
    the inner stud-grid corners. Walls and tubes squeeze the studs below them by ``wall_interference``
    / ``tube_interference`` from both sides, so a seated brick is held by contact friction alone (no
    weld, snap or kinematic attachment).
    """

    boxes: list[tuple[tuple[float, float, float], tuple[float, float, float]]]  # (pos, half sizes)
    tubes: list[tuple[float, float]]
    tube_radius: float
    tube_half: float
    tube_z: float
    studs: list[tuple[float, float]]
    height: float
    size: tuple[float, float]


def _per_type(params: SimParams, key: str, type_name: str | None) -> float:
    """``brick.<key>``: a number, or a mapping type -> number with an optional ``default``.

    Raises:
        ProfileError: the mapping has neither ``type_name`` nor ``default``.
    """
    value = params.brick[key]
    if isinstance(value, dict):
        if type_name in value:
            return float(value[type_name])
        if "default" not in value:
            raise ProfileError(f"no value for {type_name!r} and no 'default'", file=params.source,
                               path=f"$.brick.{key}", hint=f"add '{type_name}: <metres>' or 'default: <metres>'")
        return float(value["default"])
    return float(value)


def brick_geometry(studs: tuple[int, int], profile: WorkspaceProfile, params: SimParams,
                   type_name: str | None = None) -> BrickGeometry:
    """Geometry of an ``nx x ny`` brick from the profile's grid and the simulation's wall/tube parameters.

    ``brick.wall_interference`` and ``brick.tube_interference`` are numbers or mappings
    type -> number (``default`` for unlisted types).
    """
    p, gap, r = profile.stud_pitch, profile.body_gap, profile.stud_radius
    nx, ny = studs
    H = profile.layer_height
    t = float(params.brick["top_thickness"])
    lx, ly = nx * p - gap, ny * p - gap
    hz = (H - t) / 2
    # wall inner face at the outer extent of the studs below, minus the squeeze
    tw = p / 2 - r + _per_type(params, "wall_interference", type_name) - gap / 2
    boxes = [((0, 0, H - t / 2), (lx / 2, ly / 2, t / 2)),
             ((-(lx / 2 - tw / 2), 0, hz), (tw / 2, ly / 2, hz)),
             ((lx / 2 - tw / 2, 0, hz), (tw / 2, ly / 2, hz)),
             ((0, -(ly / 2 - tw / 2), hz), (lx / 2 - tw, tw / 2, hz)),
             ((0, ly / 2 - tw / 2, hz), (lx / 2 - tw, tw / 2, hz))]
    tube_r = p / math.sqrt(2) - r + _per_type(params, "tube_interference", type_name)
    tubes = [((i + 1 - nx / 2) * p, (j + 1 - ny / 2) * p) for i in range(nx - 1) for j in range(ny - 1)]
    stud_xy = [((i + 0.5 - nx / 2) * p, (j + 0.5 - ny / 2) * p) for i in range(nx) for j in range(ny)]
    # tubes stop short of the bottom face: only the walls carry weight, which halves the resting contacts
    lift = float(params.brick["tube_lift"])
    return BrickGeometry(boxes, tubes, tube_r, (H - t - lift) / 2, lift + (H - t - lift) / 2, stud_xy, H, (lx, ly))


def add_brick(parent: Any, brick: Brick, geo: BrickGeometry, classes: dict[str, Any]) -> Any:
    """Add a free brick body ``brick:<name>`` (its joint named the same) at the brick's pose; returns the body.

    Args:
        parent: The ``MjsBody`` to add it to (the world body).
        brick: The brick: name, colour and pose.
        geo: Its type's geometry (:func:`brick_geometry`).
        classes: The world's default classes (:func:`.common.add_classes`): ``brick`` and ``hull``.
    """
    mj = import_mujoco()
    name, rgba = brick.name, g6v(COLORS.get(brick.color, GREY))
    body = parent.add_body(name=f"brick:{name}", pos=g6v(brick.pos), quat=g6v(rpy_to_quat(brick.rotation)))
    body.add_freejoint(name=f"brick:{name}")
    solid = classes["brick"]
    for k, (pos, size) in enumerate(geo.boxes):
        body.add_geom(solid, name=f"{name}:box{k}", type=mj.mjtGeom.mjGEOM_BOX, pos=g6v(pos), size=g6v(size), rgba=rgba)
    for k, (x, y) in enumerate(geo.tubes):
        body.add_geom(solid, name=f"{name}:tube{k}", type=mj.mjtGeom.mjGEOM_CYLINDER, pos=g6v((x, y, geo.tube_z)),
                      size=[g6(geo.tube_radius), g6(geo.tube_half), 0.0], rgba=rgba)
    for k, (x, y) in enumerate(geo.studs):
        body.add_geom(solid, name=f"{name}:stud{k}", type=mj.mjtGeom.mjGEOM_MESH, meshname=STUD_MESH,
                      pos=g6v((x, y, geo.height)), rgba=rgba)
    lx, ly = geo.size
    # a solid hull only the finger pads touch: a pad pressed into a thin hollow wall would sink through it
    body.add_geom(classes["hull"], name=f"{name}:hull", type=mj.mjtGeom.mjGEOM_BOX, pos=[0.0, 0.0, g6(geo.height / 2)],
                  size=g6v((lx / 2, ly / 2, geo.height / 2)))
    return body
