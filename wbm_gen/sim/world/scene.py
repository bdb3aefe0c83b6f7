"""A task's compiled scene: the world of :mod:`.compose` with a robot attached, its state and brick handles."""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from ...model.profile import WorkspaceProfile, load_profile
from ...model.rotation import quat_to_rpy
from ...model.task import Brick, Task
from .common import import_mujoco
from .compose import INITIAL, TARGET, compose_world, spawned_bricks
from .params import SimParams, load_sim_params

__all__ = ["INITIAL", "TARGET", "Scene", "build_scene", "import_mujoco", "scene_type"]



@dataclass
class Scene:
    """A compiled scene and its state, with brick and robot handles.

    A robot's subclass attaches the robot to the world's spec (:meth:`attach_robot`), puts it in its
    start pose (:meth:`start`) and names its bodies (:meth:`robot_body_ids`).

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

    @classmethod
    def attach_robot(cls, spec: Any, profile: WorkspaceProfile, params: SimParams) -> None:
        """Add the robot (bodies, actuators, sensors, contact rules) to a world's spec, before it is compiled."""
        raise NotImplementedError(f"{cls.__name__} holds no robot")

    def start(self) -> None:
        """Put the robot in its start pose (called once on the compiled scene, before ``mj_forward``)."""

    def robot_body_ids(self) -> list[int]:
        """Body ids of the robot (the bodies a brick touching counts as a robot contact)."""
        raise NotImplementedError(f"{type(self).__name__} holds no robot")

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
        src = {b.name: b for b in spawned_bricks(self.task, self.spawn)}[name]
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

    def held_bricks(self) -> list[str]:
        """Brick names in the robot's grip now: touched by two of its bodies at once (the two fingers)."""
        m, d = self.model, self.data
        robot = set(self.robot_body_ids())
        inv = {v: k for k, v in self.bricks.items()}
        touching: dict[str, set[int]] = {}
        for k in range(d.ncon):
            b1, b2 = int(m.geom_bodyid[d.contact[k].geom1]), int(m.geom_bodyid[d.contact[k].geom2])
            if b1 in robot and b2 in inv:
                touching.setdefault(inv[b2], set()).add(b1)
            elif b2 in robot and b1 in inv:
                touching.setdefault(inv[b1], set()).add(b2)
        return sorted(n for n, bodies in touching.items() if len(bodies) >= 2)


def scene_type(robot: str | type[Scene]) -> type[Scene]:
    """The :class:`Scene` subclass of a robot named in the robots' registry (:data:`wbm_gen.sim.robots.ROBOTS`; a
    class is returned as it is).

    Raises:
        UsageError: an unknown robot name.
    """
    if isinstance(robot, type):
        return robot
    from ..robots import robot_entry  # the registry sits above the world: asked for by name only

    module, name = robot_entry(robot).scene.split(":")
    return getattr(importlib.import_module(f"..robots.{module}", __package__), name)


def build_scene(task: Task, profile: WorkspaceProfile | None = None, params: SimParams | None = None,
                spawn: str = INITIAL, plate_cells: set[tuple[int, int]] | None = None,
                robot: str | type[Scene] = "hand", edit: Callable[[Any], None] | None = None) -> Scene:
    """Compose a task's world (:func:`.compose.compose_world`), attach ``robot``, compile; fresh state.

    Args:
        task, spawn, plate_cells: As for :func:`.compose.compose_world`.
        profile: Workspace profile; default the shipped one.
        params: Simulation parameters; default ``wbm_gen/data/sim.yaml``.
        robot: ``hand`` (the idealised mocap hand), ``panda`` (the Franka Panda), or a :class:`Scene` subclass.
        edit: Called with the composed ``MjSpec`` just before it is compiled (e.g. to add cameras).

    Returns:
        The robot's :class:`Scene` (``robot="panda"``: a :class:`..robots.panda_model.PandaScene`).

    Raises:
        UsageError: an unknown robot, or as :func:`.compose.compose_world`. TaskError: as
        :func:`.compose.compose_world`.

    Example:
        >>> scene = build_scene(load_task("ground_truth/tier1/task_001.yaml"))  # doctest: +SKIP
        >>> scene.run_for(1.0); scene.brick_observed("4x2_brick_1").pos      # doctest: +SKIP
    """
    mj = import_mujoco()
    prof = profile or load_profile()
    prm = params or load_sim_params()
    cls = scene_type(robot)
    spec = compose_world(task, prof, prm, spawn, plate_cells)
    cls.attach_robot(spec, prof, prm)
    if edit is not None:
        edit(spec)
    model = spec.compile()
    data = mj.MjData(model)
    ids = {b.name: model.body(f"brick:{b.name}").id for b in spawned_bricks(task, spawn)}
    scene = cls(task, prof, prm, model, data, ids, spawn)
    scene.start()
    mj.mj_forward(model, data)
    return scene
