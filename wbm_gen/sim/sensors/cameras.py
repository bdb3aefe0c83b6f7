"""The policy cameras: a fixed ``agentview`` in front of the robot and an ``eye_in_hand`` on its wrist (robosuite/LIBERO
names), and their renderer (:class:`CameraRenderer`, kept across episodes that render alike)."""

from __future__ import annotations

import math
from typing import Any, Sequence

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


#: The camera perception's fixed overhead RGB-D camera (:mod:`.camera_perception`).
RGBD_OVERHEAD = "rgbd_overhead"


def add_perception_camera(spec: Any, profile: WorkspaceProfile, params: Any = None) -> None:
    """Add the overhead RGB-D camera :data:`RGBD_OVERHEAD` to a scene spec (any robot): ``perception.mount_height``
    above the table at ``perception.mount_xy``, looking straight down, image x along world x, with the sensor's
    vertical field of view. Only scenes observed by the camera perception get it (other models stay as they are).

    Args:
        spec: The composed ``MjSpec`` (pass as ``build_scene(..., edit=lambda s: add_perception_camera(s, prof))``).
        profile: Workspace profile (the table height is the assembly plate's).
        params: Simulation parameters; default the shipped ones.
    """
    from ..world.params import load_sim_params

    pp = (params or load_sim_params()).perception_params
    x, y = pp.mount_xy
    # the identity orientation: a MuJoCo camera looks along its -z, its image x is world x and its up world y
    spec.worldbody.add_camera(name=RGBD_OVERHEAD, pos=[float(x), float(y), profile.assembly_z + pp.mount_height],
                              quat=[1.0, 0.0, 0.0, 0.0], fovy=pp.vfov)


#: MjModel arrays that differ between two builds of one task with its bricks laid out apart (jittered): initial
#: placements and what is derived from them. MuJoCo's scene update reads none of them for fixed cameras and
#: lights (it takes poses from the data), so a renderer made for one such build draws the other exactly alike.
_PLACEMENT = frozenset({"body_pos", "body_quat", "qpos0", "qpos_spring", "body_invweight0", "dof_M0",
                        "dof_invweight0", "dof_length", "cam_poscom0", "light_poscom0"})


def render_digest(model: Any) -> str:
    """A digest of everything of ``model`` a picture can depend on: every array but the :data:`_PLACEMENT` ones
    (those too if a camera or light follows a centre of mass), the names, and the visual, statistic and option
    settings."""
    import hashlib

    h = hashlib.sha256()
    moving = bool(np.any(model.cam_mode) or np.any(model.light_mode))
    for name in sorted(dir(model)):
        if name.startswith("_") or (name in _PLACEMENT and not moving):
            continue
        value = getattr(model, name, None)
        if isinstance(value, np.ndarray):
            h.update(name.encode())
            h.update(str((value.dtype, value.shape)).encode())
            h.update(np.ascontiguousarray(value).tobytes())
    for part in ("vis", "stat", "opt"):
        h.update(repr(getattr(model, part)).encode())
    return h.hexdigest()


class CameraRenderer:
    """Pictures of a scene's cameras through one ``mujoco.Renderer`` (its GL context and MuJoCo render context),
    kept from one scene to the next while they render alike (:func:`render_digest`).

    Making a renderer uploads every mesh (the Panda's are 130,000 triangles) and its first pictures compile
    llvmpipe's shaders: about half a second of an rgb-mode environment reset, saved when the next episode lays out
    the same task.

    Args:
        width, height: Picture size (pixels).
    """

    def __init__(self, width: int, height: int):
        self.width, self.height = int(width), int(height)
        self._renderer: Any = None
        self._digest: str | None = None

    def _for(self, model: Any) -> Any:
        if self._renderer is not None and self._digest is not None and self._model is not model:
            if render_digest(model) != self._digest:
                self.close()
            else:
                self._model = model
        if self._renderer is None:
            from ...model.errors import SimError

            try:
                self._renderer = import_mujoco().Renderer(model, height=self.height, width=self.width)
            except Exception as exc:  # the GL context is created here; say what to set
                raise SimError(f"cannot create an OpenGL context ({exc}); set MUJOCO_GL=egl or MUJOCO_GL=osmesa "
                               "before starting Python") from None
            self._model, self._digest = model, render_digest(model)
        return self._renderer

    def images(self, model: Any, data: Any, cameras: Sequence[str] = CAMERAS, depth: bool = False,
               segmentation: bool = False) -> dict[str, np.ndarray]:
        """``<camera>_image`` (H, W, 3) uint8 per camera; with ``depth`` ``<camera>_depth`` (H, W, 1) float32 m,
        with ``segmentation`` ``<camera>_segmentation`` (H, W, 1) int32 geom ids (-1: background).

        Raises:
            SimError: no OpenGL backend (set MUJOCO_GL=egl or osmesa).
        """
        r = self._for(model)
        out: dict[str, np.ndarray] = {}
        for cam in cameras:
            r.update_scene(data, camera=cam)
            out[f"{cam}_image"] = r.render()
            if depth:
                r.enable_depth_rendering()
                out[f"{cam}_depth"] = r.render().astype(np.float32)[..., None]
                r.disable_depth_rendering()
            if segmentation:
                r.enable_segmentation_rendering()
                out[f"{cam}_segmentation"] = r.render()[..., :1].astype(np.int32)
                r.disable_segmentation_rendering()
        return out

    def close(self) -> None:
        """Free the renderer (osmesa prints a ctypes error at exit if it is left open)."""
        if self._renderer is not None:
            self._renderer.close()
        self._renderer = self._digest = None
        self._model = None
