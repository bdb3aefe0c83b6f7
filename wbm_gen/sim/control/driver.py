"""The motion driver: turns an executor's commands into one 20 Hz delta-pose action per control tick.

The one path from a decision process to a robot. An executor (:mod:`wbm_gen.sim.executor`) is a generator
of :mod:`.commands`; the driver carries each command out over control ticks and sends its outcome back.
Each tick, the caller hands the driver the robot's proprioception (robosuite's observation names, plus the
commanded pose a real Franka's interface reports, libfranka's ``O_T_EE_c`` and ``q_d``) and gets the
action: ``[dx, dy, dz, dax, day, daz, grip]`` in [-1, 1] (:mod:`.arm`'s semantics), or None once the
process has ended. The runner does this with the physics (:mod:`wbm_gen.sim.run.runner`); the
environment's scripted policy does it inside ``act(obs)`` (:mod:`wbm_gen.env.policies`): the same code,
synchronously, no thread.

Motion rules (each measured on the Panda, kept from the runner that built the release):
- a move is a straight line of the commanded fingertip at a trapezoidal speed (``controller.move_accel``):
  moves that started and stopped at full speed jerked a held brick 0.4-0.6 mm along the fingers
  (tier3/task_004);
- a turn is stepped in heading about the vertical, sized to arrive with the translation (a quarter turn
  takes as long as 0.1 m): one rotation from a pose to a half-turned one has no unique axis, and the arm
  once turned the hand over (tier4/task_041);
- a commanded heading is taken modulo 180 deg (the hand is half-turn symmetric), the nearer one unless it
  brings the wrist (joint 7) within :data:`WRIST_MARGIN` of a limit along the move (:class:`HeadingPlanner`,
  the controller's IK chained along the path), or on a tie, when the one leaving more room wins;
- a goal the controller cuts back (out of reach) ends the move where the arm could go.
"""

from __future__ import annotations

import math
from typing import Any, Callable, Generator, Iterator, Mapping, Protocol, Sequence

import numpy as np

from ...model.rotation import rotation_angle
from ...scoring.pose import wrap
from ..world.params import SimParams
from ..sensors.proprioception import RobotState, hand_down  # noqa: F401  (RobotState re-exported)
from .commands import Close, Grip, Move, Observe, Open, Phase, Report, SetTarget, Wait

#: A heading that would leave the wrist (joint 7) closer than this to a limit (rad, ~20 deg) is turned the
#: other way round.
WRIST_MARGIN = 0.35
#: Steps of the heading planner's look along a move: at most this far (m) and this much turn (deg) apart.
WAYPOINT = (0.1, 45.0)
#: The commanded pose is "at the goal" within these (m, rad): the controller adds deltas exactly.
_AT_GOAL = (1e-7, 1e-6)
#: The controller cut a goal back when its commanded pose lands farther than this (m, rad) from the asked one.
_CUT_BACK = (1e-6, 1e-5)
#: A move has stalled (its goal is out of reach) when the commanded pose was cut back and moved less than this
#: (m, rad) for this many ticks in a row; the arm's motion limits cut a step back too, but for a tick or two
#: (while it speeds up or brakes), and the command still moves on
_STALL = (1e-5, 1e-4, 3)

Obs = Mapping[str, np.ndarray]
Action = np.ndarray


class HeadingPlanner(Protocol):
    """What the driver asks a robot with a limited wrist: how much room joint 7 keeps along a path."""

    def wrist_room(self, q_start: np.ndarray, poses: Sequence[tuple[np.ndarray, np.ndarray]]) -> float:
        """Joint 7's least distance (rad) to a limit along ``poses`` (position, rotation) from joints ``q_start``;
        -inf if a pose is missed."""
        ...


def _log(R: np.ndarray) -> np.ndarray:
    """The rotation vector (axis * angle, rad) of a rotation matrix (mink's SO3, as the controller's)."""
    import mink

    return mink.SO3.from_matrix(R).log()


def _exp(w: np.ndarray) -> np.ndarray:
    """The rotation matrix of a rotation vector (mink's SO3, as the controller's)."""
    import mink

    return mink.SO3.exp(w).as_matrix()


class MotionDriver:
    """Carries out an executor's commands, one delta-pose action per control tick (see the module docstring).

    Args:
        robot: The robot's specification (``robot_spec()``: ``control_hz``, ``max_dpos``, ``max_drot``,
            ``max_opening``).
        params: Simulation parameters (``controller``: move acceleration and tolerances; ``gripper``: grip
            force, finger spring, closing speed).
        perception: What ``Observe`` commands read (``observe(names) -> {name: Observed}``); one with a
            ``fresh() -> bool`` is waited for, tick by tick, until it says its report is new.
        planner: The robot's heading planner (None: every heading is fine, e.g. the mocap hand).
        on_phase: Called with (state, brick) for each ``Phase`` command (the runner's event monitor).
        on_report: Called with each ``Report``'s outcome (progress, the runner's diagnostics).
    """

    def __init__(self, robot: Mapping[str, Any], params: SimParams, perception: Any,
                 planner: HeadingPlanner | None = None, on_phase: Callable[[str, str], None] | None = None,
                 on_report: Callable[[Any], None] | None = None):
        self.dt = 1.0 / float(robot["control_hz"])
        self.max_dpos, self.max_drot = float(robot["max_dpos"]), float(robot["max_drot"])
        self.finger_max = float(robot["max_opening"]) / 2.0
        self.c, self.gp = params.controller_params, params.gripper_params
        self.perception = perception
        self.planner = planner
        self.on_phase, self.on_report = on_phase, on_report
        self.state = RobotState(self.dt, robot["max_opening"])
        self.grip = -1.0
        self.ticks = 0
        self.result: Any = None
        self._gen: Iterator[Action] | None = None
        self._process: Generator | None = None
        self._asked: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = None
        self.cut_back = False
        #: The last move's goal is out of reach: the commanded pose has been cut back and stood still (:data:`_STALL`).
        self.stalled = False
        self._still = 0
        #: The process has ended (its return value is :attr:`result`).
        self.finished = False

    # ----------------------------------------------------------- the process
    def start(self, process: Generator) -> None:
        """Drive ``process`` (a generator of commands, its return value kept as :attr:`result`)."""
        self._process = process
        self._gen = None

    def next_action(self, obs: Obs) -> Action | None:
        """The action for this tick, given the proprioception after the last one; None when the process is done."""
        st = self.state
        st.update(obs)
        if self._asked is not None:
            pos, rot, pos0, rot0 = self._asked
            self.cut_back = (float(np.linalg.norm(st.cmd_pos - pos)) > _CUT_BACK[0]
                             or rotation_angle(st.cmd_rot, rot) > _CUT_BACK[1])
            still = (float(np.linalg.norm(st.cmd_pos - pos0)) < _STALL[0]
                     and rotation_angle(st.cmd_rot, rot0) < _STALL[1])
            self._still = self._still + 1 if (self.cut_back and still) else 0
            self.stalled = self._still >= _STALL[2]
        if self._gen is None:
            if self._process is None:
                return None
            self._begin()
            self._gen = self._run()
        else:
            self.ticks += 1
            st.time = self.ticks * self.dt
        try:
            action = next(self._gen)
        except StopIteration:
            self._process = None
            self._asked = None
            self.finished = True
            return None
        # the action space's own type: what a policy sends and a dataset records, so the runner's actions are the
        # environment's to the bit
        a = np.clip(action, -1.0, 1.0).astype(np.float32).astype(float)
        self._asked = (st.cmd_pos + a[:3] * self.max_dpos,
                       _exp(a[3:6] * self.max_drot) @ st.cmd_rot if np.any(a[3:6]) else st.cmd_rot,
                       st.cmd_pos.copy(), st.cmd_rot.copy())
        return a.astype(np.float32)

    def _begin(self) -> None:
        st = self.state
        st.target = st.cmd_pos.copy()
        self.yaw = st.hand_yaw
        self._cyaw = self.yaw  # the heading commanded so far, continuous (steps towards self.yaw)
        self._speed: float | None = None
        self._v = 0.0
        self.grip = 1.0 - st.opening / self.finger_max

    def _run(self) -> Iterator[Action]:
        outcome = None
        while True:
            try:
                cmd = self._process.send(outcome)
            except StopIteration as stop:
                self.result = stop.value
                return
            outcome = yield from self._carry_out(cmd)

    def _carry_out(self, cmd: Any) -> Iterator[Action]:
        if isinstance(cmd, Move):
            return (yield from self._move(cmd))
        if isinstance(cmd, Wait):
            return (yield from self._wait(cmd.seconds))
        if isinstance(cmd, Open):
            return (yield from self._open(cmd))
        if isinstance(cmd, Grip):
            return (yield from self._grip(cmd))
        if isinstance(cmd, Close):
            self.command_opening(0.0)
            yield from self._wait(cmd.seconds)
            return self.state.opening
        if isinstance(cmd, SetTarget):
            self._set(cmd.pos, cmd.yaw, None)
            return None
        if isinstance(cmd, Observe):
            # a perception that reports at its own rate (the environment's, seen through its observations) is
            # awaited, the hand held as in a Wait: a look is a new report, not the last one again
            fresh = getattr(self.perception, "fresh", None)
            while fresh is not None and not fresh():
                yield self._action()
            return self.perception.observe(None if cmd.names is None else list(cmd.names))
        if isinstance(cmd, Phase):
            if self.on_phase is not None:
                self.on_phase(cmd.state, cmd.brick)
            return None
        if isinstance(cmd, Report):
            if self.on_report is not None:
                self.on_report(cmd.outcome)
            return None
        raise TypeError(f"not a motion command: {cmd!r}")

    # --------------------------------------------------------------- actions
    def _action(self) -> Action:
        """This tick's action: a straight-line step towards the goal and a turn about the vertical towards its
        heading, sized so both arrive together."""
        st = self.state
        speed = self._ramped_speed()
        turn = None if speed is None else speed / 0.1 * (math.pi / 2)
        dp = st.target - st.cmd_pos
        dyaw = math.radians(self.yaw - self._cyaw)
        step_p = self.max_dpos if speed is None else min(self.max_dpos, speed * self.dt)
        step_r = self.max_drot if turn is None else min(self.max_drot, turn * self.dt)
        n = max(1.0, float(np.linalg.norm(dp)) / step_p, abs(dyaw) / step_r)
        self._cyaw += math.degrees(dyaw / n)
        w = _log(hand_down(self._cyaw) @ st.cmd_rot.T)
        return np.concatenate([dp / n / self.max_dpos, w / self.max_drot, [self.grip]])

    def _ramped_speed(self) -> float | None:
        """A move's speed this tick: a trapezoid, up and down at ``controller.move_accel``; None for a set target
        (approached at the controller's top speed)."""
        if self._speed is None:
            return None
        acc, dt = self.c.move_accel, self.dt
        left = float(np.linalg.norm(self.state.target - self.state.cmd_pos))
        v = min(self._speed, self._v + acc * dt, math.sqrt(2.0 * acc * left))
        self._v = max(v, acc * dt)  # never stalls short of the goal
        return self._v

    def _set(self, pos: Sequence[float], yaw: float | None, speed: float | None) -> None:
        self.state.target = np.asarray(pos, float).copy()
        if yaw is not None:
            self.yaw = self._heading(float(yaw), self.state.target)
        self._speed = speed
        self._v = 0.0

    def _heading(self, yaw: float, pos: np.ndarray) -> float:
        """Of the two half-turn equivalents of ``yaw``, the nearer to the current heading, unless it leaves the wrist
        short of room along the way to ``pos`` (or on a tie, when the one with more room wins)."""
        near = self.yaw + wrap(yaw - self.yaw, 180.0)
        if self.planner is None:
            return near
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
        st = self.state
        start, goal = st.cmd_pos.copy(), np.asarray(pos, float)
        k = max(1, math.ceil(max(float(np.linalg.norm(goal - start)) / WAYPOINT[0],
                                 abs(heading - self._cyaw) / WAYPOINT[1])))
        poses = [(start + (goal - start) * i / k, hand_down(self._cyaw + (heading - self._cyaw) * i / k))
                 for i in range(1, k + 1)]
        return self.planner.wrist_room(st.joints_cmd, poses)

    # -------------------------------------------------------------- commands
    def _at_goal(self) -> bool:
        st = self.state
        return (float(np.linalg.norm(st.cmd_pos - st.target)) < _AT_GOAL[0]
                and rotation_angle(st.cmd_rot, hand_down(self.yaw)) < _AT_GOAL[1])

    def _move(self, cmd: Move) -> Iterator[Action]:
        st = self.state
        self._set(cmd.pos, cmd.yaw, float(cmd.speed))
        dist = float(np.linalg.norm(st.target - st.cmd_pos))
        limit = dist / max(float(cmd.speed), 1e-6) + 2.0  # the commanded pose arrives in dist / speed (+ turning)
        t0 = st.time
        while not self._at_goal() and st.time - t0 < limit:
            yield self._action()
            if self.stalled:
                break  # out of reach: the controller has stopped where it could
        rot_tol = self.c.move_rot_tol
        t = 0.0
        while True:
            left = float(np.linalg.norm(st.hand_pos - st.target))
            if (left <= cmd.settle_tol and rotation_angle(st.hand_rot, hand_down(self.yaw)) <= rot_tol) \
                    or t >= cmd.max_settle:
                return left
            yield self._action()
            t += self.dt

    def _wait(self, seconds: float) -> Iterator[Action]:
        for _ in range(max(1, int(round(float(seconds) / self.dt)))):
            yield self._action()

    @property
    def commanded_opening(self) -> float:
        """The finger-to-finger width (m) the fingers are being driven to."""
        return (1.0 - self.grip) * self.finger_max

    def command_opening(self, width: float) -> None:
        """Drive the fingers towards a finger-to-finger ``width`` (m) from the next tick; force-limited."""
        w = max(0.0, min(2.0 * self.finger_max, float(width)))
        self.grip = float(np.clip(1.0 - w / self.finger_max, -1.0, 1.0))

    def _open(self, cmd: Open) -> Iterator[Action]:
        """Open at ``gripper.close_speed`` from where the fingers are driven: a squeeze released at once lets one pad
        go first, and the other drags the object along by its friction."""
        goal = 2.0 * self.finger_max if cmd.width is None else float(cmd.width)
        w, t = self.commanded_opening, 0.0
        rate = self.gp.close_speed * self.dt
        while w < goal - 1e-12:
            w = min(goal, w + rate)
            self.command_opening(w)
            yield self._action()
            t += self.dt
        self.command_opening(goal)
        yield from self._wait(max(self.dt, cmd.seconds - t))

    def _grip(self, cmd: Grip) -> Iterator[Action]:
        """Close at ``gripper.close_speed`` to ``2 * force / finger_kp`` inside the object: the finger servo is then
        a spring pressing with about ``force``; a finger that meets an off-centre object first pushes it along."""
        f = self.gp.grip_force if cmd.force is None else float(cmd.force)
        goal = max(0.0, float(cmd.width) - 2 * f / self.gp.finger_kp)
        w, t = self.state.opening, 0.0
        rate = self.gp.close_speed * self.dt
        while w > goal:
            w = max(goal, w - rate)
            self.command_opening(w)
            yield self._action()
            t += self.dt
        self.command_opening(goal)
        yield from self._wait(max(0.1, cmd.seconds - t))
        return self.state.opening


def drive(driver: MotionDriver, proprioception: Callable[[], Obs], step: Callable[[Action], Any]) -> Any:
    """Run a started driver to the end: each tick, the proprioception, the driver's action, one ``step`` of the robot.

    Returns:
        The process's return value.
    """
    while True:
        action = driver.next_action(proprioception())
        if action is None:
            return driver.result
        step(action)


def run_commands(robot: Any, params: SimParams, process: Any, perception: Any = None,
                 **hooks: Any) -> tuple[MotionDriver, Any]:
    """Carry out a process (a generator of commands) or a plain sequence of commands on ``robot`` to the end.

    Args:
        robot: A robot (:func:`wbm_gen.sim.robots.make_robot`).
        params: Simulation parameters.
        process: A generator of commands, or a sequence of them (their outcomes are returned in order).
        perception: What ``Observe`` commands read.
        hooks: ``on_phase`` / ``on_report`` of the :class:`MotionDriver`.

    Returns:
        (the driver, the process's return value).
    """
    if not isinstance(process, Generator):
        commands = list(process)

        def sequence():
            out = []
            for c in commands:
                out.append((yield c))
            return out
        process = sequence()
    driver = MotionDriver(robot.spec(), params, perception, robot.planner(), **hooks)
    driver.start(process)
    return driver, drive(driver, robot.proprioception, robot.step)
