"""The Panda's drives as a real Franka's: joint impedance, motor torque limits with gravity inside, identified friction.

Applied to the Panda's spec (:func:`.kinematics.panda_spec`) before it is attached anywhere, from the ``arm``
section of ``sim.yaml``:

- each arm actuator is a joint impedance, ``tau = K (q_d - q) - D dq`` (MuJoCo's position actuator with
  ``kv``, integrated implicitly), ``K`` libfranka's default joint impedance and ``D`` the damping that makes each
  joint critically damped (``damping_ratio``) on its own inertia at the ready pose. Its controller leads the set
  point by ``(D / K) dq_d``, which makes the law ``K (q_d - q) + D (dq_d - dq)`` (:mod:`..control.arm`);
- gravity compensation is the motors' (``actgravcomp``: MuJoCo adds it to the actuator force) and the sum is
  clamped to the motor's torque limit (``actfrcrange``): the firmware's gravity is paid out of the same 87 / 12 N m;
- joint friction is Gaz et al.'s identification as Coulomb plus viscous (:mod:`.friction`), not the package's
  100 N m s/rad of damping (which capped the arm's speed for free);
- each joint carries its drive's reflected inertia (``armature``).
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import numpy as np

from ..world.common import import_mujoco
from ..world.params import ArmParams
from .friction import coulomb_viscous

#: Each finger's continuous grasp force limit comes from ``arm.max_grasp_force``; fingers keep their spring servo.
_FINGERS = ("finger_left", "finger_right")


@lru_cache(maxsize=4)
def _link_inertia_at_ready(joints: tuple[str, ...]) -> tuple[float, ...]:
    """Diagonal of the bare Panda's joint-space inertia (kg m^2) at Franka's ready pose, without armature."""
    from .kinematics import READY, ZERO_OFFSET, panda_spec

    mj = import_mujoco()
    model = panda_spec().compile()
    data = mj.MjData(model)
    for n, q, off in zip(joints, READY, ZERO_OFFSET):
        data.qpos[model.joint(n).qposadr[0]] = q - off
    mj.mj_forward(model, data)
    M = np.zeros((model.nv, model.nv))
    mj.mj_fullM(model, data, M)
    return tuple(float(M[model.joint(n).dofadr[0], model.joint(n).dofadr[0]]) for n in joints)


def joint_inertia(arm: ArmParams, joints: tuple[str, ...] | None = None) -> np.ndarray:
    """Each arm joint's own inertia (kg m^2) at the ready pose: the links' (the joint-space inertia's diagonal) plus
    the drive's reflected inertia. ``joints``: the Panda spec's arm joint names (default :data:`.kinematics.ARM_JOINTS`)."""
    from .kinematics import ARM_JOINTS

    return np.asarray(_link_inertia_at_ready(tuple(joints or ARM_JOINTS))) + np.asarray(arm.armature)


def joint_damping(arm: ArmParams, joints: tuple[str, ...] | None = None) -> np.ndarray:
    """The impedance's damping ``D`` (N m s/rad) per joint: ``2 zeta sqrt(K M_ii)``, ``M_ii`` :func:`joint_inertia`."""
    return 2.0 * arm.damping_ratio * np.sqrt(np.asarray(arm.joint_stiffness) * joint_inertia(arm, joints))


def apply_drives(spec: Any, arm: ArmParams, joints: tuple[str, ...]) -> None:
    """Give the Panda spec's arm ``joints`` (base to wrist) and their actuators a real Franka's drives (module docstring)."""
    K = np.asarray(arm.joint_stiffness, float)
    D = joint_damping(arm, joints)
    actuators = {a.target: a for a in spec.actuators}
    for i, name in enumerate(joints):
        j = spec.joint(name)
        fc, fv = coulomb_viscous(arm.friction_p1[i], arm.friction_p2[i], arm.friction_p3[i], arm.friction_fit_speed)
        # MuJoCo 4: damping is a polynomial in the speed; its first coefficient is the viscous one
        j.frictionloss, j.damping, j.armature = fc, [fv, 0.0, 0.0], float(arm.armature[i])
        j.actgravcomp = True
        j.actfrclimited = True
        j.actfrcrange = [-arm.max_joint_torque[i], arm.max_joint_torque[i]]
        a = actuators[name]
        a.gainprm[0] = K[i]
        a.biasprm[0], a.biasprm[1], a.biasprm[2] = 0.0, -K[i], -D[i]
        # the joint's limit clamps actuator plus gravity; a clamp on the actuator alone would let gravity ride free
        a.forcelimited = False
        # the set point leads the joint by (D / K) dq_d near a limit too; the joint's own range stops the arm
        a.ctrllimited = False
    for name in _FINGERS:
        j = spec.joint(name)
        j.actgravcomp = True
        j.actfrclimited = True
        j.actfrcrange = [-arm.max_grasp_force[0], arm.max_grasp_force[0]]
