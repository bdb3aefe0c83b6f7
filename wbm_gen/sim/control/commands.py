"""The commands an executor yields to the motion driver, and what each one returns.

An executor is a generator: it yields one of these, the driver (:mod:`.driver`) carries it out over as many
20 Hz control ticks as it takes, and sends back its outcome (``None`` where nothing is returned). Reading
the robot's proprioception (hand pose, fingers, wrist force, clock) needs no command: the driver's
:class:`~.driver.RobotState` is updated at every tick.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence


@dataclass(frozen=True)
class Move:
    """Move the hand in a straight line at ``speed`` (m/s), turning to ``yaw`` (deg; None keeps it) along the way,
    then let it settle (position within ``settle_tol`` m, heading within the controller's ``move_rot_tol``, at most
    ``max_settle`` s). Returns the measured hand-to-goal distance (m) at the end."""

    pos: Sequence[float]
    yaw: float | None = None
    speed: float = 0.25
    settle_tol: float = 0.001
    max_settle: float = 0.4


@dataclass(frozen=True)
class SetTarget:
    """Set the hand's goal at once (approached at the controller's top speed while later commands run). Takes no
    time; returns None."""

    pos: Sequence[float]
    yaw: float | None = None


@dataclass(frozen=True)
class Wait:
    """Hold the commands for ``seconds`` (at least one control tick). Returns None."""

    seconds: float


@dataclass(frozen=True)
class Open:
    """Open the fingers to ``width`` m (None: fully) at the gripper's closing speed, ``seconds`` in all. Returns None."""

    width: float | None = None
    seconds: float = 0.25


@dataclass(frozen=True)
class Grip:
    """Close on an object ``width`` m wide with ``force`` N per finger (None: ``gripper.grip_force``), ``seconds``
    in all (at least 0.1 s after the fingers stop). Returns the finger opening (m) at the end."""

    width: float
    force: float | None = None
    seconds: float = 0.3


@dataclass(frozen=True)
class Close:
    """Close the fingers fully and wait ``seconds``. Returns the finger opening (m)."""

    seconds: float = 0.25


@dataclass(frozen=True)
class Observe:
    """Ask the perception for ``names`` (None: every brick in view). Takes no time; returns
    ``{name: Observed}``."""

    names: Sequence[str] | None = None


@dataclass(frozen=True)
class Phase:
    """The executor enters ``state`` handling ``brick``: the one brick the robot may touch in it (the step's brick
    grasped, held, let go or pressed; in ``straighten`` the placed brick pressed, one ``Phase`` per press). For
    whoever watches: the runner's event monitor tells expected contacts from collisions by it. Takes no time;
    returns None."""

    state: str
    brick: str = ""


@dataclass(frozen=True)
class Report:
    """A plan step is done: ``outcome`` is its record (for whoever watches: progress, diagnostics). Takes no time;
    returns None."""

    outcome: Any


Command = Move | SetTarget | Wait | Open | Grip | Close | Observe | Phase | Report
