"""A task scene with the Franka Panda instead of the mocap hand, and :class:`PandaControl`, the hand's interface on it.

The scene is composed with ``mujoco.MjSpec``: the task's bricks, plates and table come from
:func:`.scene.scene_xml` (so they are exactly the hand scene's), the idealised hand and everything
that belongs to it (its mocap target, weld, finger actuators, wrist sensors, finger exclude) is
removed, and the Panda of :mod:`.robot` is attached at the profile's base with
:func:`.robot.attach_panda`. Two things of the Panda are set to the hand's tuned values, so a grip
behaves the same on both: its finger collision geoms are pads (they touch a brick's solid grip hull,
not its thin walls; the scene's ``pad`` contact parameters, ``gripper.pad_*``), and its finger
servos are the hand's spring grip (``gripper.finger_kp``).

:class:`PandaControl` offers the methods and semantics of the hand's ``GripperControl`` (move the
hand to a pose, open / close / grip with a force, the commanded and measured hand pose, the finger
width from the finger joints, the wrist force/torque), commanding the arm only through the
20 Hz delta-pose controller of :mod:`.controller`.
"""

from __future__ import annotations

import math
from typing import Any, Callable, Sequence

import numpy as np

from ...model.profile import WorkspaceProfile, load_profile
from ...model.task import Task
from ...scoring.pose import wrap
from ..control.arm import ArmController, ControlEvent
from .mocap_hand import GripperControl
from ..world.params import SimParams
from ...model.rotation import rotation_angle
from .kinematics import PREFIX, build_robot, hand_down_quat
from ..world.scene import import_mujoco

from .panda_model import PandaScene, build_panda_scene  # noqa: F401  (re-exported)

#: A commanded heading that would leave the wrist (joint 7) closer than this to a limit (rad, ~20 deg) is
#: turned the other way round (:meth:`PandaControl._heading`).
WRIST_MARGIN = 0.35
#: Steps of :meth:`PandaControl._wrist_room`'s look along a move: at most this far (m) and this much turn (deg) apart.
WAYPOINT = (0.1, 45.0)

class PandaControl:
    """The hand's interface (``GripperControl``'s methods) on the Panda, through :class:`.controller.ArmController`.

    The hand's origin is the fingertip site (midway between the fingertips, at their lower end) and its
    yaw the heading of the fingers' closing axis, as for the idealised hand. The hand always points
    down. A commanded yaw is taken modulo 180 deg, at the heading nearest the current one (the hand is
    half-turn symmetric): a brick held between a pick and a place turns by the commanded difference
    modulo 180, the least turn, which is what the executor assumes (its turns are at most 90 deg). A target set with :meth:`set_target` is approached by bounded 20 Hz deltas while the physics
    runs (:meth:`wait`); :meth:`move_to` moves at a speed.

    Args:
        scene: A scene from :func:`build_panda_scene`.
        on_step: Called after every physics step.
    """

    name = "panda"

    def __init__(self, scene: PandaScene, on_step: Callable[[], None] | None = None):
        self.scene = scene
        m = scene.model
        kin = build_robot(scene.profile, base=scene.robot.base)
        self.ctl = ArmController(m, scene.data, kin, scene.params, on_step)
        self._force = int(m.sensor_adr[m.sensor(PREFIX + "wrist_force").id])
        self._torque = int(m.sensor_adr[m.sensor(PREFIX + "wrist_torque").id])
        self._fq = [m.joint(n).qposadr[0] for n in scene.robot.finger_joints]
        self._start_motion()

    def _start_motion(self) -> None:
        """The motion state, from the controller (``self.ctl``) as it stands: no move under way, heading as measured."""
        self.max_opening = 2 * self.ctl.finger_max
        self.yaw = self.hand_yaw
        self._cyaw = self.yaw  # the heading commanded so far, continuous (steps towards self.yaw)
        self._q7_range = tuple(float(v) for v in self.ctl.model.joint(self.ctl.robot.arm_joints[-1]).range)
        self._goal = self.ctl.cmd_pos.copy()
        self._speed: float | None = None
        self._v = 0.0  # the speed of the current move_to's last tick (m/s)

    # ------------------------------------------------------------------ state
    @property
    def events(self) -> list[ControlEvent]:
        """The controller's events so far (joint-limit hits, unreachable goals)."""
        return self.ctl.events

    @property
    def time(self) -> float:
        """Simulated time (s)."""
        return float(self.scene.data.time)

    @property
    def target(self) -> np.ndarray:
        """Commanded hand position (m): the goal the controller is moving to."""
        return self._goal.copy()

    @property
    def hand_pos(self) -> np.ndarray:
        """Measured hand position (m): the fingertip site in the physics state."""
        return self.ctl.measured_pose()[0]

    @property
    def hand_yaw(self) -> float:
        """Measured hand yaw (deg): heading of the closing axis (the site's x axis)."""
        R = self.ctl.measured_pose()[1]
        return math.degrees(math.atan2(R[1, 0], R[0, 0]))

    @property
    def opening(self) -> float:
        """Finger-to-finger distance (m) from the finger joints."""
        d = self.scene.data
        return float(d.qpos[self._fq[0]] + d.qpos[self._fq[1]])

    def wrench(self) -> tuple[np.ndarray, np.ndarray]:
        """Wrist force (N) and torque (N m) at the flange, in the sensor frame (z from the fingers to the arm: up).

        At rest in free air the force is the weight of link 7 with the hand, +z; a push from below lowers it.
        """
        sd = self.scene.data.sensordata
        return np.array(sd[self._force:self._force + 3]), np.array(sd[self._torque:self._torque + 3])

    # --------------------------------------------------------------- commands
    def _policy(self) -> Sequence[float]:
        """This tick's action: a straight-line step towards the goal and a turn about the vertical towards its
        heading, sized so both arrive together.

        The turn is stepped in heading (``_cyaw``, continuous), not as one rotation from the commanded to
        the goal orientation: a half turn has no unique shortest rotation, and the arm followed one about a
        horizontal axis, turning the hand over (tier4/task_041).
        """
        c = self.ctl
        speed = self._ramped_speed()
        # a quarter turn takes as long as moving 0.1 m (the hand's rule), so a held brick does not swing out
        turn = None if speed is None else speed / 0.1 * (math.pi / 2)
        dp = self._goal - c.cmd_pos
        dyaw = math.radians(self.yaw - self._cyaw)
        step_p = c.max_dpos if speed is None else min(c.max_dpos, speed * c.dt)
        step_r = c.max_drot if turn is None else min(c.max_drot, turn * c.dt)
        n = max(1.0, float(np.linalg.norm(dp)) / step_p, abs(dyaw) / step_r)
        self._cyaw += math.degrees(dyaw / n)
        w = c.mink.SO3.from_matrix(self._rot(self._cyaw) @ c.cmd_rot.T).log()
        return np.concatenate([dp / n / c.max_dpos, w / c.max_drot, [c.grip]])

    def _ramped_speed(self) -> float | None:
        """This tick's speed of a :meth:`move_to`: a trapezoid, up and down at ``controller.move_accel``.

        A move that starts and stops at full speed jerks the arm (the joints' speed jumped 0 -> 2.9 rad/s in
        one tick): a held brick slipped 0.4-0.6 mm along the fingers, then landed on its neighbour's edge
        (tier3/task_004). A :meth:`set_target` goal (no speed) is approached at the controller's top speed.
        """
        if self._speed is None:
            return None
        acc, dt = float(self.scene.params.controller["move_accel"]), self.ctl.dt
        left = float(np.linalg.norm(self._goal - self.ctl.cmd_pos))
        v = min(self._speed, self._v + acc * dt, math.sqrt(2.0 * acc * left))
        self._v = max(v, acc * dt)  # never stalls short of the goal
        return self._v

    def _set(self, pos: Sequence[float], yaw: float | None, speed: float | None) -> None:
        self._goal = np.asarray(pos, float).copy()
        if yaw is not None:
            self.yaw = self._heading(float(yaw), self._goal)
        self._speed = speed
        self._v = 0.0

    def _heading(self, yaw: float, pos: np.ndarray) -> float:
        """The heading to command for ``yaw`` at ``pos``: of its two half-turn equivalents, the nearer to the current one.

        A parallel hand is half-turn symmetric. The nearer heading turns the wrist least (a held brick
        turns by the commanded difference, modulo 180); the farther one only when the nearer would bring
        joint 7 (+-166 deg) within ``WRIST_MARGIN`` of a limit on the way to ``pos`` (:meth:`_wrist_room`,
        from the controller's IK: the arm's other joints turn the hand too as it crosses the table), or on a
        tie (a quarter turn either way), when the one that leaves joint 7 more room wins. Judging by the
        wrist's turn alone put joint 7 on its limit halfway to the pick on tier4/task_041 and 095.
        """
        near = self.yaw + wrap(yaw - self.yaw, 180.0)
        far = near - math.copysign(180.0, near - self.yaw) if near != self.yaw else near + 180.0
        tie = abs(abs(near - self.yaw) - 90.0) < 1e-6
        m_near = self._wrist_room(pos, near)
        if not tie and m_near >= WRIST_MARGIN:
            return near  # the usual case: the far heading's chained IK is not needed
        m_far = self._wrist_room(pos, far)
        if (tie and m_far > m_near) or (m_near < WRIST_MARGIN < m_far):
            return far
        return near

    def _wrist_room(self, pos: np.ndarray, heading: float) -> float:
        """Joint 7's least distance (rad) to a limit as the arm follows a straight move to ``pos`` turning to
        ``heading`` (the controller's IK chained along ``WAYPOINT`` steps); -inf if it misses a waypoint
        (another joint on its limit, say).

        At the end alone is not enough: a move across the table from the plate to a far pick slot met
        joint 7's limit halfway (tier4/task_041: the arm then folded, joint 2 on its limit too).
        """
        c = self.ctl
        start, goal = c.cmd_pos.copy(), np.asarray(pos, float)
        k = max(1, math.ceil(max(float(np.linalg.norm(goal - start)) / WAYPOINT[0],
                                 abs(heading - self._cyaw) / WAYPOINT[1])))
        poses = [(start + (goal - start) * i / k, self._rot(self._cyaw + (heading - self._cyaw) * i / k))
                 for i in range(1, k + 1)]
        qs, ok = c.solve_path(poses)
        if not ok:
            return -math.inf
        lo, hi = self._q7_range
        return min(min(float(q[-1]) - lo, hi - float(q[-1])) for q in qs)

    @staticmethod
    def _rot(yaw: float) -> np.ndarray:
        R = np.zeros(9)
        import_mujoco().mju_quat2Mat(R, hand_down_quat(yaw))
        return R.reshape(3, 3)

    @property
    def _goal_rot(self) -> np.ndarray:
        return self._rot(self.yaw)

    def _step(self, n: int = 1) -> None:
        """``n`` physics steps under the controller (the hand's open/grip/close step through this)."""
        self.ctl.run_policy(n, self._policy)

    def wait(self, seconds: float) -> None:
        """Run the physics for ``seconds``, the controller moving towards the current target at 20 Hz."""
        self.ctl.run_policy(max(1, int(round(seconds / self.scene.model.opt.timestep))), self._policy)

    def set_target(self, pos: Sequence[float], yaw: float | None = None) -> None:
        """Set the hand's target (reached by bounded deltas as the physics runs, at the controller's top speed)."""
        self._set(pos, yaw, None)

    def _commanded_at_goal(self) -> bool:
        c = self.ctl
        return float(np.linalg.norm(c.cmd_pos - self._goal)) < 1e-7 and rotation_angle(c.cmd_rot, self._goal_rot) < 1e-6

    def move_to(self, pos: Sequence[float], yaw: float | None = None, speed: float = 0.25,
                settle_tol: float = 0.001, max_settle: float = 0.4) -> float:
        """Move the hand in a straight line at ``speed`` (m/s), turning the yaw along, then let it settle
        (position within ``settle_tol``, heading within ``controller.move_rot_tol``, at most ``max_settle`` s).

        Returns:
            Remaining measured hand-to-target distance (m) when done.
        """
        self._set(pos, yaw, float(speed))
        dist = float(np.linalg.norm(self._goal - self.ctl.cmd_pos))
        limit = dist / max(float(speed), 1e-6) + 2.0  # the commanded pose arrives in dist / speed (+ turning)
        t0 = self.time
        n = self.ctl.substeps
        while not self._commanded_at_goal() and self.time - t0 < limit:
            self.ctl.run_policy(n, self._policy)
            last = self.ctl.events[-1] if self.ctl.events else None
            if last is not None and not last.goal_reached and last.time >= self.time - self.ctl.dt - 1e-9:
                break  # out of reach: the controller has stopped where it could
        # the hand has caught up when its position is within settle_tol and its heading within move_rot_tol
        rot_tol = float(self.scene.params.controller["move_rot_tol"])
        t = 0.0
        while True:
            pos, R = self.ctl.measured_pose()
            left = float(np.linalg.norm(pos - self._goal))
            if (left <= settle_tol and rotation_angle(R, self._goal_rot) <= rot_tol) or t >= max_settle:
                return left
            self.ctl.run_policy(5, self._policy)
            t += 5 * float(self.scene.model.opt.timestep)

    @property
    def commanded_opening(self) -> float:
        """The finger-to-finger width (m) the fingers are being driven to (inverse of ``grip_for_opening``)."""
        return (1.0 - float(self.ctl.grip)) * float(self.ctl.finger_max)

    def command_opening(self, width: float) -> None:
        """Drive the fingers towards a finger-to-finger ``width`` (m) from the next control tick; force-limited."""
        self.ctl.grip = self.ctl.grip_for_opening(max(0.0, min(self.max_opening, width)))

    # the hand's own open / grip / close, word for word: they command the fingers through command_opening
    # and wait, and the Panda's finger servos have the hand's spring (gripper.finger_kp, set in the scene)
    open = GripperControl.open
    grip = GripperControl.grip
    close = GripperControl.close


def pick_and_place(robot: PandaControl, initial: Any, step: Any, profile: WorkspaceProfile,
                   clear_z: float = 0.15, press_depth: float = 0.012, grip_force: float | None = None) -> dict[str, float]:
    """A scripted pick and place of one brick through :class:`PandaControl` (tests and benchmarks; not the executor).

    Picks ``initial`` (a brick as oracle perception gives it) across the plan step's grasp axis, lifts
    it to ``clear_z``, carries it above its target, lowers it until the wrist feels the studs at the
    seat height (``executor.seat_force`` or 2 N) or the hand is ``press_depth`` below it (the arm's
    servos are a spring: the push grows with the depth), releases and rises.

    Returns:
        ``grip_width`` (m), ``press_force`` (peak N) and ``hand_above_seat`` (m) at the end of the press.
    """
    H, gd = profile.layer_height, profile.gripper.grip_depth
    e = robot.scene.params.executor
    vs = float(e["vertical_speed"])
    local_x = (step.grasp.axis == "x") == (round(step.rotation[2] / 90.0) % 2 == 0)
    place_yaw = 0.0 if step.grasp.axis == "x" else 90.0
    pick_yaw = initial.rotation[2] + (0.0 if local_x else 90.0)
    # a parallel hand is half-turn symmetric: pick at the equivalent yaw that turns least on the way
    pick_yaw = place_yaw - (((place_yaw - pick_yaw + 90.0) % 180.0) - 90.0)
    width = profile.brick_types[step.type].studs[0 if local_x else 1] * profile.stud_pitch - profile.body_gap
    x, y, z = initial.pos
    top = z + H
    robot.move_to((*robot.target[:2], max(float(robot.target[2]), clear_z)), None, 2 * vs)
    robot.move_to((x, y, clear_z), pick_yaw, float(e["speed"]))
    robot.move_to((x, y, top + float(e["pregrasp_z"])), pick_yaw, vs)
    robot.open(float(step.grasp.opening), float(e["grip_time"]))
    robot.move_to((x, y, top - gd), pick_yaw, vs)
    grip_width = robot.grip(width, grip_force, seconds=float(e["grip_time"]) + 0.2)
    robot.move_to((x, y, clear_z), None, vs)
    tx, ty, tz = step.pos
    seat = tz + H - gd
    robot.move_to((tx, ty, clear_z), place_yaw, float(e["speed"]))
    robot.move_to((tx, ty, seat + 0.01), place_yaw, vs)
    dt = float(e.get("control_dt", 0.01))
    tare = float(robot.wrench()[0][2])
    need = float(e.get("seat_force", 2.0))
    zc, peak = seat + 0.01, 0.0
    while zc > seat - press_depth:
        zc -= vs / 4 * dt
        robot.set_target((tx, ty, zc))
        robot.wait(dt)
        f = tare - float(robot.wrench()[0][2])
        peak = max(peak, f)
        if f >= need and robot.hand_pos[2] - seat < float(e["seat_check_tol"]):
            break
    robot.wait(float(e["press_time"]))
    above = float(robot.hand_pos[2] - seat)
    robot.open(float(step.grasp.opening), float(e["grip_time"]))
    robot.move_to((tx, ty, clear_z), None, vs)
    return {"grip_width": grip_width, "press_force": peak, "hand_above_seat": above}


def run_scripted(task: Task, plan: Any, profile: WorkspaceProfile | None = None,
                 params: SimParams | None = None, settle: float = 1.0) -> tuple[PandaScene, PandaControl, list[dict]]:
    """Every step of a certified plan with :func:`pick_and_place` (pick poses from ``initial_blocks``), then
    ``settle`` s of rest. Returns the scene, the robot and each step's :func:`pick_and_place` record."""
    prof = profile or load_profile()
    scene = build_panda_scene(task, prof, params)
    robot = PandaControl(scene)
    initial = {b.name: b for b in task.initial_blocks or ()}
    infos = [pick_and_place(robot, initial[step.name], step, prof) for step in plan.steps]
    scene.run_for(settle)
    return scene, robot, infos
