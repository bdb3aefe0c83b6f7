"""The Panda's task scene: the task's world with the Franka Panda attached at the profile's base.

The scene is composed with ``mujoco.MjSpec``: the task's bricks, plates and table come from
:func:`..world.scene.scene_xml` (so they are exactly the hand scene's), the idealised hand and everything
that belongs to it (its mocap target, weld, finger actuators, wrist sensors, finger exclude) is
removed, and the Panda of :mod:`.kinematics` is attached at the profile's base with
:func:`.kinematics.attach_panda`. Two things of the Panda are set to the hand's tuned values, so a grip
behaves the same on both: its finger collision geoms are pads (they touch a brick's solid grip hull,
not its thin walls; the scene's ``pad`` contact parameters, ``gripper.pad_*``), and its finger
servos are the hand's spring grip (``gripper.finger_kp``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Sequence


from ...model.profile import WorkspaceProfile, load_profile
from ...model.task import Task
from ..world.params import SimParams, load_sim_params
from .kinematics import ARM_JOINTS, FINGERTIP_Z, PREFIX, Robot, attach_panda, mount, robot_from_model
from ..world.scene import INITIAL, Scene, import_mujoco, scene_xml

#: What the idealised hand adds to a scene (bodies under the world, then the rest by name).
_HAND_BODIES = ("hand_target", "flange", "hand")
_HAND_ACTUATORS = ("finger_left", "finger_right")
_HAND_SENSORS = ("wrist_force", "wrist_torque")
#: Collision bits of the scene's pad class (scene.py): a pad touches brick grip hulls (2) and the static world (4).
_PAD_CONTYPE, _PAD_CONAFFINITY = 2, 4
#: Where the finger bodies sit on link 7 (chain.xml: pos 0 0 0.1654).
_FINGER_ROOT_Z = 0.1654


@dataclass
class PandaScene(Scene):
    """A :class:`.scene.Scene` whose robot is the Panda.

    Attributes:
        robot: Handles of the Panda in this scene's model.
    """

    robot: Robot | None = field(default=None, repr=False)
    _robot_bodies: list[int] | None = field(default=None, init=False, repr=False, compare=False)

    def robot_body_ids(self) -> list[int]:
        """Body ids of the arm, the hand and its fingers (every body the Panda attached)."""
        # found by name once per scene: the environment asks at every step whether the robot touches a brick
        if self._robot_bodies is None:
            m = self.model
            self._robot_bodies = [i for i in range(m.nbody) if m.body(i).name.startswith(PREFIX)]
        return list(self._robot_bodies)


def _remove_hand(spec: Any) -> None:
    """Delete the idealised hand from a scene spec (whichever of its layouts the scene has)."""
    for name in _HAND_BODIES:
        body = spec.body(name)
        if body is not None and body.parent is not None and body.parent.name == "world":
            spec.delete(body)
    for eq in list(spec.equalities):
        spec.delete(eq)
    for ex in list(spec.excludes):
        spec.delete(ex)
    for act in list(spec.actuators):
        if act.name in _HAND_ACTUATORS:
            spec.delete(act)
    for sen in list(spec.sensors):
        if sen.name in _HAND_SENSORS:
            spec.delete(sen)


def _pad_fingers(spec: Any, profile: WorkspaceProfile, params: SimParams) -> None:
    """Give the Panda's fingers the hand's flat fingertip pads and its spring grip.

    The package's finger collision is a stack of capsules: they touch a brick along a line, about
    which a held brick pivots when it is pressed onto studs (measured: 2.4 deg of tilt, 1.9 mm high on
    tier1/task_001). A Franka fingertip is a flat rubber pad; each finger gets a box pad of the
    profile's finger width and thickness along the finger's length (``gripper.finger_length``), its
    inner face on the closing plane at zero opening and its lower end at the fingertip site, with the
    scene's pad contact (``gripper.pad_*``). The capsules keep colliding with the static world only.
    """
    gp, c, pg = params.gripper, params.contact, profile.gripper
    length = float(gp["finger_length"])
    for side, sign in (("leftfinger", 1.0), ("rightfinger", -1.0)):
        body = spec.body(f"{PREFIX}panda0_{side}")
        for g in body.geoms:
            if g.contype or g.conaffinity:
                g.contype, g.conaffinity = 0, _PAD_CONAFFINITY
        # finger frame: the finger slides along +-y (left +y opens), the fingertips end at z = FINGERTIP_Z - 0.1654
        tip = FINGERTIP_Z - _FINGER_ROOT_Z
        body.add_geom(name=f"pad_{side}", type=import_mujoco().mjtGeom.mjGEOM_BOX,
                      pos=[0.0, sign * pg.finger_thickness / 2, tip - length / 2],
                      size=[pg.finger_width / 2, pg.finger_thickness / 2, length / 2],
                      contype=_PAD_CONTYPE, conaffinity=_PAD_CONAFFINITY, priority=1,
                      friction=list(gp["pad_friction"]), solimp=list(gp["pad_solimp"]), solref=list(gp["pad_solref"]),
                      condim=int(c["condim"]), mass=0.0, group=3, rgba=[0.15, 0.15, 0.15, 1.0],
                      # not the finger class's 1 mm margin: it holds a pad 0.5 mm off the brick (measured:
                      # the fingers stopped 1.1 mm wider than the brick)
                      margin=0.0, gap=0.0)
    kp = float(gp["finger_kp"])
    for act in spec.actuators:
        if act.target in (f"{PREFIX}finger_left", f"{PREFIX}finger_right"):
            act.gainprm[0] = kp
            act.biasprm[1] = -kp


def _stiffen_arm(spec: Any, robot_arm_joints: Sequence[str], params: SimParams) -> None:
    """Set the arm's position servos to ``controller.servo_kp`` (Nm/rad per joint; the torque limits stay the datasheet's).

    The package's servos (870 / 120 Nm/rad) let a 30 N push on the hand move it 15-26 mm, sideways too: a
    press through the grip slid the hand along the brick and left it on the stud tops.
    """
    gains = [float(v) for v in params.controller["servo_kp"]]
    by_joint = dict(zip(robot_arm_joints, gains))
    for act in spec.actuators:
        kp = by_joint.get(act.target)
        if kp is not None:
            act.gainprm[0] = kp
            act.biasprm[1] = -kp


def build_panda_scene(task: Task, profile: WorkspaceProfile | None = None, params: SimParams | None = None,
                      spawn: str = INITIAL, plate_cells: set[tuple[int, int]] | None = None,
                      edit: Callable[[Any], None] | None = None) -> PandaScene:
    """Compile a task's scene with the Panda at the profile's base, arm in its ready pose, fingers open.

    Args:
        task, profile, params, spawn, plate_cells: As for :func:`.scene.build_scene`.
        edit: Called with the composed ``MjSpec`` just before it is compiled (e.g. to add cameras).

    Raises:
        UsageError / TaskError: as :func:`.scene.scene_xml`. SimError: the Panda's assets are missing.
        ProfileError: the profile has no ``robot`` section.
    """
    mj = import_mujoco()
    prof = profile or load_profile()
    prm = params or load_sim_params()
    base = mount(prof)
    spec = mj.MjSpec.from_string(scene_xml(task, prof, prm, spawn, plate_cells))
    _remove_hand(spec)
    attach_panda(spec, base)
    _pad_fingers(spec, prof, prm)
    _stiffen_arm(spec, [PREFIX + n for n in ARM_JOINTS], prm)
    if edit is not None:
        edit(spec)
    model = spec.compile()
    data = mj.MjData(model)
    robot = robot_from_model(model, base)
    for n in robot.arm_joints + robot.finger_joints:
        a = model.joint(n).qposadr[0]
        data.qpos[a] = robot.home[a]
    mj.mj_forward(model, data)
    bricks = task.initial_blocks if spawn == INITIAL else task.blocks
    ids = {b.name: model.body(f"brick:{b.name}").id for b in bricks}
    return PandaScene(task, prof, prm, model, data, ids, spawn, "", robot)
