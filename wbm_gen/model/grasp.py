"""The gripper's predefined grasps and the volumes its fingers sweep.

A grasp closes the two fingers along one world axis onto the two opposite
faces of the brick, centred on the faces. Each finger sweeps a box beside its
face: ``clearance + finger_thickness`` deep away from the face,
``finger_width`` wide along the face, from ``grip_depth`` below the brick's top
face up to the top of everything (the fingers come down from above). A grasp
is possible only if the brick, plus clearance on both sides, fits in the
gripper's ``max_opening``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Sequence

from .geometry import footprint, penetration, quarter_turns
from .profile import WorkspaceProfile
from .task import Brick

Box = tuple[float, float, float, float, float, float]  # xmin, ymin, zmin, xmax, ymax, zmax

#: Grasp axes in the order they are tried: fingers closing along world x, then along world y.
AXES = ("x", "y")


@dataclass(frozen=True)
class Grasp:
    """One predefined grasp of a brick.

    Attributes:
        axis: World axis the fingers close along (``x`` or ``y``).
        opening: Finger-to-finger distance when open (m).
        fingers: The two finger volumes (boxes) the grasp needs free.
        approach: Unit approach direction of the hand (always from above).
    """

    axis: str
    opening: float
    fingers: tuple[Box, Box]
    approach: tuple[float, float, float] = (0.0, 0.0, -1.0)


def grasps(brick: Brick, profile: WorkspaceProfile, top: float = math.inf) -> list[Grasp]:
    """The predefined grasps of ``brick`` that fit the profile's gripper opening.

    Args:
        brick: The brick, at its pose.
        profile: Workspace profile (gripper dimensions, body gap, layer height).
        top: Height the finger volumes extend up to (default: unbounded).

    Returns:
        Grasps in :data:`AXES` order; empty if the brick fits the opening along neither axis.
    """
    g = profile.gripper
    f = footprint(brick, profile)
    z_top = brick.pos[2] + profile.layer_height
    z0 = z_top - g.grip_depth
    depth = g.clearance + g.finger_thickness
    out: list[Grasp] = []
    for axis in AXES:
        if axis == "x":
            width = f.xmax - f.xmin
            cy = (f.ymin + f.ymax) / 2
            a: Box = (f.xmin - depth, cy - g.finger_width / 2, z0, f.xmin, cy + g.finger_width / 2, top)
            b: Box = (f.xmax, cy - g.finger_width / 2, z0, f.xmax + depth, cy + g.finger_width / 2, top)
        else:
            width = f.ymax - f.ymin
            cx = (f.xmin + f.xmax) / 2
            a = (cx - g.finger_width / 2, f.ymin - depth, z0, cx + g.finger_width / 2, f.ymin, top)
            b = (cx - g.finger_width / 2, f.ymax, z0, cx + g.finger_width / 2, f.ymax + depth, top)
        opening = width + 2 * g.clearance
        if opening <= g.max_opening + 1e-12:
            out.append(Grasp(axis, opening, (a, b)))
    return out


def blockers(grasp: Grasp, boxes: Iterable[tuple[str, Box]], tol: float) -> list[str]:
    """Names of the bodies (name, box) that a grasp's finger volumes penetrate by more than ``tol``."""
    hit = []
    for name, box in boxes:
        if penetration(grasp.fingers[0], box) > tol or penetration(grasp.fingers[1], box) > tol:
            hit.append(name)
    return hit


def free_grasp(brick: Brick, others: Sequence[tuple[str, Box]], profile: WorkspaceProfile) -> Grasp | None:
    """The first grasp of ``brick`` whose fingers are free of every body in ``others``, or None."""
    tol = profile.tolerances.contact
    for gr in grasps(brick, profile):
        if not blockers(gr, others, tol):
            return gr
    return None


def hand_yaw(axis: str) -> float:
    """Heading (deg) of a hand whose fingers close along world ``axis`` (``x`` -> 0, ``y`` -> 90)."""
    return 0.0 if axis == "x" else 90.0


def closing_axis_local(axis: str, brick_yaw: float) -> str:
    """The brick-local axis (``x`` | ``y``) the fingers close on when they close along world ``axis``
    on a brick at ``brick_yaw`` (a quarter turn swaps the two)."""
    return axis if quarter_turns(brick_yaw) % 2 == 0 else ("y" if axis == "x" else "x")
