"""The one trajectory generator between the 20 Hz joint goals and the joint impedance: jerk-limited, at the physics rate.

A real Franka takes a new joint set point every millisecond and rejects one whose velocity, acceleration or jerk
is past its limits (libfranka's ``rate_limiting.h``). Each control tick the controller hands this generator a joint
goal and the velocity the goal stream moves at; :meth:`JointTrajectory.plan` asks ruckig (Berscheid and Kroeger,
"Jerk-limited Real-time Trajectory Generation with Arbitrary Target States", RSS 2021; the ``ruckig`` package)
for the time-optimal trajectory from the current set point (position, velocity, acceleration: the command stays
continuous) to that goal, taking at least the control period, within ``limit_fraction`` of every joint's
velocity, acceleration and jerk limit. :meth:`JointTrajectory.advance` samples it every physics step. A goal that
cannot be reached within the period under the limits is not forced: the trajectory keeps to the limits, the
largest fraction of the step that fits is planned and the caller cuts its goal back to it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np

from ..world.params import ArmParams


#: The Cartesian check slows a tick's plan to no less than this fraction of the joints' limits.
_MIN_SCALE = 0.2
#: The Cartesian check looks this many control periods into a plan that runs past its tick.
_LOOK_AHEAD = 2


@dataclass(frozen=True)
class SetPoint:
    """The joint set point of one physics step: position (rad), velocity (rad/s), acceleration (rad/s^2)."""

    q: np.ndarray
    dq: np.ndarray
    ddq: np.ndarray


class JointTrajectory:
    """Jerk-limited joint set points for ``n`` joints (see the module docstring).

    Args:
        arm: The ``arm`` parameters (limits and the fraction of them planned with).
        timestep: The physics step (s) the set points are sampled at.
        period: The control period (s): the shortest time a plan takes.
    """

    def __init__(self, arm: ArmParams, timestep: float, period: float, inertia: Sequence[float] | None = None,
                 check: Callable[[list[SetPoint], int], float] | None = None):
        import ruckig

        self._ruckig = ruckig
        f = float(arm.limit_fraction)
        self.max_velocity = f * np.asarray(arm.max_joint_velocity, float)
        self.max_acceleration = f * np.asarray(arm.max_joint_acceleration, float)
        self.max_jerk = f * np.asarray(arm.max_joint_jerk, float)
        self._jerk_limit = self.max_jerk.copy()
        self._rate = f * float(arm.max_torque_rate)
        self._check = check
        n = self.max_velocity.size
        self.now = SetPoint(np.zeros(n), np.zeros(n), np.zeros(n))
        self._otg = ruckig.Ruckig(n)
        self._inp = ruckig.InputParameter(n)
        self._limits(1.0)
        if inertia is not None:
            self.set_inertia(inertia)
        # a straight line in joint space where the states allow it (ruckig falls back to time synchronisation)
        self._inp.synchronization = ruckig.Synchronization.Phase
        self._traj = ruckig.Trajectory(n)
        self.timestep, self.period = float(timestep), float(period)
        self.duration = 0.0
        self._t = 0.0
        self._hold: SetPoint | None = None
        # the plan's set points at this tick's physics steps, kept from the Cartesian check that sampled them
        self._version = 0
        self._sampled: tuple[int, list[SetPoint]] | None = None
        self._tick: list[SetPoint] = []
        self.now = SetPoint(np.zeros(n), np.zeros(n), np.zeros(n))

    def set_inertia(self, inertia: Sequence[float]) -> None:
        """Bound each joint's jerk so that inertia times jerk stays inside the drives' torque rate limit.

        ``inertia``: per joint, the row sum of the joint-space inertia's magnitudes (kg m^2) at the current pose
        (each joint's own inertia plus its coupling to the others). The arm's torque changes by about the inertia
        times the commanded jerk: libfranka's 1,000 N m/s allows a shoulder joint a sixth of its jerk limit.
        """
        self.max_jerk = np.minimum(self._jerk_limit, self._rate / np.asarray(inertia, float))
        self._inp.max_jerk = self.max_jerk.tolist()

    def reset(self, q: Sequence[float]) -> None:
        """Hold still at ``q``: no plan, zero velocity and acceleration."""
        q = np.array(q, float)
        self.now = SetPoint(q, np.zeros_like(q), np.zeros_like(q))
        self._hold = self.now
        self.duration, self._t = 0.0, 0.0
        self._tick = []

    def plan(self, goal: Sequence[float], velocity: Sequence[float]) -> float:
        """Plan from the current set point towards ``goal`` (rad), arriving with ``velocity`` (rad/s, clipped to the
        planned limit) at zero acceleration, in at least one control period.

        If the whole step cannot be made within the period, the plan is ruckig's time-optimal trajectory to the goal
        (no minimum duration), which the period ends part of the way along.

        Returns:
            ``s``: 1.0 when the goal is reached within the period; less when the limits cut the step back: how far
            along the step (its projection) the set point gets in the period (0.0 while it brakes from a motion the
            other way).
        """
        goal, velocity = np.asarray(goal, float), np.asarray(velocity, float)
        scale, s = 1.0, self._plan(goal, velocity)
        for _ in range(4):
            r = 1.0 if self._check is None else self._check(self.samples(), self.steps_per_period)
            if r <= 1.0 or scale <= _MIN_SCALE:
                break
            # a motion within every joint's limits can still turn or speed the fingertips past the arm's Cartesian
            # limits (several joints adding up): plan it again with the joints' limits scaled down by that much
            scale = max(_MIN_SCALE, scale / (r * 1.02))
            self._limits(scale)
            try:
                s = self._plan(goal, velocity)
            except RuntimeError:
                break  # the set point is already faster than the scaled limits allow: keep the last plan's limits
        self._limits(1.0)
        n = self.steps_per_period
        if self._sampled is not None and self._sampled[0] == self._version:
            self._tick = self._sampled[1][:n]
        else:
            self._tick = [self.at(k * self.timestep) for k in range(1, n + 1)]
        return s

    def samples(self) -> list[SetPoint]:
        """The current plan's set points at its physics steps: one control period's, and when the plan runs longer
        (a step cut back ends the tick mid-motion), the rest of it up to :data:`_LOOK_AHEAD` periods."""
        n = int(round(min(max(self.duration, self.period), _LOOK_AHEAD * self.period) / self.timestep))
        out = [self.at(k * self.timestep) for k in range(1, n + 1)]
        self._sampled = (self._version, out)
        return out

    @property
    def steps_per_period(self) -> int:
        """Physics steps in one control period."""
        return int(round(self.period / self.timestep))

    def _limits(self, scale: float) -> None:
        """Plan within ``scale`` of the limits (never below the set point's own speed and acceleration: ruckig
        takes no start state outside its limits)."""
        inp, now = self._inp, self.now
        self._vmax = np.maximum(scale * self.max_velocity, np.minimum(np.abs(now.dq), self.max_velocity))
        inp.max_velocity = self._vmax.tolist()
        inp.max_acceleration = np.maximum(scale * self.max_acceleration,
                                          np.minimum(np.abs(now.ddq), self.max_acceleration)).tolist()
        inp.max_jerk = (scale * self.max_jerk).tolist()

    def _plan(self, goal: np.ndarray, velocity: np.ndarray) -> float:
        start = self.now.q
        if self._try(goal, velocity):
            return 1.0
        # the step does not fit in the period: head for the goal as fast as the limits allow, to a stop there (ruckig's
        # time-optimal trajectory, no minimum duration; arriving at the stream's speed could need a run-up away from
        # it); the tick gets as far along it as it can, and the next tick's goal lies further on
        if not self._try(goal, np.zeros_like(velocity), minimum=False):
            self._stop()
        step = goal - start
        n2 = float(step @ step)
        if n2 == 0.0:
            return 0.0
        return float(np.clip((self.at(self.period).q - start) @ step / n2, 0.0, 1.0))

    def _stop(self) -> None:
        ru, inp, now = self._ruckig, self._inp, self.now
        inp.current_position, inp.current_velocity, inp.current_acceleration = (
            now.q.tolist(), now.dq.tolist(), now.ddq.tolist())
        inp.control_interface = ru.ControlInterface.Velocity
        inp.target_velocity = [0.0] * self.max_velocity.size
        inp.target_acceleration = [0.0] * self.max_velocity.size
        inp.minimum_duration = None
        try:
            if not self._calculate():
                raise RuntimeError(f"ruckig found no way to stop from {now}")
        finally:
            inp.control_interface = ru.ControlInterface.Position
        self._hold, self._t = None, 0.0
        self._version += 1
        self.duration = float(self._traj.duration)

    def _try(self, goal: np.ndarray, velocity: np.ndarray, minimum: bool = True) -> bool:
        """Plan to ``goal`` at ``velocity`` in at least the period (``minimum``; else as fast as the limits allow);
        whether it takes no longer than the period (without ``minimum``: whether a plan was found)."""
        inp, now = self._inp, self.now
        inp.current_position, inp.current_velocity, inp.current_acceleration = (
            now.q.tolist(), now.dq.tolist(), now.ddq.tolist())
        inp.target_position = goal.tolist()
        inp.target_velocity = np.clip(velocity, -self._vmax, self._vmax).tolist()
        inp.target_acceleration = [0.0] * self.max_velocity.size
        inp.minimum_duration = self.period if minimum else None
        if not self._calculate():
            # a moving target that no trajectory reaches within the limits: come to rest at the goal instead
            inp.target_velocity = [0.0] * self.max_velocity.size
            if not self._calculate():
                raise RuntimeError(f"ruckig found no trajectory from {now} to {goal.tolist()}")
        self._hold, self._t = None, 0.0
        self._version += 1
        self.duration = float(self._traj.duration)
        return self.duration <= self.period + 1e-9 or not minimum

    def _calculate(self) -> bool:
        """Whether ruckig found a trajectory for the current input (it raises on some inputs, returns errors on others)."""
        ru = self._ruckig
        try:
            return self._otg.calculate(self._inp, self._traj) in (ru.Result.Working, ru.Result.Finished)
        except (ru.RuckigError, ValueError):  # an error code the binding has no name for raises ValueError
            return False

    def at(self, t: float) -> SetPoint:
        """The planned set point ``t`` s after the plan started (its end state beyond the end)."""
        if self._hold is not None:
            return self._hold
        q, dq, ddq = self._traj.at_time(min(t, self.duration))
        return SetPoint(np.asarray(q), np.asarray(dq), np.asarray(ddq))

    def advance(self) -> SetPoint:
        """The set point one physics step on (also :attr:`now`).

        Past the plan's end with no new goal (the physics run on between ticks), a goal reached moving is not
        left to drift: the generator brings the set point to rest at it, within the limits.
        """
        # the plan's clock counts whole physics steps (k * dt, never a running sum of dt: the set points sampled for
        # the Cartesian check are the very ones the arm gets)
        k = int(round(self._t / self.timestep)) + 1
        self._t = k * self.timestep
        if self._hold is None and 1 <= k <= len(self._tick):
            self.now = self._tick[k - 1]
            return self.now
        if self._hold is None and self._t > self.duration + 1e-12:
            end = self.at(self.duration)
            if np.any(end.dq != 0.0):
                self.now = end
                self.plan(end.q, np.zeros_like(end.q))
                self._t = self.timestep
                self.now = self._tick[0] if self._tick else self.at(self._t)
                return self.now
            self._hold = end
        self.now = self.at(self._t)
        return self.now
