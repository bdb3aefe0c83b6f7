"""The Panda as a policy sees it: :class:`PandaControl`'s interface driven by observations and 20 Hz actions.

The honest executor (:mod:`.executor`) drives a :class:`~.gripper.Robot`. On the runner's Panda that is
:class:`.panda.PandaControl`, which turns the executor's calls (move the hand, open, grip, wait) into
bounded delta actions of :class:`.controller.ArmController` while the physics runs. Here the same
class runs with an :class:`ObservedController` in place of the arm controller: every 20 Hz action is
handed to ``send`` (an environment's ``step``, in another thread), which returns the next observation;
the hand pose, finger width, wrist force/torque, joint 7 and the robot's clock come from observations
only, and brick poses from an :class:`ObservedPerception` over the observation's perceived poses. So the
executor, unchanged, is a closed-loop policy on the environment's action space.

One difference from the runner: reads between two control ticks (the press loop reads the wrist every
5 physics steps) see the observation at the end of the tick (the only one a policy has), and the
robot's clock counts the physics steps the executor waited, so it may trail the environment's by less
than one control period.
"""

from __future__ import annotations

import math
from types import SimpleNamespace
from typing import Any, Callable, Iterable, Mapping, Sequence

import numpy as np

from ...model.errors import UsageError
from .arm import ArmController, ControlEvent, _as_action
from ..robots.panda import PandaControl
from ..world.params import SimParams
from ..sensors.perception import NOISY, ORACLE, Observed
from ..robots.kinematics import build_robot
from ..world.scene import import_mujoco

Obs = Mapping[str, np.ndarray]


def eef_rotation(obs: Obs) -> np.ndarray:
    """The fingertip frame's rotation matrix from ``robot0_eef_quat`` (x, y, z, w)."""
    x, y, z, w = (float(v) for v in obs["robot0_eef_quat"])
    R = np.zeros(9)
    import_mujoco().mju_quat2Mat(R, np.array([w, x, y, z]))
    return R.reshape(3, 3)


class ObservedController(ArmController):
    """:class:`ArmController` itself, on a robot-only copy of the arm, with the physics elsewhere: :meth:`apply`
    runs the controller's own step (the IK of the goal, the commanded pose, the events), sends the action
    and takes the observation after it; its measured pose is the observation's.

    The copy starts from the observed joints, so its IK state, commanded pose and decisions (a goal out
    of reach is replaced by the pose the IK reached, with an ``unreachable`` or ``joint_limit`` event) are
    those of the environment's controller, computed from the same numbers: a policy holding it knows the
    commanded pose a delta action is added to.

    Args:
        params: Simulation parameters (the ``controller`` section; the environment's).
        send: Applies one action and returns the observation after it.
        obs: The observation now.
        profile: Workspace profile (where the robot stands; default: the shipped one).
    """

    def __init__(self, params: SimParams, send: Callable[[np.ndarray], Obs], obs: Obs, profile=None):
        mj = import_mujoco()
        kin = build_robot(profile)
        data = mj.MjData(kin.model)
        data.qpos[kin.arm_qpos] = obs["robot0_joint_pos"]
        data.qpos[[kin.model.joint(n).qposadr[0] for n in kin.finger_joints]] = obs["robot0_gripper_qpos"]
        self.obs = obs  # before the controller's reset reads the measured pose
        self.steps = 0
        self._send = send
        super().__init__(kin.model, data, kin, params)

    @property
    def time(self) -> float:
        """The robot's clock (s): physics steps run since the start."""
        return self.steps * float(self.model.opt.timestep)

    def measured_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Fingertip position and rotation from the latest observation."""
        return np.array(self.obs["robot0_eef_pos"], float), eef_rotation(self.obs)

    def apply(self, action: Sequence[float]) -> list[ControlEvent]:
        """The controller's step on the goal (no physics), then send the action and take the next observation."""
        out = super().apply(action)
        self.obs = self._send(_as_action(action))
        return out

    def run(self, n: int) -> None:
        """``n`` physics steps pass (the environment ran them with the last action)."""
        self._phase += n
        self.steps += n


class ObservedPanda(PandaControl):
    """:class:`PandaControl` on an :class:`ObservedController`: the executor's robot inside a policy.

    Args:
        ctl: The controller carrying the observations.
        params: Simulation parameters (``gripper``, ``controller``).
    """

    def __init__(self, ctl: ObservedController, params: SimParams):
        # PandaControl reads the scene for its parameters and physics step only: those come from here
        self.scene = SimpleNamespace(params=params, model=ctl.model)
        self.ctl = ctl
        self._start_motion()

    @property
    def time(self) -> float:
        return self.ctl.time

    @property
    def opening(self) -> float:
        """Finger-to-finger distance (m) from the observed finger joints."""
        return float(np.sum(self.ctl.obs["robot0_gripper_qpos"]))

    def wrench(self) -> tuple[np.ndarray, np.ndarray]:
        """Observed wrist force (N) and torque (N m)."""
        o = self.ctl.obs
        return np.array(o["robot0_eef_force"], float), np.array(o["robot0_eef_torque"], float)


class ObservedPerception:
    """The perception module's reports as carried by the state observation (``bricks_*``).

    Args:
        names: Brick names in observation order (``info["bricks"]``).
        latest: Returns the latest observation.
        described: ``info["perception"]`` (its noise sets how the executor averages repeated looks).
    """

    def __init__(self, names: Iterable[str], latest: Callable[[], Obs], described: Mapping[str, Any] | None = None):
        self._names = list(names)
        self._latest = latest
        d = dict(described or {"name": ORACLE})
        self.name = d.get("name", ORACLE)
        self.pose_sigma = float(d.get("pose_noise_mm", 0.0)) / 1000.0 if self.name == NOISY else 0.0
        self.count = 0

    @property
    def names(self) -> list[str]:
        return list(self._names)

    def observe(self, names: Iterable[str] | None = None) -> dict[str, Observed]:
        """The latest observation's poses of ``names`` (default: every brick in view).

        Raises:
            UsageError: a name is not in view, or the observation has no brick poses (not state mode).
        """
        o = self._latest()
        if "bricks_pos" not in o:
            raise UsageError("the scripted policy needs brick poses: use obs_mode='state' (--obs state)")
        want = self.names if names is None else list(names)
        unknown = [n for n in want if n not in self._names]
        if unknown:
            raise UsageError(f"no brick named {', '.join(map(repr, unknown))} in view")
        self.count += 1
        idx = {n: k for k, n in enumerate(self._names)}
        return {n: Observed(np.array(o["bricks_pos"][idx[n]], float), math.degrees(float(o["bricks_yaw"][idx[n]])),
                            math.degrees(float(o["bricks_tilt"][idx[n]]))) for n in want}

    def describe(self) -> dict:
        return {"name": self.name, "pose_noise_mm": self.pose_sigma * 1000.0, "note": "from the observation"}
