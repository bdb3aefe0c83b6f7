"""The Panda's identified joint friction, as MuJoCo models friction: Coulomb (``frictionloss``) plus viscous (``damping``).

Gaz et al. (IEEE RA-L 2019) identified each joint's friction on a real Panda as a sigmoid of the joint speed,
``tau_f(v) = p1 / (1 + exp(-p2 (v + p3))) - p1 / (1 + exp(-p2 p3))`` (zero at rest, saturating at about
``+-p1 / 2``). MuJoCo has no sigmoid friction; its joint friction is a Coulomb part (``frictionloss``, a
constraint, so it holds a joint still below it) and a viscous part (``damping``). :func:`coulomb_viscous`
fits ``fc * sign(v) + fv * v`` to the sigmoid by least squares over the speeds the arm moves at.
"""

from __future__ import annotations

import numpy as np


def sigmoid_friction(v: np.ndarray | float, p1: float, p2: float, p3: float) -> np.ndarray:
    """Gaz et al.'s friction torque (N m) at joint speed ``v`` (rad/s)."""
    from scipy.special import expit  # the logistic 1 / (1 + exp(-x)), without overflow for a steep sigmoid

    v = np.asarray(v, float)
    return p1 * expit(p2 * (v + p3)) - p1 * expit(p2 * p3)


def coulomb_viscous(p1: float, p2: float, p3: float, max_speed: float, samples: int = 2001) -> tuple[float, float]:
    """Coulomb torque ``fc`` (N m) and viscous coefficient ``fv`` (N m s/rad) fitting the sigmoid over ``|v| <= max_speed``.

    The fit weighs every speed in the range alike (a uniform grid of ``samples`` speeds); both come out >= 0
    (a friction that pushes a joint along would be a motor).

    Raises:
        ValueError: ``max_speed`` is not > 0.
    """
    if not max_speed > 0:
        raise ValueError(f"the friction fit needs a speed range > 0 rad/s, not {max_speed}")
    v = np.linspace(-max_speed, max_speed, samples)
    v = v[v != 0.0]
    A = np.column_stack([np.sign(v), v])
    (fc, fv), *_ = np.linalg.lstsq(A, sigmoid_friction(v, p1, p2, p3), rcond=None)
    return max(0.0, float(fc)), max(0.0, float(fv))
