"""The Panda's task scene: the task's world with the Franka Panda attached at the profile's base."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

from ...model.profile import WorkspaceProfile
from ...model.task import Task
from ..world.common import STATIC, import_mujoco, pad_geom
from ..world.params import SimParams
from ..world.scene import INITIAL, Scene, build_scene
from .kinematics import FINGERTIP_Z, PREFIX, Kinematics, attach_panda, mount, robot_from_model

#: Where the finger bodies sit on link 7 (chain.xml: pos 0 0 0.1654).
_FINGER_ROOT_Z = 0.1654


@dataclass
class PandaScene(Scene):
    """A :class:`..world.scene.Scene` whose robot is the Panda, arm in its ready pose, fingers open.

    Attributes:
        robot: Handles of the Panda in this scene's model.
    """

    robot: Kinematics | None = field(default=None, repr=False)
    _robot_bodies: list[int] | None = field(default=None, init=False, repr=False, compare=False)

    @classmethod
    def attach_robot(cls, spec: Any, profile: WorkspaceProfile, params: SimParams) -> None:
        """Attach the Panda of :mod:`.kinematics` (a real Franka's drives, :mod:`.drives`) at the profile's base and pad its fingers.

        Two things of the Panda are set to the idealised hand's tuned values, so a grip behaves the same on
        both: its finger collision geoms are pads (they touch a brick's solid grip hull, not its thin walls),
        and its finger servos are the hand's spring grip (``gripper.finger_kp``).

        Raises:
            SimError: the Panda's assets are missing. ProfileError: the profile has no ``robot`` section.
        """
        attach_panda(spec, mount(profile), params)
        _pad_fingers(spec, profile, params)

    def start(self) -> None:
        """Find the Panda's handles (:attr:`robot`) and set its joints to the ready pose, fingers open."""
        self.robot = robot = robot_from_model(self.model, mount(self.profile))
        for n in robot.arm_joints + robot.finger_joints:
            a = self.model.joint(n).qposadr[0]
            self.data.qpos[a] = robot.home[a]

    def robot_body_ids(self) -> list[int]:
        """Body ids of the arm, the hand and its fingers (every body the Panda attached)."""
        # found by name once per scene: the environment asks at every step whether the robot touches a brick
        if self._robot_bodies is None:
            m = self.model
            self._robot_bodies = [i for i in range(m.nbody) if m.body(i).name.startswith(PREFIX)]
        return list(self._robot_bodies)


def _pad_fingers(spec: Any, profile: WorkspaceProfile, params: SimParams) -> None:
    """Give the Panda's fingers the hand's flat fingertip pads and its spring grip.

    The package's finger collision is a stack of capsules: they touch a brick along a line, about
    which a held brick pivots when it is pressed onto studs (measured: 2.4 deg of tilt, 1.9 mm high on
    tier1/task_001). A Franka fingertip is a flat rubber pad; each finger gets a box pad of the
    profile's finger width and thickness along the finger's length (``gripper.finger_length``), its
    inner face on the closing plane at zero opening and its lower end at the fingertip site, with the
    world's pad contact (:func:`..world.common.pad_geom`). The capsules keep colliding with the static world only.
    """
    gp, pg = params.gripper, profile.gripper
    length = float(gp["finger_length"])
    for side, sign in (("leftfinger", 1.0), ("rightfinger", -1.0)):
        body = spec.body(f"{PREFIX}panda0_{side}")
        for g in body.geoms:
            if g.contype or g.conaffinity:
                g.contype, g.conaffinity = 0, STATIC
        # finger frame: the finger slides along +-y (left +y opens), the fingertips end at z = FINGERTIP_Z - 0.1654
        tip = FINGERTIP_Z - _FINGER_ROOT_Z
        body.add_geom(name=f"pad_{side}", type=import_mujoco().mjtGeom.mjGEOM_BOX,
                      pos=[0.0, sign * pg.finger_thickness / 2, tip - length / 2],
                      size=[pg.finger_width / 2, pg.finger_thickness / 2, length / 2], **pad_geom(params),
                      mass=0.0, group=3,
                      # not the finger class's 1 mm margin: it holds a pad 0.5 mm off the brick (measured:
                      # the fingers stopped 1.1 mm wider than the brick)
                      margin=0.0, gap=0.0)
    kp = float(gp["finger_kp"])
    for act in spec.actuators:
        if act.target in (f"{PREFIX}finger_left", f"{PREFIX}finger_right"):
            act.gainprm[0] = kp
            act.biasprm[1] = -kp


def build_panda_scene(task: Task, profile: WorkspaceProfile | None = None, params: SimParams | None = None,
                      spawn: str = INITIAL, plate_cells: set[tuple[int, int]] | None = None,
                      edit: Callable[[Any], None] | None = None) -> PandaScene:
    """Compile a task's scene with the Panda at the profile's base: :func:`..world.scene.build_scene` with ``robot="panda"``.

    Raises:
        UsageError / TaskError: as :func:`..world.compose.compose_world`. SimError: the Panda's assets are
        missing. ProfileError: the profile has no ``robot`` section.
    """
    return build_scene(task, profile, params, spawn, plate_cells, robot=PandaScene, edit=edit)
