"""Event monitor: what went wrong physically during a run, read from the simulator beside the executor.

The monitor is the runner's, not the executor's: it reads true brick states and contacts
every ``events.check_every`` physics steps and records

- ``brick_fast``: a brick's centre moving faster than ``events.max_speed``;
- ``left_workspace``: a brick outside the table's extent or below its top;
- ``hand_contact``: the robot (the hand or a finger; on the Panda also any arm link) touching a brick other than the one the current step
  handles, outside a press (``press``, ``repress``, ``straighten``);
- ``unreachable`` / ``joint_limit``: the arm's controller missed its goal (whatever stopped it), or pinned a
  joint on its limit while still reaching the goal (added at the end, from the controller's events; the
  brick field names the joints on their limits);
- ``mujoco_warning``: a MuJoCo warning (added at the end, from the warning counters).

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

#: Executor states in which the hand may touch the structure (it is pressing on it).
PRESSING = ("press", "repress", "straighten")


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
        state: The executor state at ``t0`` (with the step's brick), e.g. ``move 2x2_brick_3``.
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
                "joint_limit": " m goal error", "unreachable": " m goal error", "cut_back": " rad short"}.get(self.kind, "")
        where = f" ({self.state})" if self.state else ""
        return f"{self.kind} {self.brick} {self.value:.3g}{unit} at {self.t0:.2f} s{where}"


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
        self._index = {int(b): k for k, b in enumerate(self._bodies)}
        self._dof = np.array([int(m.jnt_dofadr[m.body_jntadr[b]]) for b in self._bodies], dtype=int)
        #: Each brick's linear-velocity dofs, (bricks, 3): the speed check indexes them all at once.
        self._vel = self._dof[:, None] + np.arange(3)
        hand = robot_body_ids(scene)
        self._is_hand = np.zeros(m.nbody, bool)
        self._is_hand[hand] = True
        #: Whether each geom is the robot's (its body's flag): the contact check maps contact geoms in one index.
        self._geom_hand = self._is_hand[m.geom_bodyid]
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
        self._open: dict[tuple[str, str], Event] = {}
        self._n = 0
        self.state = ""
        self.brick = ""
        #: (time, "state brick") whenever the executor entered a state: where a later-added event happened.
        self._phases: list[tuple[float, str]] = []

    def phase(self, state: str, brick: str) -> None:
        """The executor entered ``state`` while handling ``brick`` (contacts with it are expected)."""
        self.state, self.brick = state, brick
        self._phases.append((float(self.scene.data.time), f"{state} {brick}".strip()))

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
        if d.ncon and self.state not in PRESSING:
            g = d.contact.geom[:d.ncon]
            hand = self._geom_hand[g]
            pair = hand[:, 0] ^ hand[:, 1]
            if pair.any():
                b = self.scene.model.geom_bodyid[g]
                other = np.where(hand[:, 0], b[:, 1], b[:, 0])[pair]
                for body in set(int(x) for x in other):
                    k = self._is_brick[body]
                    if k >= 0 and self._names[k] != self.brick:
                        self._note("hand_contact", self._names[k], t, 1.0)

    def finish(self, warnings: dict[str, int], control: Sequence[Any] = ()) -> list[Event]:
        """The events of the run, the arm controller's events (``control``, :class:`.controller.ControlEvent`s,
        merged like the monitor's own) and MuJoCo ``warnings`` (name -> count) appended."""
        for ce in control:
            # a goal missed is ``unreachable`` whatever stopped it (the joints on their limits are named); a joint
            # on its clamp while the goal was still reached is a ``joint_limit`` hit
            # on its clamp while the goal was still reached is a ``joint_limit`` hit; ``cut_back`` is the arm's motion
            # limits slowing a step (recorded, never exceeded)
            kind = ce.kind if ce.kind == "cut_back" else "joint_limit" if ce.goal_reached else "unreachable"
            self._note(kind, ",".join(ce.joints), float(ce.time), float(ce.error), self._state_at(float(ce.time)))
        t = float(self.scene.data.time)
        for name, n in sorted(warnings.items()):
            self.events.append(Event("mujoco_warning", name, t, t, float(n), ""))
        return self.events
