"""The policy cameras: a fixed ``agentview`` in front of the robot and an ``eye_in_hand`` on its wrist (robosuite/LIBERO names)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ...model.profile import WorkspaceProfile
from ..robots.kinematics import FLANGE_Z, PREFIX
from ..world.common import g6v, import_mujoco
from ..world.compose import look_at

AGENTVIEW, EYE_IN_HAND = "agentview", "eye_in_hand"
CAMERAS = (AGENTVIEW, EYE_IN_HAND)
#: The agent view: 1.3 m in front of the robot's base along its heading, 0.9 m up, looking at the
#: workspace between the assembly and the pick plates (chosen so both plates and the arm are in view).
AGENTVIEW_DISTANCE, AGENTVIEW_HEIGHT, AGENTVIEW_FOVY = 1.3, 0.9, 50.0
#: The wrist camera sits 7 cm from link 7's axis across the closing axis (clear of the hand's body, which is
#: ~6 cm thick that way and ~20 cm wide along it), 1.5 cm above the flange, looking along the fingers.
EYE_OFFSET, EYE_FOVY = 0.07, 75.0


def add_policy_cameras(spec: Any, profile: WorkspaceProfile) -> None:
    """Add the ``agentview`` and ``eye_in_hand`` cameras to a Panda scene spec (see the module docstring)."""
    base = profile.robot
    hx, hy = math.cos(math.radians(base.base_yaw)), math.sin(math.radians(base.base_yaw))
    ap = profile.assembly_plate
    picks = profile.pick_plates
    # the middle of the assembly plate and the pick plates, on the table
    xs = [(ap.xmin + ap.xmax) / 2] + [(p.xmin + p.xmax) / 2 for p in picks]
    ys = [(ap.ymin + ap.ymax) / 2] + [(p.ymin + p.ymax) / 2 for p in picks]
    target = (float(np.mean(xs)), float(np.mean(ys)), profile.assembly_z)
    pos = (base.base_pos[0] + AGENTVIEW_DISTANCE * hx, base.base_pos[1] + AGENTVIEW_DISTANCE * hy, AGENTVIEW_HEIGHT)
    right, up = np.reshape(g6v(look_at(pos, target)), (2, 3))
    quat = np.zeros(4)
    # a camera's frame: x right, y up, z backwards (it looks along -z)
    import_mujoco().mju_mat2Quat(quat, np.column_stack([right, up, np.cross(right, up)]).reshape(-1))
    spec.worldbody.add_camera(name=AGENTVIEW, pos=list(pos), quat=quat.tolist(), fovy=AGENTVIEW_FOVY)
    link7 = spec.body(f"{PREFIX}panda0_link7")
    # link 7's closing axis is its x turned +45 deg about z (robot.py: the fingertip site): offset across it
    s = math.sqrt(0.5)
    # half a turn about x: the camera's -z (its view direction) is link 7's +z, along the fingers
    link7.add_camera(name=EYE_IN_HAND, pos=[-EYE_OFFSET * s, EYE_OFFSET * s, FLANGE_Z + 0.015],
                     quat=[0.0, 1.0, 0.0, 0.0], fovy=EYE_FOVY)
