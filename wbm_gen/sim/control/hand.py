"""The idealised hand's controller: the arm's 20 Hz delta-pose actions carried out by a mocap target.

The same action semantics as :mod:`.arm` (``[dx, dy, dz, dax, day, daz, grip]`` in [-1, 1], at most
``max_dpos`` and ``max_drot`` per tick, added to the *commanded* fingertip pose; ``grip`` -1 open .. +1
closed), with no arm: the hand is a free body welded (softly) to a mocap target, which moves in a straight
line from the last commanded pose to the new one over the control period. Its fingertip frame is the
Panda's (z out of the hand, x the closing axis), so a policy or the motion driver cannot tell the two
apart by their commands. Nothing is ever out of reach: there are no events.
"""

from __future__ import annotations

from typing import Any, Callable, Sequence

import numpy as np

from ..world.params import SimParams
from .arm import ControlEvent, as_action
from .stepping import Stepping

#: The hand body's frame to its fingertip frame (and back): a half turn about x (the body's z is up).
FLIP = np.diag([1.0, -1.0, -1.0])


def _mat_to_quat(R: np.ndarray) -> np.ndarray:
    from ..world.scene import import_mujoco

    q = np.zeros(4)
    import_mujoco().mju_mat2Quat(q, np.asarray(R, float).reshape(-1))
    return q


def _quat_to_mat(q: Sequence[float]) -> np.ndarray:
    from ..world.scene import import_mujoco

    R = np.zeros(9)
    import_mujoco().mju_quat2Mat(R, np.asarray(q, float))
    return R.reshape(3, 3)


class HandController(Stepping):
    """Delta end-effector pose + gripper control of the mocap hand (see the module docstring).

    Args:
        model: The scene's model.
        view: The hand's view of the simulator (its body, mocap target, finger joints and actuators).
        params: Simulation parameters (the ``controller`` section's rates and scales).
        step_physics: Advances the physics one timestep.
    """

    def __init__(self, model: Any, view: Any, params: SimParams, step_physics: Callable[[], None] | None = None):
        import mink

        self._exp = lambda w: mink.SO3.exp(w).as_matrix()
        c = params.controller_params
        self.model, self.view, self.c = model, view, c
        self.hz = c.control_hz
        self.substeps = max(1, int(round(1.0 / (self.hz * model.opt.timestep))))
        self.max_dpos, self.max_drot = c.max_dpos, c.max_drot
        self._step_physics = step_physics
        self._mocap = int(model.body_mocapid[model.body("hand_target").id])
        self._hand = model.body("hand").id
        self.finger_qpos = np.array([model.joint(n).qposadr[0] for n in ("finger_left", "finger_right")])
        self._fact = np.array([model.actuator(n).id for n in ("finger_left", "finger_right")])
        self.finger_max = float(model.actuator_ctrlrange[self._fact[0]][1])
        self.events: list[ControlEvent] = []
        self.actions = 0
        self.cmd_pos = view.mocap_pos[self._mocap]
        self.cmd_rot = _quat_to_mat(view.mocap_quat[self._mocap]) @ FLIP
        self._from = (self.cmd_pos.copy(), self.cmd_rot.copy())
        q = _mat_to_quat(self.cmd_rot @ FLIP)
        self._quats = (q, q)
        self._phase = self.substeps
        self.grip = float(np.clip(1.0 - float(view.qpos[self.finger_qpos].sum()) / self.finger_max, -1.0, 1.0))

    @property
    def dt(self) -> float:
        """Control period (s)."""
        return self.substeps * float(self.model.opt.timestep)

    @property
    def time(self) -> float:
        """Simulated time (s)."""
        return self.view.time

    def measured_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """The hand's fingertip point (the hand body's origin) and fingertip frame."""
        v = self.view
        return v.xpos[self._hand], _quat_to_mat(v.xquat[self._hand]) @ FLIP

    def apply(self, action: Sequence[float]) -> list[ControlEvent]:
        """Set a new goal from ``action`` (no physics step): the mocap target's line for this tick, the fingers."""
        a = as_action(action)
        self._from = (self.cmd_pos.copy(), self.cmd_rot.copy())
        self.cmd_pos = self.cmd_pos + a[:3] * self.max_dpos
        w = a[3:6] * self.max_drot
        if np.any(w):
            self.cmd_rot = self._exp(w) @ self.cmd_rot
        self.grip = float(a[6])
        self.view.ctrl[self._fact] = self.finger_max * (1.0 - self.grip) / 2.0
        q0, q1 = _mat_to_quat(self._from[1] @ FLIP), _mat_to_quat(self.cmd_rot @ FLIP)
        self._quats = (q0, q1 if float(q0 @ q1) >= 0.0 else -q1)
        self._phase = 0
        self.actions += 1
        return []

    def substep(self) -> None:
        """Before a physics step: the mocap target one step further along this tick's line."""
        k = min(self._phase + 1, self.substeps)
        a = k / self.substeps
        p0 = self._from[0]
        v = self.view
        v.mocap_pos[self._mocap] = p0 + a * (self.cmd_pos - p0)
        q0, q1 = self._quats
        q = (1.0 - a) * q0 + a * q1
        v.mocap_quat[self._mocap] = q / np.linalg.norm(q)
        self._phase = k
