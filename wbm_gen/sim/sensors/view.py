"""A whitelisting view of the simulator: what a robot's own drivers may read and write, and nothing else.

Whatever drives the arm (the controller, the robot's proprioception) gets a :class:`SimView`, never the
``MjData``: the robot's own joints (``qpos``, ``qvel``), actuators (``ctrl``), sensors (``sensordata``),
sites (``site_xpos``, ``site_xmat``), bodies (``xpos``, ``xquat``), mocap targets and the clock. An index
outside the robot's entries raises :class:`HonestyError`, and so does any other attribute of the state
(``geom_xpos``, ``xipos``, ``cfrc_ext``, ``contact`` ...). The view keeps the state's whitelisted arrays
privately (no attribute holds the ``MjData``), and it is not an ``MjData``, so MuJoCo functions that read
the state (``mj_contactForce``) cannot be called with it. Checking an index costs one lookup in a mask of
the robot's rows: the controller reads and writes through the view at every physics step.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Iterable

import numpy as np

class HonestyError(RuntimeError):
    """Robot-side code reached for simulator state that is not the robot's own.

    A bug in the toolkit or in a robot added to it, never a user's mistake: so not a ``WbmError`` (those are
    one-line refusals); it surfaces as a traceback.
    """


@dataclass(frozen=True)
class Allowed:
    """The robot's own entries of the simulator state, by array.

    Attributes:
        qpos: Addresses into ``qpos`` of the robot's joints.
        qvel: Addresses into ``qvel`` (dofs) of the robot's joints.
        ctrl: Actuator ids of the robot.
        sensordata: Addresses into ``sensordata`` of the robot's sensors.
        site: Site ids on the robot.
        body: Body ids of the robot.
        mocap: Mocap ids the robot is driven by.
    """

    qpos: frozenset[int] = field(default_factory=frozenset)
    qvel: frozenset[int] = field(default_factory=frozenset)
    ctrl: frozenset[int] = field(default_factory=frozenset)
    sensordata: frozenset[int] = field(default_factory=frozenset)
    site: frozenset[int] = field(default_factory=frozenset)
    body: frozenset[int] = field(default_factory=frozenset)
    mocap: frozenset[int] = field(default_factory=frozenset)


def robot_entries(model: Any, *, joints: Iterable[str] = (), actuators: Iterable[str] = (),
                  sensors: Iterable[str] = (), sites: Iterable[str] = (), bodies: Iterable[str] = (),
                  mocap_bodies: Iterable[str] = ()) -> Allowed:
    """The :class:`Allowed` entries of the named joints, actuators, sensors, sites and bodies of ``model``."""
    qpos, qvel, sens = set(), set(), set()
    for n in joints:
        j = model.joint(n)
        width = {0: 7, 1: 4, 2: 1, 3: 1}[int(j.type[0])]
        dofs = {0: 6, 1: 3, 2: 1, 3: 1}[int(j.type[0])]
        qpos.update(range(int(j.qposadr[0]), int(j.qposadr[0]) + width))
        qvel.update(range(int(j.dofadr[0]), int(j.dofadr[0]) + dofs))
    for n in sensors:
        s = model.sensor(n)
        sens.update(range(int(s.adr[0]), int(s.adr[0]) + int(s.dim[0])))
    mocap = {int(model.body_mocapid[model.body(n).id]) for n in mocap_bodies}
    return Allowed(frozenset(qpos), frozenset(qvel), frozenset(model.actuator(n).id for n in actuators),
                   frozenset(sens), frozenset(model.site(n).id for n in sites),
                   frozenset(model.body(n).id for n in bodies), frozenset(mocap))


class _Guarded:
    """An array of the state of which only some rows may be read (and, if writable, written).

    Args:
        array: The simulator's array (a view of its memory: reads and writes go through to the state).
        writable: Whether the robot may write its rows.
        rows: The robot's rows.
        what: The array's name, for messages.
    """

    __slots__ = ("_array", "_writable", "_rows", "_ok", "_what")

    def __init__(self, array: np.ndarray, writable: bool, rows: frozenset[int], what: str):
        self._array, self._writable, self._rows, self._what = array, writable, rows, what
        # which rows are the robot's, indexed exactly as the array is: the check of every read and write (each
        # physics step reads and writes a few) costs one index of this mask, not a set built from an arange
        self._ok = np.zeros(len(array), bool)
        self._ok[sorted(rows)] = True

    def _check(self, idx: Any) -> None:
        try:
            ok = self._ok[idx]
        except IndexError:
            pass  # out of bounds, or not a 1-D index: the full check below raises as numpy would
        else:
            if np.count_nonzero(ok) == ok.size:  # every row picked is the robot's (ndarray.all costs twice this)
                return
        picked = np.arange(len(self._array))[idx]
        bad = sorted({int(i) for i in np.ravel(picked)} - self._rows)
        if bad:
            raise HonestyError(f"{self._what}[{bad[0]}] is not the robot's own: a robot reads only its own "
                               f"joints, actuators, sensors, sites and bodies")

    def __getitem__(self, idx: Any) -> Any:
        self._check(idx)
        v = self._array[idx]
        return v.copy() if isinstance(v, np.ndarray) else v

    def __setitem__(self, idx: Any, value: Any) -> None:
        if not self._writable:
            raise HonestyError(f"{self._what} is read-only for a robot")
        self._check(idx)
        self._array[idx] = value

    def writer(self, idx: Any):
        """A function that writes ``value`` to the rows ``idx`` (checked once, here): for a controller that writes
        the same rows every physics step.

        Raises:
            HonestyError: the array is read-only, or ``idx`` picks a row that is not the robot's.
        """
        if not self._writable:
            raise HonestyError(f"{self._what} is read-only for a robot")
        self._check(idx)
        array, rows = self._array, np.array(idx, copy=True)

        def write(value: Any) -> None:
            array[rows] = value
        return write

    def __len__(self) -> int:
        return len(self._array)

    def __array__(self, *args: Any, **kwargs: Any):
        raise HonestyError(f"{self._what} cannot be read whole by a robot: index its own entries")

    def __iter__(self):
        raise HonestyError(f"{self._what} cannot be read whole by a robot: index its own entries")


class SimView:
    """The robot's window on the simulator state (see the module docstring).

    Args:
        data: The simulator state (kept in a closure).
        allowed: The robot's own entries.
    """

    __slots__ = ("_arrays", "_clock")

    def __init__(self, data: Any, allowed: Allowed):
        spec = {"qpos": ("qpos", allowed.qpos, False), "qvel": ("qvel", allowed.qvel, False),
                "ctrl": ("ctrl", allowed.ctrl, True), "sensordata": ("sensordata", allowed.sensordata, False),
                "site_xpos": ("site_xpos", allowed.site, False), "site_xmat": ("site_xmat", allowed.site, False),
                "xpos": ("xpos", allowed.body, False), "xquat": ("xquat", allowed.body, False),
                "mocap_pos": ("mocap_pos", allowed.mocap, True), "mocap_quat": ("mocap_quat", allowed.mocap, True)}
        # each array is taken from the data once: an MjData's arrays are views of its fixed buffers, so the views
        # stay the state's for the data's life (and getattr per read was a tenth of a guarded read)
        arrays = {k: _Guarded(getattr(data, src), w, rows, k) for k, (src, rows, w) in spec.items()}
        object.__setattr__(self, "_arrays", arrays)
        object.__setattr__(self, "_clock", lambda: float(data.time))

    @property
    def time(self) -> float:
        """Simulated time (s): a robot has a clock."""
        return self._clock()

    def __getattr__(self, name: str) -> Any:
        arrays = object.__getattribute__(self, "_arrays")
        if name in arrays:
            return arrays[name]
        raise HonestyError(f"the simulator's {name!r} is not the robot's to read: a robot sees its own joints, "
                           f"actuators, sensors, sites and bodies and the clock only")

    def __setattr__(self, name: str, value: Any) -> None:
        raise HonestyError(f"a robot cannot set {name!r} on the simulator view")
