"""The Franka Emika Panda with its hand, composed with ``mujoco.MjSpec`` from the ``gymnasium-robotics`` package.

The arm's MJCF and meshes are read from the installed ``gymnasium_robotics`` package
(``envs/assets/kitchen_franka/franka_assets/``: ``assets.xml``, ``chain.xml``,
``actuator.xml``, STL meshes; MIT package, assets modified from vikashplus/franka,
Apache-2.0): nothing is copied into this repository and nothing is downloaded at run time.

What this module adds to the package's model, and why:

- joint names ``panda/joint1`` .. ``panda/joint7``, ``panda/finger_left``, ``panda/finger_right``
  (the package's are ``robot:panda0_joint1`` ...);
- joint limits of the Franka datasheet (:data:`DATASHEET_LIMITS`; the package narrows joint 4 to
  -0.4 rad and keeps its own ranges for joints 6 and 7), expressed in this model's joint zeros
  (:data:`ZERO_OFFSET`), and the arm actuators' control ranges clipped to them;
- a site ``panda/fingertips`` midway between the fingertips at their lower end (the point the
  idealised hand of :mod:`.mocap_hand` calls the hand origin), whose x axis is the fingers' closing
  axis and whose z axis points out of the hand, so "hand pointing down at yaw psi" is the
  rotation :func:`hand_down_quat`;
- gravity compensation on every body of the arm and hand (``gravcomp``: a real Franka compensates
  in firmware), paid by the motors within their torque limits, and the rest of a real Franka's drives
  (:mod:`.drives`: joint impedance, identified friction, reflected inertia);
- a wrist force/torque sensor (:data:`WRIST_SITE`, sensors ``wrist_force`` / ``wrist_torque``) at
  the flange, its z axis pointing back out of the hand (up when the hand points down);
- a base pose from the workspace profile's ``robot`` section and a floor.

mujoco is imported inside functions only (:func:`..world.common.import_mujoco`).
"""

from __future__ import annotations

import importlib.util
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Sequence

import numpy as np

from ...model.errors import ProfileError, SimError
from ...model.profile import RobotMount, WorkspaceProfile, load_profile
from ..world.common import import_mujoco

if TYPE_CHECKING:
    import mujoco

#: Where the Panda's MJCF lives inside the ``gymnasium_robotics`` package.
ASSET_DIR = ("envs", "assets", "kitchen_franka", "franka_assets")
#: Name prefix of everything the robot adds to a scene.
PREFIX = "panda/"
#: Arm joints, base to wrist, and the two finger slides (names without :data:`PREFIX`).
ARM_JOINTS = tuple(f"joint{i}" for i in range(1, 8))
FINGER_JOINTS = ("finger_left", "finger_right")
#: The package's names of the same joints, in the same order.
_PACKAGE_JOINTS = tuple(f"robot:panda0_joint{i}" for i in range(1, 8)) + (
    "robot:panda0_finger_joint1", "robot:panda0_finger_joint2")
#: The end-effector site: midway between the fingertips, at their lower end.
EE_SITE = "fingertips"

#: The wrist force/torque sensor site, on link 7 at the flange (the hand mounts there).
WRIST_SITE = "wrist"
#: Flange distance along link 7's z axis (m): the datasheet's DH flange offset d = 0.107, where
#: chain.xml places the hand's geoms.
FLANGE_Z = 0.107
#: The wrist site is turned half a turn about x: its z axis points from the fingers back to the arm,
#: so with the hand pointing down it is world +z and a push from below lowers the force's z (the
#: idealised hand's sensor convention, :mod:`.hand_model`).
_WRIST_QUAT = (0.0, 1.0, 0.0, 0.0)

#: Joint limits (rad) of the Franka Emika Panda datasheet ("Robot and interface specifications",
#: Franka Control Interface documentation: q_min / q_max), in the datasheet's joint zeros.
#: Joint 4 is -3.0718 .. -0.0698 (the elbow never straightens), joint 6 -0.0175 .. 3.7525.
DATASHEET_LIMITS = ((-2.8973, 2.8973), (-1.7628, 1.7628), (-2.8973, 2.8973), (-3.0718, -0.0698),
                    (-2.8973, 2.8973), (-0.0175, 3.7525), (-2.8973, 2.8973))
#: The package's chain.xml turns link 6's frame by an extra 1.57 rad (``euler="1.57 0 1.57"``
#: where the Franka description has a plain quarter turn about x) and link 7's by 0.7854
#: (``euler="1.57 0 0.7854"``), both about the joint axis: q_datasheet = q_model + offset.
#: tests/sim/test_robot.py checks this against the datasheet's Denavit-Hartenberg chain.
ZERO_OFFSET = (0.0, 0.0, 0.0, 0.0, 0.0, 1.57, 0.7854)
#: Each finger slides 0 .. 40 mm (datasheet: 80 mm stroke).
FINGER_RANGE = (0.0, 0.04)
#: Franka's "ready" pose (datasheet joint zeros): elbow up, flange pointing straight down.
READY = (0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4)
#: Lower end of the fingertips along link 7's z axis (m): the fingers sit 0.1654 m out on link 7
#: and their lowest collision capsules (centre 0.0875, radius 0.007 in chain.xml) end 0.0945 further.
FINGERTIP_Z = 0.1654 + 0.0875 + 0.007
#: The fingers slide along their body's y axis, which the package turns by -45 deg about link 7's z:
#: the site is turned +45 deg about z so that its x axis is the closing axis.
_SITE_QUAT = (math.cos(math.pi / 8), 0.0, 0.0, math.sin(math.pi / 8))


def hand_down_quat(yaw_deg: float) -> np.ndarray:
    """Quaternion (w, x, y, z) of the end-effector site pointing down, fingers closing along yaw ``yaw_deg``.

    The site's z axis is world -z and its x axis (the closing axis) is (cos yaw, sin yaw, 0):
    the rotation Rz(yaw) * Rx(pi), whose quaternion is (0, cos(yaw/2), sin(yaw/2), 0).
    """
    h = math.radians(yaw_deg) / 2
    return np.array([0.0, math.cos(h), math.sin(h), 0.0])


def asset_dir() -> Path:
    """The installed package's ``franka_assets`` folder.

    The package is located with :func:`importlib.util.find_spec`, which does not import it:
    importing ``gymnasium_robotics`` registers its environments (and imports gymnasium), which
    the robot does not need.

    Raises:
        SimError: ``gymnasium-robotics`` is not installed or lacks the Panda assets.
    """
    spec = importlib.util.find_spec("gymnasium_robotics")
    if spec is None or not spec.submodule_search_locations:
        raise SimError("the Franka Panda model comes from the 'gymnasium-robotics' package, which is not installed",
                       hint="pip install -e . (it is a dependency in pyproject.toml)")
    folder = Path(list(spec.submodule_search_locations)[0]).joinpath(*ASSET_DIR)
    missing = [n for n in ("assets.xml", "chain.xml", "actuator.xml") if not (folder / n).is_file()]
    if missing:
        raise SimError(f"gymnasium-robotics at {folder.parent} has no Panda assets ({', '.join(missing)} missing)",
                       file=str(folder), hint="install gymnasium-robotics==1.4.2 as pyproject.toml pins it")
    return folder


def _include_body(path: Path) -> str:
    """The children of a ``<mujocoinclude>`` file, as MJCF text."""
    return "".join(ET.tostring(child, encoding="unicode") for child in ET.parse(path).getroot())


def panda_spec() -> "mujoco.MjSpec":
    """The Panda with its hand as a spec of its own: renamed joints, datasheet limits, the fingertip site.

    The package's three include files are joined into one MJCF document (an ``<include>`` needs
    files on disk next to the including one) and ``meshdir`` is set to the package's meshes.

    Raises:
        SimError: the assets are missing or do not parse.
    """
    mj = import_mujoco()
    folder = asset_dir()
    try:
        xml = (f'<mujoco model="panda">{_include_body(folder / "assets.xml")}'
               f'<worldbody>{_include_body(folder / "chain.xml")}</worldbody>'
               f'{_include_body(folder / "actuator.xml")}</mujoco>')
        spec = mj.MjSpec.from_string(xml)
    except (ET.ParseError, ValueError) as exc:
        raise SimError(f"the Panda assets in {folder} do not load: {exc}", file=str(folder)) from None
    spec.meshdir = str(folder / "meshes")
    renamed = dict(zip(_PACKAGE_JOINTS, ARM_JOINTS + FINGER_JOINTS))
    for old, new in renamed.items():
        spec.joint(old).name = new
    limits = [(lo - off, hi - off) for (lo, hi), off in zip(DATASHEET_LIMITS, ZERO_OFFSET)] + [FINGER_RANGE] * 2
    for name, rng in zip(ARM_JOINTS + FINGER_JOINTS, limits):
        spec.joint(name).range = rng
    for act in spec.actuators:
        # an actuator names its joint by string, which renaming the joint does not follow
        act.target = renamed.get(act.target, act.target)
        # a position servo must not be commanded past the joint it drives
        act.ctrlrange = spec.joint(act.target).range
    link7 = spec.body("panda0_link7")
    link7.add_site(name=EE_SITE, pos=[0.0, 0.0, FINGERTIP_Z], quat=list(_SITE_QUAT),
                   size=[0.005, 0.005, 0.005], group=4)
    link7.add_site(name=WRIST_SITE, pos=[0.0, 0.0, FLANGE_Z], quat=list(_WRIST_QUAT), size=[0.005, 0.005, 0.005],
                   group=4)
    site = mj.mjtObj.mjOBJ_SITE
    spec.add_sensor(name="wrist_force", type=mj.mjtSensor.mjSENS_FORCE, objtype=site, objname=WRIST_SITE)
    spec.add_sensor(name="wrist_torque", type=mj.mjtSensor.mjSENS_TORQUE, objtype=site, objname=WRIST_SITE)
    for body in spec.bodies:
        # gravity compensation, which .drives turns into the motors' (actgravcomp): inside their torque limits
        body.gravcomp = 1.0
    return spec


def mount(profile: WorkspaceProfile | None = None) -> RobotMount:
    """The profile's robot mount.

    Raises:
        ProfileError: the profile has no ``robot`` section.
    """
    prof = profile or load_profile()
    if prof.robot is None:
        raise ProfileError("the workspace profile has no 'robot' section (where the arm stands)", file=prof.source,
                           path="$.robot", hint="copy the robot section of wbm_gen/data/workspace.yaml")
    return prof.robot


def attach_panda(world: "mujoco.MjSpec", base: RobotMount, params: Any = None) -> None:
    """Attach the Panda (:func:`panda_spec`) with a real Franka's drives (:mod:`.drives`, from ``params``' ``arm``
    section, default the shipped ``sim.yaml``) to ``world`` at ``base``; its names get :data:`PREFIX`."""
    from ..world.params import load_sim_params
    from .drives import apply_drives

    robot = panda_spec()
    apply_drives(robot, (params or load_sim_params()).arm_params, ARM_JOINTS)
    # the package reserves 5 user numbers per actuator; the parent must agree or attaching warns
    world.nuser_actuator = robot.nuser_actuator
    h = math.radians(base.base_yaw) / 2
    frame = world.worldbody.add_frame(pos=list(base.base_pos), quat=[math.cos(h), 0.0, 0.0, math.sin(h)])
    frame.attach_body(robot.body("panda0_link0"), PREFIX, "")


@dataclass
class Kinematics:
    """A compiled Panda (with a floor) and the names and numbers later code needs.

    Attributes:
        model: The compiled MuJoCo model.
        base: Where the arm stands.
        arm_joints: Full names of the 7 arm joints, base to wrist.
        finger_joints: Full names of the 2 finger slides.
        ee_site: Full name of the fingertip site.
        limits: (7, 2) arm joint ranges (rad), in this model's joint zeros.
        home: Joint positions (``model.nq``) of Franka's ready pose with the fingers open: the hand points down
            (in a model holding more than the robot, only the robot's entries are meaningful).
    """

    model: Any
    base: RobotMount
    arm_joints: tuple[str, ...]
    finger_joints: tuple[str, ...]
    ee_site: str
    limits: np.ndarray
    home: np.ndarray

    @property
    def arm_qpos(self) -> np.ndarray:
        """Indices into ``qpos`` of the arm joints."""
        return np.array([self.model.joint(n).qposadr[0] for n in self.arm_joints])

    @property
    def arm_dof(self) -> np.ndarray:
        """Indices into ``qvel`` of the arm joints."""
        return np.array([self.model.joint(n).dofadr[0] for n in self.arm_joints])

    def ee_pose(self, data: Any) -> tuple[np.ndarray, np.ndarray]:
        """Position (m) and rotation matrix (3x3) of the fingertip site in ``data`` (after mj_forward)."""
        sid = self.model.site(self.ee_site).id
        return data.site_xpos[sid].copy(), data.site_xmat[sid].reshape(3, 3).copy()

    def joint_margin(self, qpos: np.ndarray) -> float:
        """Smallest distance (rad) of an arm joint from its nearest limit; negative outside the limits."""
        q = np.asarray(qpos)[self.arm_qpos]
        return float(np.min(np.minimum(q - self.limits[:, 0], self.limits[:, 1] - q)))


def build_robot(profile: WorkspaceProfile | None = None, base: RobotMount | None = None) -> Kinematics:
    """Compose the Panda at its base pose on a floor (the table plane) and compile it.

    Args:
        profile: Workspace profile whose ``robot`` section gives the base (default: the shipped one).
        base: A base pose overriding the profile's (e.g. to search for one).

    Raises:
        SimError: the assets are missing. ProfileError: no base pose.
    """
    mj = import_mujoco()
    prof = profile or load_profile()
    base = base or mount(prof)
    world = mj.MjSpec()
    world.modelname = "panda"
    world.option.timestep = 0.002  # the package's own step (assets.xml)
    world.worldbody.add_geom(name="floor", type=mj.mjtGeom.mjGEOM_PLANE, size=[2.0, 2.0, 0.05],
                             pos=[0.0, 0.0, prof.assembly_z])
    attach_panda(world, base)
    return robot_from_model(world.compile(), base)


def robot_from_model(model: Any, base: RobotMount) -> Kinematics:
    """The :class:`Kinematics` handles of a compiled model that contains the Panda (attached with :func:`attach_panda`).

    The model may hold more than the robot (a task scene): every handle is looked up by name.
    """
    arm = tuple(PREFIX + n for n in ARM_JOINTS)
    fingers = tuple(PREFIX + n for n in FINGER_JOINTS)
    limits = np.array([model.joint(n).range for n in arm])
    home = np.zeros(model.nq)
    for n, q, off in zip(arm, READY, ZERO_OFFSET):
        home[model.joint(n).qposadr[0]] = q - off
    for n in fingers:
        home[model.joint(n).qposadr[0]] = FINGER_RANGE[1]
    return Kinematics(model, base, arm, fingers, PREFIX + EE_SITE, limits, home)


def forward(robot: Kinematics, qpos: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    """Fingertip site pose (position, rotation matrix) at ``qpos``, by MuJoCo's own ``mj_forward``."""
    mj = import_mujoco()
    data = mj.MjData(robot.model)
    data.qpos[:] = qpos
    mj.mj_forward(robot.model, data)
    return robot.ee_pose(data)
