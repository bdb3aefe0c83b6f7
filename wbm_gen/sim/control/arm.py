"""The one controller everything commands the Panda through: a delta end-effector pose + gripper action at 20 Hz.

Semantics are robosuite's ``OSC_POSE`` (with its defaults, ``controller`` in ``wbm_gen/data/sim.yaml``):
an action is ``[dx, dy, dz, dax, day, daz, grip]`` in [-1, 1] (values outside are clipped, NaN is a
usage error); the first three scale to at most ``max_dpos`` (5 cm) of translation, the next three to
at most ``max_drot`` (0.5 rad) of rotation, an axis-angle vector in the world frame; ``grip`` -1 opens
the fingers fully, +1 closes them (linearly in between). The goal is the *commanded* pose plus the
delta (so a zero action holds the pose exactly, with no drift from the measured one), the fingertip
site's pose (:mod:`..robots.kinematics`).

It is implemented as differential inverse kinematics (mink, a QP with the joint limits as constraints,
:class:`.ik.IK`) on a robot-only copy of the arm's kinematics, driving the Panda's joint impedance
(:mod:`..robots.drives`: libfranka's default stiffness, gravity paid by the motors within their torque
limits): each action solves the joint positions of the goal; the trajectory generator
(:class:`.trajectory.JointTrajectory`) plans a jerk-limited path there within the real arm's joint limits, and
every physics step (``1 / control_hz`` = 25 steps of 2 ms per tick, :meth:`ArmController.substep` before each)
sets the impedance's set point on it, ``K (q_d - q) + D (dq_d - dq)``. The rotation a tick asks for is capped at
the arm's Cartesian rotation speed (``arm.max_rotation``; the translation cap, 1.7 m/s, is above ``max_dpos``
per tick). A goal the limits cannot reach within the tick is cut back to where the trajectory gets (a
``cut_back`` event); there is no mocap on the robot.
The controller reads and writes the simulator only through a :class:`~..sensors.view.SimView` of the arm's
own joints, actuators and fingertip site; the physics is stepped by whoever owns it (a ``step_physics``
callable). A goal that the IK cannot reach within
``reach_tol`` (beyond the workspace, or past a joint limit) is not kept: the commanded pose becomes the
pose the IK reached, so the controller never winds up, and the step reports an event
(``joint_limit`` when a joint sits on its clamp, else ``unreachable``).

:meth:`ArmController.move_to` issues bounded deltas until the hand is within tolerance or a timeout:
scripted motions and policies command the arm the same way.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

import numpy as np

from ...model.errors import UsageError
from ..world.params import SimParams, load_sim_params
from ...model.rotation import rotation_angle
from ..robots.kinematics import Kinematics, build_robot
from ..world.scene import import_mujoco
from .ik import IK, WristPlanner  # noqa: F401  (WristPlanner re-exported)
from .stepping import Stepping
from .cartesian import CartesianRates
from .trajectory import JointTrajectory

#: Length of an action.
ACTION_DIM = 7
JOINT_LIMIT, UNREACHABLE, CUT_BACK = "joint_limit", "unreachable", "cut_back"
#: A joint this close (rad) to its clamp is at the limit: mink's limit constraint lets a joint approach
#: its bound geometrically (by a fixed fraction of the remaining gap per IK step), so a joint pinned
#: there sits a fraction of a milliradian short of it (measured 0.9 mrad reaching 2 m out).
LIMIT_EPS = 0.002


@dataclass(frozen=True)
class ControlEvent:
    """Something the caller should know about a control step.

    Attributes:
        kind: ``joint_limit`` (a joint was clamped at its limit) | ``unreachable`` (the goal is out of reach) |
            ``cut_back`` (the arm's velocity, acceleration or jerk limits kept it from the goal within the tick).
        time: Simulated time (s) at the step.
        joints: Names of the arm joints at their limits (may be empty for ``unreachable``).
        error: Distance (m) between the goal and the pose the IK reached.
        detail: One line for a log.
        goal_reached: Whether the IK still reached the goal (a joint on its clamp need not stop it).
    """

    kind: str
    time: float
    joints: tuple[str, ...]
    error: float
    detail: str
    goal_reached: bool = False

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "time": round(self.time, 4), "joints": list(self.joints),
                "error": round(self.error, 6), "detail": self.detail,
                "goal_reached": self.goal_reached}


@dataclass
class MoveResult:
    """How a :meth:`ArmController.move_to` ended.

    Attributes:
        reached: The measured hand pose came within both tolerances before the timeout.
        pos_error: Measured fingertip distance from the goal (m) at the end.
        rot_error: Measured rotation error (rad) at the end.
        steps: Control steps issued.
        events: Events of those steps.
    """

    reached: bool
    pos_error: float
    rot_error: float
    steps: int
    events: list[ControlEvent] = field(default_factory=list)


def as_action(action: Sequence[float]) -> np.ndarray:
    """The action as a float array clipped to [-1, 1].

    Raises:
        UsageError: wrong length, or a NaN (it has no meaning to clip; infinities clip to the box).
    """
    a = np.asarray(action, dtype=float).reshape(-1)
    if a.shape != (ACTION_DIM,):
        raise UsageError(f"a control action has {ACTION_DIM} values [dx, dy, dz, dax, day, daz, grip], not {a.size}")
    if np.isnan(a).any():
        bad = ", ".join(str(i) for i in np.flatnonzero(np.isnan(a)))
        raise UsageError(f"control action value(s) at index {bad} are NaN", hint="every value must be in [-1, 1]")
    return np.clip(a, -1.0, 1.0)


def _quat_to_mat(quat: Sequence[float]) -> np.ndarray:
    R = np.zeros(9)
    import_mujoco().mju_quat2Mat(R, np.asarray(quat, float))
    return R.reshape(3, 3)


class ArmController(Stepping):
    """Delta end-effector pose + gripper control of the Panda in a MuJoCo model (see the module docstring).

    Args:
        model: The physics model holding the Panda (a task scene, or :func:`..robots.kinematics.build_robot`'s own).
        view: The arm's view of the simulator state (:func:`arm_view`); the commanded pose starts at the measured one.
        robot: Robot-only kinematics at the same base, for the IK (default: :func:`..robots.kinematics.build_robot`).
        params: Simulation parameters (the ``controller`` section).
        step_physics: Advances the physics one timestep (and whatever watches it); needed by :meth:`run`,
            :meth:`step` and :meth:`move_to` only.
    """

    def __init__(self, model: Any, view: Any, robot: Kinematics | None = None, params: SimParams | None = None,
                 step_physics: Callable[[], None] | None = None):
        import mink

        self.mink = mink
        self.model, self.view = model, view
        self.robot = robot or build_robot()
        c = (params or load_sim_params()).controller
        self.c = c
        self._step_physics = step_physics
        self.hz = float(c["control_hz"])
        self.substeps = max(1, int(round(1.0 / (self.hz * model.opt.timestep))))
        self._dt = self.substeps * float(model.opt.timestep)
        self.max_dpos, self.max_drot = float(c["max_dpos"]), float(c["max_drot"])
        r = self.robot
        # the physics model's handles, by name (a scene numbers its joints and actuators differently)
        self.arm_qpos = np.array([model.joint(n).qposadr[0] for n in r.arm_joints])
        self.finger_qpos = np.array([model.joint(n).qposadr[0] for n in r.finger_joints])
        by_joint = {int(model.actuator_trnid[i][0]): i for i in range(model.nu)}
        self._act = np.array([by_joint[model.joint(n).id] for n in r.arm_joints])
        self._fact = np.array([by_joint[model.joint(n).id] for n in r.finger_joints])
        self.finger_max = float(model.actuator_ctrlrange[self._fact[0]][1])
        self._site = model.site(r.ee_site).id
        # the impedance's damping D over its stiffness K: the set point leads by (D / K) dq_d, so the actuator's
        # K (ctrl - q) - D dq is K (q_d - q) + D (dq_d - dq)
        self._lead = -model.actuator_biasprm[self._act, 2] / model.actuator_gainprm[self._act, 0]
        self.arm_params = (params or load_sim_params()).arm_params
        from ..robots.drives import joint_inertia

        self.cartesian = CartesianRates(self.robot, self.arm_params, float(model.opt.timestep))
        self.traj = JointTrajectory(self.arm_params, float(model.opt.timestep), self._dt,
                                    inertia=joint_inertia(self.arm_params), check=self.cartesian.ratio)
        self._M = np.zeros((self.robot.model.nv, self.robot.model.nv))
        self._dofs = self.robot.arm_dof
        f = self.arm_params.limit_fraction
        self._max_step_pos = f * self.arm_params.max_translation[0] * self._dt
        self._max_step_rot = f * self.arm_params.max_rotation[0] * self._dt
        self._fk = import_mujoco().MjData(self.robot.model)
        self._fk_qpos = self.robot.arm_qpos
        # IK on the robot-only model: its configuration is the controller's joint command
        self.ik = IK(r, c)
        self._lo, self._hi = self.ik.lo, self.ik.hi
        self.events: list[ControlEvent] = []
        #: Actions applied so far (one per control tick).
        self.actions = 0
        self.grip = self.grip_for_opening(float(view.qpos[self.finger_qpos].sum()))
        self.reset()

    @classmethod
    def on_model(cls, model: Any, data: Any, robot: Kinematics | None = None, params: SimParams | None = None,
                 on_step: Callable[[], None] | None = None) -> "ArmController":
        """The controller of the Panda in ``model`` / ``data`` (a robot-only model, or a scene holding the Panda),
        with the arm's own view of ``data`` and ``mj_step`` (then ``on_step``) as its physics step."""
        from ..sensors.view import SimView, robot_entries
        from ..world.scene import import_mujoco

        mj = import_mujoco()
        kin = robot or build_robot()
        joints = kin.arm_joints + kin.finger_joints
        by_joint = {int(model.actuator_trnid[i][0]): i for i in range(model.nu)}
        view = SimView(data, robot_entries(model, joints=joints, sites=(kin.ee_site,),
                                           actuators=[model.actuator(by_joint[model.joint(n).id]).name for n in joints]))

        def step() -> None:
            mj.mj_step(model, data)
            if on_step is not None:
                on_step()
        mj.mj_forward(model, data)
        return cls(model, view, kin, params, step)

    # ------------------------------------------------------------------ state
    def reset(self) -> None:
        """Take the measured arm state as the command: joint targets, commanded pose, gripper unchanged."""
        self.ik.set_arm(self.view.qpos[self.arm_qpos])
        self.q_cmd = self.view.qpos[self.arm_qpos]
        self.traj.reset(self.q_cmd)
        self.cartesian.reset(self.q_cmd)
        self._write_ctrl = self.view.ctrl.writer(self._act)
        self.cmd_pos, self.cmd_rot = self.measured_pose()
        self._phase = self.substeps
        self.view.ctrl[self._act] = self.q_cmd
        self.view.ctrl[self._fact] = self.finger_target(self.grip)

    def measured_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """The fingertip site's position (m) and rotation matrix in the physics state."""
        v = self.view
        return v.site_xpos[self._site], v.site_xmat[self._site].reshape(3, 3)

    @property
    def time(self) -> float:
        """Simulated time (s)."""
        return self.view.time

    @property
    def dt(self) -> float:
        """Control period (s)."""
        return self._dt

    def tracking_error(self) -> tuple[float, float]:
        """Measured minus commanded fingertip pose: (distance m, rotation angle rad)."""
        p, R = self.measured_pose()
        return float(np.linalg.norm(p - self.cmd_pos)), rotation_angle(R, self.cmd_rot)

    # ---------------------------------------------------------------- control
    def apply(self, action: Sequence[float]) -> list[ControlEvent]:
        """Set a new goal from ``action`` (no physics step): IK, servo targets, gripper.

        Returns:
            The events of this step (also appended to :attr:`events`).
        """
        a = as_action(action)
        out: list[ControlEvent] = []
        dp, w = a[:3] * self.max_dpos, a[3:6] * self.max_drot
        over = max(float(np.linalg.norm(dp)) / self._max_step_pos, float(np.linalg.norm(w)) / self._max_step_rot)
        if over > 1.0:
            # the arm's Cartesian speed: a faster tick is cut back along its own direction
            dp, w = dp / over, w / over
            out.append(ControlEvent(CUT_BACK, self.time, (), 0.0, f"Cartesian speed cut back {over:.2f}x"
                                    " (arm.max_translation / max_rotation)", True))
        goal_pos = self.cmd_pos + dp
        goal_rot = self.mink.SO3.exp(w).as_matrix() @ self.cmd_rot if np.any(w) else self.cmd_rot
        q, perr, rerr = self.ik.solve(goal_pos, goal_rot)
        at_limit = tuple(n for n, v, lo, hi in zip(self.robot.arm_joints, q, self._lo, self._hi)
                         if v <= lo + LIMIT_EPS or v >= hi - LIMIT_EPS)
        if not self.ik.reached(perr, rerr):
            # keep what the arm can do, not the goal: no wind-up past the workspace or a limit
            pos, rot = self.robot.ee_pose(self.ik.config.data)
            kind = JOINT_LIMIT if at_limit else UNREACHABLE
            why = f"joint(s) {', '.join(at_limit)} at their limits" if at_limit else "out of reach"
            out.append(ControlEvent(kind, self.time, at_limit, perr,
                                    f"goal {np.round(goal_pos, 4).tolist()} missed by {perr * 1000:.1f} mm, "
                                    f"{math.degrees(rerr):.2f} deg: {why}"))
            self.cmd_pos, self.cmd_rot = pos, rot
        else:
            self.cmd_pos, self.cmd_rot = goal_pos, goal_rot
            if at_limit:
                out.append(ControlEvent(JOINT_LIMIT, self.time, at_limit, perr,
                                        f"joint(s) {', '.join(at_limit)} at their limits (goal reached)", True))
        q_from = self.traj.now.q
        self.traj.set_inertia(self._coupled_inertia(q_from))
        frac = self.traj.plan(q, (q - self.q_cmd) / self._dt)
        if frac < 1.0:
            q = self._cut_back(frac, out)
        self.cartesian.commit()
        self.q_cmd = q
        self.grip = float(a[6])
        self.view.ctrl[self._fact] = self.finger_target(self.grip)
        self.events += out
        self.actions += 1
        return out

    def finger_target(self, grip: float) -> float:
        """Servo target (m, per finger) of a gripper value: -1 fully open, +1 closed, linear in between."""
        return self.finger_max * (1.0 - float(np.clip(grip, -1.0, 1.0))) / 2.0

    def grip_for_opening(self, width: float) -> float:
        """The gripper value whose finger targets are ``width`` (m, finger to finger) apart (clipped to the stroke)."""
        return float(np.clip(1.0 - 2.0 * (width / 2.0) / self.finger_max, -1.0, 1.0))

    def _cut_back(self, frac: float, out: list[ControlEvent]) -> np.ndarray:
        """The joint limits cannot make this tick's step: command where the trajectory gets by the tick's end (a
        fraction ``frac`` of the step). Returns the commanded joints; sets the commanded pose and records the cut."""
        q = self.traj.at(self._dt).q
        self.ik.set_arm(q)
        goal = self.cmd_pos
        self.cmd_pos, self.cmd_rot = self.cartesian.pose(q)
        miss = float(np.linalg.norm(goal - self.cmd_pos))
        out.append(ControlEvent(CUT_BACK, self.time, (), miss,
                                f"step cut back to {frac:.3f} of itself by the arm's velocity, acceleration and jerk"
                                f" limits ({miss * 1000:.1f} mm short)", True))
        return q

    def _coupled_inertia(self, q: np.ndarray) -> np.ndarray:
        """Per arm joint, the row sum of the joint-space inertia's magnitudes (kg m^2) at joints ``q``."""
        mj, m, d = import_mujoco(), self.robot.model, self._fk
        d.qpos[self._fk_qpos] = q
        mj.mj_kinematics(m, d)
        mj.mj_comPos(m, d)
        mj.mj_crb(m, d)
        mj.mj_fullM(m, d, self._M)
        return np.abs(self._M[np.ix_(self._dofs, self._dofs)]).sum(axis=1)

    @property
    def setpoint(self):
        """The trajectory's set point now (:class:`.trajectory.SetPoint`: position, velocity, acceleration)."""
        return self.traj.now

    def substep(self) -> None:
        """Before a physics step: the impedance's set point one step further along the planned trajectory."""
        sp = self.traj.advance()
        self._write_ctrl(sp.q + self._lead * sp.dq)
        self._phase += 1

    # ------------------------------------------------------------ move_to
    def _steps_to(self, pos: np.ndarray, rot: np.ndarray, speed: float | None,
                  turn_rate: float | None) -> tuple[float, np.ndarray, np.ndarray]:
        """(control steps the commanded pose needs to reach the pose at these rates, translation, rotation vector)."""
        dp = np.asarray(pos, float) - self.cmd_pos
        w = self.mink.SO3.from_matrix(rot @ self.cmd_rot.T).log()
        step_p = self.max_dpos if speed is None else min(self.max_dpos, speed * self.dt)
        step_r = self.max_drot if turn_rate is None else min(self.max_drot, turn_rate * self.dt)
        return max(float(np.linalg.norm(dp)) / step_p, float(np.linalg.norm(w)) / step_r), dp, w

    def delta_towards(self, pos: Sequence[float], rot: np.ndarray, speed: float | None = None,
                      turn_rate: float | None = None) -> np.ndarray:
        """The action (grip kept) that moves the commanded pose towards ``pos``/``rot`` by at most one bounded step.

        Translation goes in a straight line at most ``speed * dt`` (default: the full ``max_dpos``), rotation
        about one axis at most ``turn_rate * dt`` rad (default ``max_drot``); both scaled together so they
        arrive at the same step.
        """
        n, dp, w = self._steps_to(np.asarray(pos, float), rot, speed, turn_rate)
        n = max(n, 1.0)
        return np.concatenate([dp / n / self.max_dpos, w / n / self.max_drot, [self.grip]])

    def move_to(self, pos: Sequence[float], quat: Sequence[float], speed: float | None = None,
                turn_rate: float | None = None, pos_tol: float | None = None, rot_tol: float | None = None,
                timeout: float | None = None) -> MoveResult:
        """Move the fingertip site to ``pos`` (m) and ``quat`` (w, x, y, z) with bounded delta actions at 20 Hz.

        Deltas (see :meth:`delta_towards`) are issued until the measured pose is within ``pos_tol`` and
        ``rot_tol`` (defaults ``move_pos_tol``, ``move_rot_tol``) or ``timeout`` s of simulated time have
        passed (default: the nominal travel time plus ``move_settle``).
        """
        c = self.c
        rot = _quat_to_mat(quat)
        goal = np.asarray(pos, float)
        ptol = float(c["move_pos_tol"]) if pos_tol is None else float(pos_tol)
        rtol = float(c["move_rot_tol"]) if rot_tol is None else float(rot_tol)
        if timeout is None:
            timeout = math.ceil(self._steps_to(goal, rot, speed, turn_rate)[0]) * self.dt + float(c["move_settle"])
        t_end = self.time + timeout
        events: list[ControlEvent] = []
        steps = 0
        while True:
            p, R = self.measured_pose()
            perr, rerr = float(np.linalg.norm(p - goal)), rotation_angle(R, rot)
            if (perr <= ptol and rerr <= rtol) or self.time >= t_end - 1e-9:
                return MoveResult(perr <= ptol and rerr <= rtol, perr, rerr, steps, events)
            events += self.step(self.delta_towards(goal, rot, speed, turn_rate))
            steps += 1
