"""The limits report: how close a run drove the Panda to a real Franka's limits, and every time it went past one.

The runner's, like the event monitor (:mod:`.events`): it reads the simulator after every physics step and
never tells the robot anything. Per arm joint it keeps the peak of

- ``velocity``: the measured joint speed (rad/s) and the commanded one (the trajectory's set point);
- ``acceleration`` and ``jerk``: the commanded motion's (rad/s^2, rad/s^3), which is what the Franka
  interface checks a command against (a measured jerk is the contacts' noise);
- ``torque``: the motor torque the joint asked for, the impedance's plus the gravity compensation (N m), before
  the drive's clamp: a real Franka's firmware pays gravity out of the same budget;
- ``torque_rate``: how fast the applied torque changed (N m/s), reported beside libfranka's 1,000 N m/s but not
  checked: that limit binds torque commands a user sends in torque-control mode, and this arm runs the
  Franka's own joint impedance, whose torques answer contacts within a step (its motion's share, inertia times
  commanded jerk, is kept inside the limit by the trajectory generator, :mod:`..control.trajectory`);

and in Cartesian space the fingertips' commanded ``translation`` and ``rotation`` velocity, acceleration and jerk
(finite differences of the set point's forward kinematics, physics step by physics step), and the ``grasp_force``
(N, the larger finger drive's force). Each peak comes with its ratio to the limit in ``sim.yaml``'s ``arm``
section. A step past a limit is an event ``limit_exceeded`` (its ``brick`` field names the quantity and joint,
its value the ratio), never a silent clamp.
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from ..world.common import import_mujoco
from ..control.cartesian import rates
from .events import Event

#: Joint quantities, in the order of their limits in :meth:`LimitsMonitor.__init__`.
JOINT_QUANTITIES = ("velocity", "velocity_cmd", "acceleration", "jerk", "torque", "torque_rate")
#: Those a crossing of is ``limit_exceeded`` (module docstring: why not the torque rate).
CHECKED = ("velocity", "velocity_cmd", "acceleration", "jerk", "torque")
#: Cartesian quantities: (translation | rotation) x (velocity, acceleration, jerk).
CARTESIAN_QUANTITIES = tuple(f"{k}_{d}" for k in ("translation", "rotation")
                             for d in ("velocity", "acceleration", "jerk"))
#: Derivatives need this many earlier samples: the first steps of a run have none.
_WARMUP = 3


class LimitsMonitor:
    """Peaks and limit crossings of the Panda in a scene (module docstring); call it after every physics step.

    Each call only copies the step's readings into a buffer; every control period's worth of steps (and at
    :meth:`report`) they are worked through at once: a per-step Python check cost more than the physics.

    Args:
        scene: The task scene (its ``params.arm_params`` are the limits).
        controller: The Panda's :class:`~..control.arm.ArmController` (its set point and its handles).
        arm: Other limits to hold the run to (default the scene's).
    """

    def __init__(self, scene: Any, controller: Any, arm: Any = None):
        self.model, self.data = scene.model, scene.data
        self.ctl = controller
        a = arm or scene.params.arm_params
        self.names = [n.split("/")[-1] for n in controller.robot.arm_joints]
        self._dofs = np.array([self.model.joint(n).dofadr[0] for n in controller.robot.arm_joints])
        self._acts, self._fingers = controller._act, controller._fact
        self.dt = float(self.model.opt.timestep)
        rate = np.full(len(self.names), float(a.max_torque_rate))
        self.joint_limits = np.array([a.max_joint_velocity, a.max_joint_velocity, a.max_joint_acceleration,
                                      a.max_joint_jerk, a.max_joint_torque, rate], float)
        self.cart_limits = np.array(list(a.max_translation) + list(a.max_rotation), float)
        self.grasp_limit = float(a.max_grasp_force[0])
        self.joint_peaks = np.zeros_like(self.joint_limits)
        self.cart_peaks = np.zeros(6)
        self.grasp_peak = 0.0
        self._merge_gap = float(scene.params.events_params.merge_gap)
        self.events: list[Event] = []
        self._open: dict[str, Event] = {}
        self._mj = import_mujoco()
        self._fk = self._mj.MjData(controller.robot.model)
        self._fk_qpos = controller.robot.arm_qpos
        self._site = controller.robot.model.site(controller.robot.ee_site).id
        self._batch = b = max(1, int(controller.substeps))
        nj = len(self.names)
        # one row per physics step of the batch, filled in place (no array made per step)
        self._t = np.zeros(b)
        self._qvel, self._q, self._dq, self._ddq, self._tau, self._act_f, self._grav = (np.zeros((b, nj)) for _ in range(7))
        self._grip = np.zeros((b, len(self._fingers)))
        self._k = 0
        # the last three steps before the batch (positions, rotations, joint accelerations, torques): differences
        # run on across batches
        self._hp, self._hR = np.zeros((0, 3)), np.zeros((0, 3, 3))
        self._hddq, self._htau = np.zeros((0, nj)), np.zeros((0, nj))

    def __call__(self) -> None:
        d, sp, k = self.data, self.ctl.setpoint, self._k
        self._t[k] = d.time
        dofs, acts = self._dofs, self._acts
        d.qvel.take(dofs, out=self._qvel[k])
        self._q[k], self._dq[k], self._ddq[k] = sp.q, sp.dq, sp.ddq
        d.qfrc_actuator.take(dofs, out=self._tau[k])
        d.actuator_force.take(acts, out=self._act_f[k])
        d.qfrc_gravcomp.take(dofs, out=self._grav[k])
        d.actuator_force.take(self._fingers, out=self._grip[k])
        self._k = k + 1
        if self._k >= self._batch:
            self._flush()

    def _flush(self) -> None:
        n, self._k = self._k, 0
        if n == 0:
            return
        t, qvel, q, dq, ddq, tau = self._t[:n], self._qvel[:n], self._q[:n], self._dq[:n], self._ddq[:n], self._tau[:n]
        want = self._act_f[:n] + self._grav[:n]
        grasp = np.abs(self._grip[:n]).max(axis=1)
        dt, h = self.dt, len(self._hddq)
        nj = len(self.names)
        # joints: (quantity, step, joint)
        vals = np.zeros((len(JOINT_QUANTITIES), n, nj))
        vals[0], vals[1], vals[2], vals[4] = np.abs(qvel), np.abs(dq), np.abs(ddq), np.abs(want)
        all_ddq, all_tau = np.concatenate([self._hddq, ddq]), np.concatenate([self._htau, tau])
        if len(all_ddq) >= 2:
            vals[3, -(len(all_ddq) - 1):] = (np.abs(np.diff(all_ddq, axis=0)) / dt)[-n:]
            vals[5, -(len(all_tau) - 1):] = (np.abs(np.diff(all_tau, axis=0)) / dt)[-n:]
        if h == 0:
            # a run's first steps start from a command set at rest: no rate across the start
            vals[3, :_WARMUP] = vals[5, :_WARMUP] = 0.0
        self._hddq, self._htau = all_ddq[-3:].copy(), all_tau[-3:].copy()
        # Cartesian: the fingertips' set point by forward kinematics at each step
        m, f = self.ctl.robot.model, self._fk
        p, R = np.zeros((n, 3)), np.zeros((n, 3, 3))
        for k in range(n):
            f.qpos[self._fk_qpos] = q[k]
            self._mj.mj_kinematics(m, f)
            p[k], R[k] = f.site_xpos[self._site], f.site_xmat[self._site].reshape(3, 3)
        hp = len(self._hp)
        cart = rates(np.concatenate([self._hp, p]), np.concatenate([self._hR, R]), dt, hp)
        if hp == 0:
            cart[:_WARMUP] = 0.0
        self._hp, self._hR = np.concatenate([self._hp, p])[-3:], np.concatenate([self._hR, R])[-3:]
        np.maximum(self.joint_peaks, vals.max(axis=1), out=self.joint_peaks)
        np.maximum(self.cart_peaks, cart.max(axis=0), out=self.cart_peaks)
        self.grasp_peak = max(self.grasp_peak, float(grasp.max()))
        over = vals[:len(CHECKED)] / self.joint_limits[:len(CHECKED), None, :]
        for qi, k, j in zip(*np.nonzero(over > 1.0)):
            self._note(f"{JOINT_QUANTITIES[qi]} {self.names[j]}", float(t[k]), float(over[qi, k, j]))
        cover = cart / self.cart_limits
        for k, c in zip(*np.nonzero(cover > 1.0)):
            self._note(CARTESIAN_QUANTITIES[c], float(t[k]), float(cover[k, c]))
        for k in np.flatnonzero(grasp > self.grasp_limit):
            self._note("grasp_force", float(t[k]), float(grasp[k] / self.grasp_limit))

    def _note(self, what: str, t: float, ratio: float) -> None:
        ev = self._open.get(what)
        if ev is not None and t - ev.t1 <= self._merge_gap:
            ev.t1, ev.value = t, max(ev.value, ratio)
            return
        ev = Event("limit_exceeded", what, t, t, ratio, "")
        self._open[what] = ev
        self.events.append(ev)

    def report(self, cut_backs: Sequence[Any] = ()) -> dict[str, Any]:
        """The peaks and their ratios to the limits (rounded for a run record); ``worst`` is the largest checked ratio.

        Args:
            cut_backs: The controller's ``cut_back`` events (:class:`~..control.arm.ControlEvent`): ticks whose step the
                limits cut back, counted as ``cut_back`` (ticks, and the simulated seconds they span at 20 Hz).
        """
        self._flush()
        joints = {}
        for j, name in enumerate(self.names):
            joints[name] = {q: {"peak": round(float(self.joint_peaks[i, j]), 4),
                                "ratio": round(float(self.joint_peaks[i, j] / self.joint_limits[i, j]), 4)}
                            for i, q in enumerate(JOINT_QUANTITIES)}
        cart = {q: {"peak": round(float(self.cart_peaks[k]), 4),
                    "ratio": round(float(self.cart_peaks[k] / self.cart_limits[k]), 4)}
                for k, q in enumerate(CARTESIAN_QUANTITIES)}
        worst = max([(v["ratio"], f"{q} {n}") for n, qs in joints.items() for q, v in qs.items() if q in CHECKED]
                    + [(v["ratio"], q) for q, v in cart.items()]
                    + [(self.grasp_peak / self.grasp_limit, "grasp_force")])
        return {"joints": joints, "cartesian": cart,
                "grasp_force": {"peak": round(self.grasp_peak, 3), "ratio": round(self.grasp_peak / self.grasp_limit, 4)},
                "worst": {"ratio": round(float(worst[0]), 4), "what": worst[1]},
                "exceeded": len(self.events),
                "cut_back": {"ticks": len(cut_backs), "seconds": round(len(cut_backs) * self.ctl.dt, 3)}}
