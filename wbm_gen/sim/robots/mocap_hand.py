"""Mocap-driven parallel-jaw gripper: move the hand, open and close the fingers, stepping the physics.

:class:`Robot` is the interface the executor drives a robot through (move the hand to a pose,
open / close / grip, proprioception: the hand pose as commanded and as measured, the finger
width, the wrist force/torque); :class:`GripperControl` implements it for today's idealised
hand, and an arm implements the same methods.
"""

from __future__ import annotations

import math
from typing import Callable, Protocol, Sequence

import numpy as np

from ...model.rotation import yaw_of_quat, yaw_quat
from ..world.scene import Scene


class Robot(Protocol):
    """What an executor may command and read on a robot: nothing else of the simulator.

    Attributes:
        name: Robot name as recorded in a run (``hand``).
        max_opening: Largest finger-to-finger opening (m).
    """

    name: str
    max_opening: float

    @property
    def time(self) -> float: ...                                   # the robot's clock (s)
    @property
    def target(self) -> np.ndarray: ...                            # commanded hand position (m)
    @property
    def hand_pos(self) -> np.ndarray: ...                          # measured hand position (m)
    @property
    def hand_yaw(self) -> float: ...                               # measured hand yaw (deg)
    @property
    def opening(self) -> float: ...                                # finger width from the finger joints (m)
    def wrench(self) -> tuple[np.ndarray, np.ndarray]: ...         # wrist force (N), torque (N m), sensor frame
    def wait(self, seconds: float) -> None: ...
    def set_target(self, pos: Sequence[float], yaw: float | None = None) -> None: ...
    def move_to(self, pos: Sequence[float], yaw: float | None = None, speed: float = 0.25,
                settle_tol: float = 0.001, max_settle: float = 0.4) -> float: ...
    def open(self, width: float | None = None, seconds: float = 0.25) -> None: ...
    def grip(self, width: float, force: float | None = None, seconds: float = 0.3) -> float: ...
    def close(self, seconds: float = 0.25) -> float: ...


class GripperControl:
    """Commands for the scene's floating Franka-Hand-like gripper.

    The hand is a free body welded (softly) to a mocap target; moving the
    target drags the hand, so contact forces on the hand stay bounded and a
    press is a spring push, not a kinematic shove. The hand origin lies midway
    between the fingertips at their lower end; the fingers close along the
    hand's x axis, which is world x at yaw 0.

    Args:
        scene: The scene to drive.
        on_step: Called after every physics step (e.g. to record frames).
    """

    name = "hand"

    def __init__(self, scene: Scene, on_step: Callable[[], None] | None = None):
        self.scene = scene
        m = scene.model
        self._force = int(m.sensor_adr[m.sensor("wrist_force").id])
        self._torque = int(m.sensor_adr[m.sensor("wrist_torque").id])
        self._mocap = int(m.body_mocapid[m.body("hand_target").id])
        self._hand = m.body("hand").id
        self._jl = m.joint("finger_left").qposadr[0]
        self._jr = m.joint("finger_right").qposadr[0]
        self._al = m.actuator("finger_left").id
        self._ar = m.actuator("finger_right").id
        self.max_opening = float(m.actuator_ctrlrange[self._al][1]) * 2
        self.on_step = on_step
        self.yaw = 0.0

    # ------------------------------------------------------------------ state
    @property
    def target(self) -> np.ndarray:
        """Mocap target position (m)."""
        return self.scene.data.mocap_pos[self._mocap].copy()

    @property
    def hand_pos(self) -> np.ndarray:
        """Measured hand position (m): the hand body's own pose, nothing it holds."""
        return self.scene.data.xpos[self._hand].copy()

    @property
    def hand_yaw(self) -> float:
        """Measured hand yaw (deg)."""
        return float(yaw_of_quat(self.scene.data.xquat[self._hand]))

    @property
    def time(self) -> float:
        """Simulated time (s)."""
        return float(self.scene.data.time)

    def wrench(self) -> tuple[np.ndarray, np.ndarray]:
        """Wrist force (N) and torque (N m) the flange carries, in the hand frame (z up).

        At rest in free air the force is the hand's weight, +z; a push from below lowers it.
        """
        sd = self.scene.data.sensordata
        return np.array(sd[self._force:self._force + 3]), np.array(sd[self._torque:self._torque + 3])

    @property
    def opening(self) -> float:
        """Current finger-to-finger distance (m)."""
        d = self.scene.data
        return float(d.qpos[self._jl] + d.qpos[self._jr])

    # --------------------------------------------------------------- commands
    def _step(self, n: int = 1) -> None:
        for _ in range(n):
            self.scene.step()
            if self.on_step is not None:
                self.on_step()

    def wait(self, seconds: float) -> None:
        """Hold the current commands for ``seconds`` of simulated time."""
        self._step(max(1, int(round(seconds / self.scene.model.opt.timestep))))

    def set_target(self, pos: Sequence[float], yaw: float | None = None) -> None:
        """Place the mocap target at once (the hand follows through the weld)."""
        d = self.scene.data
        d.mocap_pos[self._mocap] = pos
        if yaw is not None:
            self.yaw = float(yaw)
            d.mocap_quat[self._mocap] = yaw_quat(yaw)

    def move_to(self, pos: Sequence[float], yaw: float | None = None, speed: float = 0.25,
                settle_tol: float = 0.001, max_settle: float = 0.4) -> float:
        """Move the target in a straight line at ``speed`` (m/s), turning the yaw along, then let the hand catch up.

        Returns:
            Remaining hand-to-target distance (m) when done.
        """
        dt = self.scene.model.opt.timestep
        start = self.target
        goal = np.asarray(pos, float)
        y0 = self.yaw
        y1 = y0 if yaw is None else float(yaw)
        dist = float(np.linalg.norm(goal - start))
        # a quarter turn takes as long as moving 0.1 m, so a held brick does not swing out
        turn_as_m = abs(y1 - y0) / 90.0 * 0.1
        n = max(1, int(math.ceil(max(dist, turn_as_m) / speed / dt)))
        for k in range(1, n + 1):
            a = k / n
            self.set_target(start + a * (goal - start), y0 + a * (y1 - y0))
            self._step()
        left = float(np.linalg.norm(self.hand_pos - goal))
        t = 0.0
        # the hand's turn lags the target's (by ~15 deg right after a quarter turn): wait for both, so fingers
        # that descend next are square to what they will squeeze
        while (left > settle_tol or self._yaw_left() > float(self.scene.params.gripper["settle_yaw"])) \
                and t < max_settle:
            self._step(5)
            t += 5 * dt
            left = float(np.linalg.norm(self.hand_pos - goal))
        return left

    def _yaw_left(self) -> float:
        """Measured hand yaw's distance from the commanded one (deg, modulo the hand's half-turn symmetry)."""
        return abs((self.hand_yaw - self.yaw + 90.0) % 180.0 - 90.0)

    @property
    def commanded_opening(self) -> float:
        """The finger-to-finger width (m) the fingers are being driven to."""
        return float(self.scene.data.ctrl[self._al]) * 2

    def command_opening(self, width: float) -> None:
        """Drive the fingers towards a finger-to-finger ``width`` (m); force-limited by the actuators."""
        half = max(0.0, min(self.max_opening, width)) / 2
        self.scene.data.ctrl[self._al] = half
        self.scene.data.ctrl[self._ar] = half

    def open(self, width: float | None = None, seconds: float = 0.25) -> None:
        """Open to ``width`` (default fully) and wait ``seconds`` in all.

        The command opens at ``gripper.close_speed`` from where it was: a squeeze released at
        once lets one pad go first and the other drags the object along by its friction.
        """
        goal = self.max_opening if width is None else width
        dt = self.scene.model.opt.timestep
        w = self.commanded_opening
        rate, t = float(self.scene.params.gripper["close_speed"]) * dt, 0.0
        while w < goal - 1e-12:
            w = min(goal, w + rate)
            self.command_opening(w)
            self._step()
            t += dt
        self.command_opening(goal)
        self.wait(max(dt, seconds - t))

    def grip(self, width: float, force: float | None = None, seconds: float = 0.3) -> float:
        """Close on an object ``width`` wide with ``force`` per finger (default ``gripper.grip_force``); returns the opening.

        The fingers aim ``2 * force / kp`` inside the object, so the position servo
        acts as a spring that presses with about ``force`` once the pads touch. The
        command closes at ``gripper.close_speed`` all the way, so a finger that meets an
        off-centre object first pushes it along instead of striking it, and the squeeze
        builds up smoothly; the grip then holds for what is left of ``seconds`` (at least
        0.1 s).
        """
        gp = self.scene.params.gripper
        f = float(gp["grip_force"]) if force is None else float(force)
        dt = self.scene.model.opt.timestep
        goal = max(0.0, width - 2 * f / float(gp["finger_kp"]))
        w, t = self.opening, 0.0
        rate = float(gp["close_speed"]) * dt
        while w > goal:
            w = max(goal, w - rate)
            self.command_opening(w)
            self._step()
            t += dt
        self.command_opening(goal)
        self.wait(max(0.1, seconds - t))
        return self.opening

    def close(self, seconds: float = 0.25) -> float:
        """Close fully (the actuators' force limit is the grip force) and wait; returns the resulting opening."""
        self.command_opening(0.0)
        self.wait(seconds)
        return self.opening
