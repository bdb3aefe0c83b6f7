"""MuJoCo scene of a task: table, studded plates, hollow Duplo bricks from the catalog, mocap gripper, cameras.

Brick frame: origin at the footprint centre on the bottom face (the task's
``pos``), yaw about z. A brick is a top slab with studs (convex chamfered
meshes), four side walls and underside tubes at the inner stud-grid corners.
Walls and tubes squeeze the studs below them by ``wall_interference`` /
``tube_interference`` from both sides, so a seated brick is held by contact
friction alone (no weld, snap or kinematic attachment).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from typing import Iterable, Sequence

import numpy as np

from ...model.errors import ProfileError, TaskError, UsageError
from ...model.geometry import cells, cell_center
from ...model.profile import WorkspaceProfile, load_profile
from ...model.rotation import quat_to_rpy, rpy_to_quat
from ...model.task import Brick, Task
from .params import SimParams, load_sim_params

#: RGBA of the catalog colours.
COLORS = {"red": (0.85, 0.12, 0.1, 1), "blue": (0.1, 0.3, 0.85, 1), "green": (0.1, 0.6, 0.2, 1),
          "yellow": (0.95, 0.8, 0.1, 1)}
INITIAL, TARGET = "initial", "target"


def import_mujoco():
    """Import mujoco, defaulting ``MUJOCO_GL`` to ``egl`` (headless) first, as rendering needs it set before import."""
    os.environ.setdefault("MUJOCO_GL", "egl")
    import mujoco

    return mujoco


def _f(v: Iterable[float]) -> str:
    return " ".join(f"{float(x):.6g}" for x in v)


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


@dataclass
class BrickGeometry:
    """The collision boxes, tubes and studs of one catalog type, in the brick frame."""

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


def _brick_xml(name: str, b: Brick, profile: WorkspaceProfile, params: SimParams, geo: BrickGeometry) -> str:
    rgba = _f(COLORS.get(b.color, (0.7, 0.7, 0.7, 1)))
    g = [f'<body name="brick:{name}" pos="{_f(b.pos)}" quat="{_f(rpy_to_quat(b.rotation))}">',
         f'<freejoint name="brick:{name}"/>']
    for k, (pos, size) in enumerate(geo.boxes):
        g.append(f'<geom class="brick" name="{name}:box{k}" type="box" pos="{_f(pos)}" size="{_f(size)}" rgba="{rgba}"/>')
    for k, (x, y) in enumerate(geo.tubes):
        g.append(f'<geom class="brick" name="{name}:tube{k}" type="cylinder" pos="{_f((x, y, geo.tube_z))}" '
                 f'size="{geo.tube_radius:.6g} {geo.tube_half:.6g}" rgba="{rgba}"/>')
    for k, (x, y) in enumerate(geo.studs):
        g.append(f'<geom class="brick" name="{name}:stud{k}" type="mesh" mesh="stud" pos="{_f((x, y, geo.height))}" '
                 f'rgba="{rgba}"/>')
    lx, ly = geo.size
    # a solid hull only the finger pads touch: a pad pressed into a thin hollow wall would sink through it
    g.append(f'<geom class="hull" name="{name}:hull" type="box" pos="0 0 {geo.height / 2:.6g}" '
             f'size="{lx / 2:.6g} {ly / 2:.6g} {geo.height / 2:.6g}"/>')
    g.append("</body>")
    return "\n".join(g)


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


def _look_at(pos: Sequence[float], target: Sequence[float]) -> str:
    """``xyaxes`` of a camera at ``pos`` looking at ``target`` with z up."""
    fwd = np.asarray(target, float) - np.asarray(pos, float)
    fwd /= np.linalg.norm(fwd)
    right = np.cross(fwd, (0, 0, 1.0))
    right /= np.linalg.norm(right)
    up = np.cross(right, fwd)
    return _f((*right, *up))


def _closeup_camera(rd: dict, plate_centre: Sequence[float]) -> str:
    """The ``target`` camera: close on the assembly plate (``render.closeup_offset`` from its centre), seeing the bricks."""
    look = np.asarray(plate_centre, float) + (0.0, 0.0, float(rd["closeup_look_z"]))
    pos = np.asarray(plate_centre, float) + np.asarray(rd["closeup_offset"], float)
    return f'<camera name="target" pos="{_f(pos)}" xyaxes="{_look_at(pos, look)}" fovy="{rd["closeup_fovy"]}"/>'


def scene_xml(task: Task, profile: WorkspaceProfile | None = None, params: SimParams | None = None,
              spawn: str = INITIAL, plate_cells: set[tuple[int, int]] | None = None) -> str:
    """The MJCF of a task's scene.

    Args:
        task: The task; ``spawn`` picks which of its sections the bricks start in.
        profile: Workspace profile (plate poses, grid, gripper); default the shipped one.
        params: Simulation parameters; default ``wbm_gen/data/sim.yaml``.
        spawn: ``initial`` (bricks on the pick plates, to be assembled) or ``target`` (spawned assembled).
        plate_cells: Assembly-plate cells with collision studs (default: under the target, with the margin).

    Raises:
        UsageError: unknown ``spawn``.
        TaskError: ``initial`` on a task without ``initial_blocks``.
    """
    prof = profile or load_profile()
    prm = params or load_sim_params()
    if spawn not in (INITIAL, TARGET):
        raise UsageError(f"spawn must be {INITIAL!r} or {TARGET!r}, not {spawn!r}")
    bricks = task.initial_blocks if spawn == INITIAL else task.blocks
    if bricks is None:
        raise TaskError("the task has no initial_blocks (a solver-input file); spawn='target' or use ground truth",
                        file=task.path, path="$")
    s, c, gp, rd = prm.solver, prm.contact, prm.gripper, prm.render
    pg = prof.gripper
    stud = stud_mesh_vertices(prof.stud_radius, prof.stud_height, prm.brick["stud_chamfer"],
                              int(prm.brick["stud_segments"]))
    geos = {name: brick_geometry(bt.studs, prof, prm, name) for name, bt in prof.brick_types.items()}
    pt = float(prm.plate["thickness"])
    z0 = prof.assembly_z
    table_top = z0 - pt
    tx, ty, tz = prm.table["size"]
    ap = prof.assembly_plate
    acx, acy = (ap.xmin + ap.xmax) / 2, (ap.ymin + ap.ymax) / 2
    x = [f'<mujoco model="wbm:{os.path.basename(task.path or "task")}">',
         '<compiler angle="radian" autolimits="true"/>',
         f'<option timestep="{s["timestep"]}" cone="{s["cone"]}" impratio="{s["impratio"]}" '
         f'iterations="{s["iterations"]}" ls_iterations="{s["ls_iterations"]}" '
         f'noslip_iterations="{int(s.get("noslip_iterations", 0))}" gravity="{_f(s["gravity"])}" '
         f'integrator="implicitfast" sleep_tolerance="{s.get("sleep_tolerance", 1e-4)}">'
         f'<flag sleep="{"enable" if s.get("sleep") else "disable"}"/></option>',
         '<visual><global offwidth="1920" offheight="1080"/><quality shadowsize="2048"/></visual>',
         "<asset>",
         f'<mesh name="stud" vertex="{_f(stud.ravel())}"/>',
         "</asset>",
         "<default>",
         f'<geom condim="{c["condim"]}" solref="{_f(c["solref"])}" solimp="{_f(c["solimp"])}" '
         f'friction="{_f(c["friction"])}"/>',
         f'<default class="brick"><geom density="{prm.brick["density"]}"/></default>',
         '<default class="visual"><geom contype="0" conaffinity="0" group="1" mass="0"/></default>',
         # collision bits: 1 brick structure, 2 brick grip hull (pads only), 4 static world (pads and bricks)
         '<default class="hull"><geom contype="0" conaffinity="2" group="3" mass="0" rgba="0 0 0 0"/></default>',
         '<default class="static"><geom contype="5" conaffinity="1"/></default>',
         f'<default class="pad"><geom contype="2" conaffinity="4" priority="1" friction="{_f(gp["pad_friction"])}" solimp="{_f(gp["pad_solimp"])}" solref="{_f(gp["pad_solref"])}" '
         f'condim="{c["condim"]}" rgba="0.15 0.15 0.15 1"/></default>',
         "</default>",
         "<worldbody>",
         '<light name="sun" directional="true" pos="0 0 2" dir="-0.3 0.4 -1" diffuse="0.7 0.7 0.7" castshadow="false"/>',
         '<light name="fill" directional="true" pos="0 0 2" dir="0.3 -0.2 -1" diffuse="0.35 0.35 0.35" castshadow="false"/>',
         f'<camera name="external" pos="{_f(rd["camera_pos"])}" xyaxes="{_look_at(rd["camera_pos"], rd["camera_target"])}" '
         f'fovy="{rd["fovy"]}"/>',
         f'<camera name="top" pos="{acx:.4g} {acy:.4g} 0.9" xyaxes="1 0 0 0 1 0" fovy="35"/>',
         _closeup_camera(rd, (acx, acy, z0)),
         # a floor under the table, so a dropped brick lands instead of falling for ever
         f'<geom class="static" name="floor" type="plane" pos="0.3 0 {table_top - float(prm.table["floor_depth"]):.6g}" '
         f'size="{4 * tx:.6g} {4 * ty:.6g} 0.1" rgba="{_f(prm.table["floor_color"])}"/>',
         f'<geom class="static" name="table" type="box" pos="0.3 0 {table_top - tz:.6g}" size="{tx} {ty} {tz}" rgba="{_f(prm.table["color"])}"/>',
         f'<body name="assembly_plate" pos="{acx:.6g} {acy:.6g} {z0:.6g}">',
         f'<geom class="static" name="assembly_plate" type="box" pos="0 0 {-pt / 2:.6g}" size="{(ap.xmax - ap.xmin) / 2:.6g} '
         f'{(ap.ymax - ap.ymin) / 2:.6g} {pt / 2:.6g}" rgba="{_f(prm.plate["color"])}"/>']
    live = plate_cells if plate_cells is not None else _plate_cells(task, prof, int(prm.plate["collision_margin_studs"]))
    p = prof.stud_pitch
    ox, oy = prof.lattice_origin
    i0 = int(round((ap.xmin - ox) / p))
    j0 = int(round((ap.ymin - oy) / p))
    nx, ny = int(round((ap.xmax - ap.xmin) / p)), int(round((ap.ymax - ap.ymin) / p))
    rgba = _f(prm.plate["color"])
    for i in range(i0, i0 + nx):
        for j in range(j0, j0 + ny):
            cx, cy = cell_center((i, j), prof)
            cls = ' class="static"' if (i, j) in live else ' class="visual"'
            x.append(f'<geom{cls} type="mesh" mesh="stud" pos="{cx - acx:.6g} {cy - acy:.6g} 0" rgba="{rgba}"/>')
    x.append("</body>")
    for k, pl in enumerate(prof.pick_plates):
        h = (prof.pick_z - table_top) / 2
        x.append(f'<geom class="static" name="pick_plate{k}" type="box" pos="{(pl.xmin + pl.xmax) / 2:.6g} {(pl.ymin + pl.ymax) / 2:.6g} '
                 f'{table_top + h:.6g}" size="{(pl.xmax - pl.xmin) / 2:.6g} {(pl.ymax - pl.ymin) / 2:.6g} {h:.6g}" '
                 f'rgba="{_f(prm.pick_plate["color"])}"/>')
    for b in bricks:
        x.append(_brick_xml(b.name, b, prof, prm, geos[b.type]))
    # gripper: the hand origin is midway between the fingertips, at their lower end
    fl, ft, fw = float(gp["finger_length"]), pg.finger_thickness, pg.finger_width
    half = pg.max_opening / 2
    home = (acx + 0.25, acy - 0.2, 0.35)
    palm = float(gp["palm_height"])
    # the mocap weld drags a light flange; the hand hangs from it through the wrist force/torque sensor
    # (a child body without a joint), so the sensor reads what the flange transmits: the hand's weight,
    # a held brick, and every contact on the hand or fingers
    x += [f'<body name="hand_target" mocap="true" pos="{_f(home)}"/>',
          f'<body name="flange" pos="{_f(home)}" gravcomp="1">',
          '<freejoint name="hand"/>',
          f'<inertial pos="0 0 {fl + palm:.6g}" mass="{gp["flange_mass"]}" diaginertia="1e-5 1e-5 1e-5"/>',
          '<body name="hand" gravcomp="1">',
          f'<site name="wrist" pos="0 0 {fl + palm:.6g}" size="0.005"/>',
          f'<inertial pos="0 0 {fl + palm / 2:.6g}" mass="{gp["hand_mass"]}" diaginertia="0.003 0.003 0.002"/>',
          f'<geom name="palm" type="box" pos="0 0 {fl + palm / 2:.6g}" size="{half + ft:.6g} {fw:.6g} {palm / 2:.6g}" '
          f'rgba="0.92 0.92 0.92 1" mass="0"/>',
          f'<camera name="wrist" pos="0 {-fw - 0.01:.6g} {fl + palm:.6g}" xyaxes="1 0 0 0 1 0" fovy="70"/>']
    for side, sign in (("left", -1), ("right", 1)):
        x += [f'<body name="finger_{side}" gravcomp="1">',
              f'<joint name="finger_{side}" type="slide" axis="{sign} 0 0" range="0 {half:.6g}" '
              f'damping="{gp["finger_damping"]}" armature="{gp["finger_armature"]}"/>',
              f'<geom class="pad" name="pad_{side}" type="box" pos="{sign * ft / 2:.6g} 0 {fl / 2:.6g}" '
              f'size="{ft / 2:.6g} {fw / 2:.6g} {fl / 2:.6g}" mass="{gp["finger_mass"]}"/>',
              "</body>"]
    x += ["</body>", "</body>", "</worldbody>",
          '<contact><exclude body1="finger_left" body2="finger_right"/></contact>',
          f'<equality><weld name="hand_weld" body1="hand_target" body2="flange" solref="{_f(gp["weld_solref"])}"/></equality>',
          '<sensor><force name="wrist_force" site="wrist"/><torque name="wrist_torque" site="wrist"/></sensor>',
          "<actuator>"]
    for side in ("left", "right"):
        x.append(f'<position name="finger_{side}" joint="finger_{side}" kp="{gp["finger_kp"]}" '
                 f'ctrlrange="0 {half:.6g}" forcerange="{-2 * float(gp["grip_force"]):.6g} {2 * float(gp["grip_force"]):.6g}"/>')
    x += ["</actuator>", "</mujoco>"]
    return "\n".join(x)


#: Bodies of the idealised hand (the mocap-welded palm and its two fingers).
HAND_BODIES = ("hand", "finger_left", "finger_right")


@dataclass
class Scene:
    """A compiled scene and its state, with brick and gripper handles.

    Attributes:
        task: The task.
        profile: Workspace profile.
        params: Simulation parameters.
        model: ``mujoco.MjModel``.
        data: ``mujoco.MjData``.
        bricks: Brick name -> body id.
        spawn: Which section the bricks started in.
    """

    task: Task
    profile: WorkspaceProfile
    params: SimParams
    model: object
    data: object
    bricks: dict[str, int]
    spawn: str
    xml: str = field(repr=False, default="")

    @property
    def time(self) -> float:
        """Simulated time (s)."""
        return float(self.data.time)

    def step(self, n: int = 1) -> None:
        """Advance the physics by ``n`` timesteps."""
        import_mujoco().mj_step(self.model, self.data, nstep=n)

    def run_for(self, seconds: float) -> None:
        """Advance the physics by ``seconds`` of simulated time."""
        self.step(max(1, int(round(seconds / self.model.opt.timestep))))

    def brick_pose(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """Position (m, footprint centre / bottom face) and quaternion (w, x, y, z) of a brick."""
        bid = self.bricks[name]
        return self.data.xpos[bid].copy(), self.data.xquat[bid].copy()

    def brick_observed(self, name: str) -> Brick:
        """A brick as observed: its task entry with the simulated pose, rotation as (roll, pitch, yaw) degrees."""
        pos, q = self.brick_pose(name)
        rpy = quat_to_rpy(q)
        src = {b.name: b for b in (self.task.initial_blocks if self.spawn == INITIAL else self.task.blocks)}[name]
        return Brick(src.name, src.type, src.color, tuple(round(float(v), 6) for v in pos),
                     tuple(round(float(v), 4) for v in rpy))

    def warnings(self) -> dict[str, int]:
        """MuJoCo warnings raised so far, lower-case name without ``mjWARN_`` -> count (empty when none).

        ``bad_qacc`` means the physics diverged and MuJoCo reset the state: a run with it is not evidence.
        """
        mj = import_mujoco()
        out = {}
        for name, w in mj.mjtWarning.__members__.items():
            if name == "mjNWARNING":
                continue
            n = int(self.data.warning[int(w)].number)
            if n:
                out[name.removeprefix("mjWARN_").lower()] = n
        return out

    def robot_body_ids(self) -> list[int]:
        """Body ids of the robot: the idealised hand and its fingers (a Panda scene overrides this)."""
        return [self.model.body(n).id for n in HAND_BODIES]

    def hand_touches(self) -> list[str]:
        """Brick names in contact with the robot now (for ``robot_contact``)."""
        m, d = self.model, self.data
        robot = set(self.robot_body_ids())
        inv = {v: k for k, v in self.bricks.items()}
        out = set()
        for k in range(d.ncon):
            b1, b2 = int(m.geom_bodyid[d.contact[k].geom1]), int(m.geom_bodyid[d.contact[k].geom2])
            if b1 in robot and b2 in inv:
                out.add(inv[b2])
            elif b2 in robot and b1 in inv:
                out.add(inv[b1])
        return sorted(out)


def build_scene(task: Task, profile: WorkspaceProfile | None = None, params: SimParams | None = None,
                spawn: str = INITIAL, plate_cells: set[tuple[int, int]] | None = None) -> Scene:
    """Compile a task's scene (see :func:`scene_xml`) and return it with fresh state.

    Example:
        >>> scene = build_scene(load_task("ground_truth/tier1/task_001.yaml"))  # doctest: +SKIP
        >>> scene.run_for(1.0); scene.brick_observed("4x2_brick_1").pos      # doctest: +SKIP
    """
    mj = import_mujoco()
    prof = profile or load_profile()
    prm = params or load_sim_params()
    xml = scene_xml(task, prof, prm, spawn, plate_cells)
    model = mj.MjModel.from_xml_string(xml)
    data = mj.MjData(model)
    mj.mj_forward(model, data)
    bricks = task.initial_blocks if spawn == INITIAL else task.blocks
    ids = {b.name: model.body(f"brick:{b.name}").id for b in bricks}
    return Scene(task, prof, prm, model, data, ids, spawn, xml)
