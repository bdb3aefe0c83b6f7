"""Event monitor: what went wrong physically during a run, read from the simulator beside the executor.

The monitor is the runner's, not the executor's: it reads true brick states and contacts
every ``events.check_every`` physics steps and records

- ``brick_fast``: a brick's centre moving faster than ``events.max_speed``;
- ``left_workspace``: a brick outside the table's extent or below its top;
- ``hand_contact``: the robot (the hand or a finger; on the Panda also any arm link) touching a brick other than
  the one the current state handles, in every executor state (see below);
- ``unreachable`` / ``joint_limit``: the arm's controller missed its goal (whatever stopped it), or pinned a
  joint on its limit while still reaching the goal (added at the end, from the controller's events; the
  brick field names the joints on their limits);
- ``mujoco_warning``: a MuJoCo warning (added at the end, from the warning counters).

Which brick the robot may touch. The executor names, with every ``Phase(state, brick)``, the one brick the state
handles: the step's brick while it is grasped (``pregrasp`` ... ``lift``), held (``move``, ``observe_held``,
a ``press`` through the grip), let go (``release``) or pressed with closed fingers (``press`` after a set-down,
``repress``: at the plan's press location, on that brick's top face); in ``straighten`` the placed brick pressed
back down where it rests (one ``Phase`` per brick pressed). A robot contact with that brick is expected; a
contact with any other brick is a ``hand_contact``, a press included: a press onto a brick's top necessarily
touches that brick, touching its neighbours is a collision. In ``observe`` (the robot stands and looks) and
``park`` the robot handles no brick: every contact is an event, the step's own brick too. A contact is a robot
geom against a brick geom: the held brick against its neighbours is brick on brick, never a robot contact. A
pressing state covers all of its press, the closed fingers' move across to the press location too. A state
that names no brick (the env's ``policy``: the monitor cannot know what a policy means to handle) expects none.

Press forces. In a pressing state (:data:`PRESSING`) the monitor also records the push the robot puts on the
brick it presses: the downward component of the net contact force of every robot-on-that-brick contact
(``mj_contactForce``, read only: the simulation is not changed), one record per ``Phase`` of a pressing state
(:attr:`EventMonitor.presses`, :class:`Press`; a set-down and the press after it are two), with its peak over
the checks. With the hand still it is what the wrist sensor stops carrying (less a held brick's weight, which the
executor tares off; ``tests/sim/test_events.py``). The net vertical force, not the sum of normal forces:
through the grip the pads' normals are horizontal (the squeeze) and the push goes through friction; with closed
fingers on a top face the two are the same. It is sampled at the checks (10 ms), so a spike between two checks
is missed; the executor reads its wrist once per 50 ms control tick and so sees a lower peak.

Consecutive detections of one (kind, brick) are one event with its first and last time and
the peak value. The executor never sees any of it: it decides from perception and
proprioception alone.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from ..world.compose import TABLE_X
from ..world.scene import import_mujoco

#: Executor states that press a brick (the one the state names): the robot's push on it is recorded.
PRESSING = ("press", "search", "repress", "straighten")
#: Executor states in which the robot handles no brick: any robot-brick contact is an event.
HANDS_OFF = ("observe", "park")


def robot_body_ids(scene) -> list[int]:
    """Body ids of the scene's robot: the hand's, or the Panda's links and fingers (``Scene.robot_body_ids``)."""
    return list(scene.robot_body_ids())


@dataclass
class Event:
    """One event.

    Attributes:
        kind: ``brick_fast`` | ``left_workspace`` | ``hand_contact`` | ``joint_limit`` | ``unreachable``
            | ``mujoco_warning``.
        brick: The brick concerned (for a warning, the warning's name; for a controller event, the joints at
            their limits, comma-separated).
        t0: First simulated time seen (s).
        t1: Last simulated time seen (s).
        value: Peak speed (m/s) | peak distance outside (m) | checks the contact was seen in | the controller's
            largest goal error (m) | the warning count.
        state: The executor state at ``t0`` (with the brick it handles), e.g. ``move 2x2_brick_3``.
    """

    kind: str
    brick: str
    t0: float
    t1: float
    value: float
    state: str = ""

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "brick": self.brick, "t0": round(self.t0, 3), "t1": round(self.t1, 3),
                "value": round(self.value, 4), "state": self.state}

    def line(self) -> str:
        """A short human line, e.g. ``brick_fast 2x2_brick_3 2.41 m/s at 12.3 s (straighten)``."""
        unit = {"brick_fast": " m/s", "left_workspace": " m out", "hand_contact": " checks",
                "joint_limit": " m goal error", "unreachable": " m goal error"}.get(self.kind, "")
        where = f" ({self.state})" if self.state else ""
        return f"{self.kind} {self.brick} {self.value:.3g}{unit} at {self.t0:.2f} s{where}"


@dataclass
class Press:
    """The robot's push on the brick one pressing state presses, from the true contacts.

    Attributes:
        state: ``press`` | ``repress`` | ``straighten``.
        brick: The brick pressed (for a press through the grip: the held brick).
        t0: When the state was entered (s).
        t1: When it was left (s).
        force_n: Peak downward force of the robot on the brick (N; net over its contacts with it; negative when
            the robot only ever held it up, 0 when it never touched it).
        t_peak: When the peak was seen (s), None if the robot never touched the brick.
        checks: Checks the robot was seen touching the brick in.
    """

    state: str
    brick: str
    t0: float
    t1: float
    force_n: float = 0.0
    t_peak: float | None = None
    checks: int = 0

    def to_dict(self) -> dict[str, Any]:
        return {"state": self.state, "brick": self.brick, "t0": round(self.t0, 3), "t1": round(self.t1, 3),
                "force_n": round(self.force_n, 3), "t_peak": None if self.t_peak is None else round(self.t_peak, 3),
                "checks": self.checks}


class EventMonitor:
    """Watches a scene while it runs; call it after every physics step.

    Args:
        scene: The simulated scene.
    """

    def __init__(self, scene):
        self.scene = scene
        m = scene.model
        ev = scene.params.events
        self.max_speed = float(ev["max_speed"])
        self.every = max(1, int(ev["check_every"]))
        self.gap = float(ev["merge_gap"])
        self._names = list(scene.bricks)
        self._bodies = np.array([scene.bricks[n] for n in self._names], dtype=int)
        self._dof = np.array([int(m.jnt_dofadr[m.body_jntadr[b]]) for b in self._bodies], dtype=int)
        #: Each brick's linear-velocity dofs, (bricks, 3): the speed check indexes them all at once.
        self._vel = self._dof[:, None] + np.arange(3)
        hand = robot_body_ids(scene)
        self._is_hand = np.zeros(m.nbody, bool)
        self._is_hand[hand] = True
        #: Whether each geom is the robot's (its body's flag): the contact check maps contact geoms in one index.
        self._geom_hand = self._is_hand[m.geom_bodyid]
        #: Each body's brick index, -1 for a body that is no brick.
        self._is_brick = np.full(m.nbody, -1, int)
        self._is_brick[self._bodies] = np.arange(len(self._bodies))
        tx, ty, _ = scene.params.table["size"]
        top = scene.profile.assembly_z - float(scene.params.plate["thickness"])
        # a brick off the table's top or below it has left
        self._box = (TABLE_X - tx, TABLE_X + tx, -ty, ty, top - 0.01)
        #: The box's lower corner (x, y, lowest z) and its upper x and y, for the quick in-box test.
        self._lo = np.array([TABLE_X - tx, -ty, top - 0.01])
        self._hi = np.array([TABLE_X + tx, ty])
        self.events: list[Event] = []
        #: One record per pressing state entered, in order (see the module docstring).
        self.presses: list[Press] = []
        self._press: Press | None = None
        self._open: dict[tuple[str, str], Event] = {}
        self._n = 0
        self.state = ""
        self.brick = ""
        #: The index of the brick the robot may touch now (the state's), -1 for none.
        self._touch = -1
        self._contact_force = import_mujoco().mj_contactForce
        self._f6 = np.zeros(6)
        #: (time, "state brick") whenever the executor entered a state: where a later-added event happened.
        self._phases: list[tuple[float, str]] = []

    def phase(self, state: str, brick: str) -> None:
        """The executor entered ``state`` handling ``brick``: the robot may touch it (none in :data:`HANDS_OFF`)."""
        t = float(self.scene.data.time)
        self._end_press(t)
        self.state, self.brick = state, brick
        k = self._names.index(brick) if brick in self._names else -1
        self._touch = -1 if state in HANDS_OFF else k
        if state in PRESSING:
            self._press = Press(state, brick, t, t)
        self._phases.append((t, f"{state} {brick}".strip()))

    def _end_press(self, t: float) -> None:
        if self._press is not None:
            self._press.t1 = t
            self.presses.append(self._press)
            self._press = None

    def state_at(self, t: float) -> str:
        """The executor state (with its brick) at simulated time ``t``, e.g. ``press 2x2_brick_3``."""
        return self._state_at(t)

    def _state_at(self, t: float) -> str:
        k = bisect.bisect_right([p[0] for p in self._phases], t) - 1
        return self._phases[k][1] if k >= 0 else ""

    def _note(self, kind: str, brick: str, t: float, value: float, state: str | None = None) -> None:
        ev = self._open.get((kind, brick))
        if ev is not None and t - ev.t1 <= self.gap:
            ev.t1, ev.value = t, (ev.value + value if kind == "hand_contact" else max(ev.value, value))
            return
        ev = Event(kind, brick, t, t, value, f"{self.state} {self.brick}".strip() if state is None else state)
        self._open[(kind, brick)] = ev
        self.events.append(ev)

    def __call__(self) -> None:
        self._n += 1
        if self._n % self.every:
            return
        d = self.scene.data
        t = float(d.time)
        # the speed as np.linalg.norm computes it (the square root of the summed squares), in fewer numpy calls:
        # this check runs every few physics steps and mostly finds nothing
        q = d.qvel[self._vel]
        v = np.sqrt(np.add.reduce(q * q, axis=1))
        if (v > self.max_speed).any():
            for k in np.flatnonzero(v > self.max_speed):
                self._note("brick_fast", self._names[k], t, float(v[k]))
        p = d.xpos[self._bodies]
        # a brick is outside (some distance out > 0) exactly when a coordinate passes a bound: only then are the
        # distances worked out
        if (p < self._lo).any() or (p[:, :2] > self._hi).any():
            x0, x1, y0, y1, zmin = self._box
            out = np.maximum.reduce([x0 - p[:, 0], p[:, 0] - x1, y0 - p[:, 1], p[:, 1] - y1, zmin - p[:, 2]])
            for k in np.flatnonzero(out > 0):
                self._note("left_workspace", self._names[k], t, float(out[k]))
        if d.ncon:
            self._contacts(d, t)

    def _contacts(self, d, t: float) -> None:
        """Robot-brick contacts now: other bricks than the state's are events; in a press, the push on it."""
        g = d.contact.geom[:d.ncon]
        hand = self._geom_hand[g]
        pair = hand[:, 0] ^ hand[:, 1]
        if not pair.any():
            return
        rows = np.flatnonzero(pair)
        robot_first = hand[rows, 0]
        b = self.scene.model.geom_bodyid[g[rows]]
        bricks = self._is_brick[np.where(robot_first, b[:, 1], b[:, 0])]
        for k in {int(x) for x in bricks[(bricks >= 0) & (bricks != self._touch)]}:
            self._note("hand_contact", self._names[k], t, 1.0)
        if self._press is not None and self._touch >= 0:
            on = bricks == self._touch
            if on.any():
                self._pushed(d, t, rows[on], robot_first[on])

    def _pushed(self, d, t: float, rows: np.ndarray, robot_first: np.ndarray) -> None:
        """Add the net downward force of contacts ``rows`` (robot against the pressed brick) to the press record."""
        m, f6, frame = self.scene.model, self._f6, d.contact.frame
        fz = 0.0
        for i, first in zip(rows, robot_first):
            self._contact_force(m, d, int(i), f6)
            # f6[:3] is in the contact frame (rows of ``frame``: the normal, from geom1 to geom2, then two
            # tangents) and acts on geom2; its world z is the frame's z column against it
            up = float(f6[0] * frame[i, 2] + f6[1] * frame[i, 5] + f6[2] * frame[i, 8])
            # the force on the brick is +up when the robot is geom1, -up when the brick is; a push is its downward part
            fz += -up if first else up
        pr = self._press
        pr.checks += 1
        if pr.t_peak is None or fz > pr.force_n:
            pr.force_n, pr.t_peak = fz, t

    def finish(self, warnings: dict[str, int], control: Sequence[Any] = ()) -> list[Event]:
        """The events of the run, the arm controller's events (``control``, :class:`.controller.ControlEvent`s,
        merged like the monitor's own) and MuJoCo ``warnings`` (name -> count) appended; the last press closed."""
        t = float(self.scene.data.time)
        self._end_press(t)
        for ce in control:
            # a goal missed is ``unreachable`` whatever stopped it (the joints on their limits are named); a joint
            # on its clamp while the goal was still reached is a ``joint_limit`` hit
            # on its clamp while the goal was still reached is a ``joint_limit`` hit
            kind = "joint_limit" if ce.goal_reached else "unreachable"
            self._note(kind, ",".join(ce.joints), float(ce.time), float(ce.error), self._state_at(float(ce.time)))
        for name, n in sorted(warnings.items()):
            self.events.append(Event("mujoco_warning", name, t, t, float(n), ""))
        return self.events
