"""One policy-driven episode on the Panda scene: what :mod:`wbm_gen.env` steps, observes and scores.

The Gymnasium environment (:mod:`wbm_gen.env`) never imports mujoco; this module holds everything
that touches the simulator for it:

- :func:`add_policy_cameras`: an ``agentview`` camera (fixed, in front of the robot, looking at both
  plates) and an ``eye_in_hand`` camera (on link 7 beside the hand, looking along the fingers), the
  two views robosuite/LIBERO policies observe;
- :class:`PolicyEpisode`: the task's Panda scene (:func:`.panda.build_panda_scene`) with those cameras,
  the 20 Hz delta-pose controller (:class:`.controller.ArmController`), the runner's event monitor and a
  perception module; :meth:`PolicyEpisode.step` applies one action, :meth:`~PolicyEpisode.proprioception`,
  :meth:`~PolicyEpisode.perceived` and :meth:`~PolicyEpisode.images` are what an observation may hold,
  :meth:`~PolicyEpisode.final_state` the scorer's input (the simulator's true poses, as the runner's).

A policy never sees the simulator: the environment builds its observations from proprioception,
perception (state mode) and camera images (rgb mode) only.
"""

from __future__ import annotations

import dataclasses
from typing import Any, Sequence

import numpy as np

from ..model.final_state import FinalState
from ..model.profile import WorkspaceProfile, load_profile
from ..model.task import Task
from ..sim.control.arm import ArmController, ControlEvent
from ..sim.world.params import SimParams, load_sim_params
from ..sim.sensors.perception import ORACLE, Observed, make_perception
from ..sim.robots.kinematics import PREFIX, build_robot
from ..sim.world.scene import import_mujoco
from ..sim.sensors.cameras import AGENTVIEW, CAMERAS, EYE_IN_HAND, add_policy_cameras  # noqa: F401  (re-exported)

class PolicyEpisode:
    """A task's Panda scene stepped by 20 Hz actions, with cameras, events and perception.

    Args:
        task: The task (with ``initial_blocks``: the bricks start on the pick plates).
        profile, params: Workspace profile and simulation parameters (default: the shipped ones).
        perception: ``oracle`` | ``noisy`` (:mod:`.perception`), seeded from ``seed`` and ``key``.
        seed, key, pose_noise_mm, yaw_noise_deg: As for :func:`.perception.make_perception`.
        width, height: Camera image size (pixels).
    """

    def __init__(self, task: Task, profile: WorkspaceProfile | None = None, params: SimParams | None = None, *,
                 perception: str = ORACLE, seed: int | None = None, key: str = "", pose_noise_mm: float = 0.0,
                 yaw_noise_deg: float = 0.0, width: int = 128, height: int = 128):
        from ..sim.run.events import EventMonitor
        from ..sim.robots.panda import build_panda_scene

        self.profile = profile or load_profile()
        self.params = params or load_sim_params()
        self.scene = build_panda_scene(task, self.profile, self.params,
                                       edit=lambda spec: add_policy_cameras(spec, self.profile))
        m = self.scene.model
        self.monitor = EventMonitor(self.scene)
        # the monitor cannot know which brick a policy means to handle: every robot-brick contact is an event
        self.monitor.phase("policy", "")
        robot = self.scene.robot
        self.ctl = ArmController(m, self.scene.data, build_robot(self.profile, base=robot.base), self.params,
                                 self.monitor)
        self.perception = make_perception(perception, self.scene, seed=seed, key=key, pose_noise_mm=pose_noise_mm,
                                          yaw_noise_deg=yaw_noise_deg)
        self._q = np.array([m.joint(n).qposadr[0] for n in robot.arm_joints])
        self._dq = np.array([m.joint(n).dofadr[0] for n in robot.arm_joints])
        self._fq = np.array([m.joint(n).qposadr[0] for n in robot.finger_joints])
        self._force = int(m.sensor_adr[m.sensor(PREFIX + "wrist_force").id])
        self._torque = int(m.sensor_adr[m.sensor(PREFIX + "wrist_torque").id])
        self.wrist_range = tuple(float(v) for v in m.joint(robot.arm_joints[-1]).range)
        self.width, self.height = int(width), int(height)
        self._renderer = None
        self._depth = self._seg = None

    # ------------------------------------------------------------------ facts
    @property
    def bricks(self) -> list[str]:
        """Brick names in the scene, in the task's ``initial_blocks`` order."""
        return list(self.scene.bricks)

    @property
    def time(self) -> float:
        """Simulated time (s)."""
        return float(self.scene.data.time)

    def robot_spec(self) -> dict[str, Any]:
        """What a policy may know of the robot: its rates, action scales, gripper stroke and wrist range."""
        c = self.ctl
        return {"control_hz": c.hz, "physics_timestep": float(self.scene.model.opt.timestep),
                "substeps": c.substeps, "max_dpos": c.max_dpos, "max_drot": c.max_drot,
                "max_opening": 2 * c.finger_max, "wrist_joint_range": list(self.wrist_range)}

    # ---------------------------------------------------------------- control
    def step(self, action: Sequence[float]) -> list[ControlEvent]:
        """One 20 Hz control step (:meth:`.controller.ArmController.step`): the action's events."""
        return self.ctl.step(action)

    # ------------------------------------------------------------ observation
    def proprioception(self) -> dict[str, np.ndarray]:
        """The robot's own state, robosuite's names: fingertip pose (quaternion x, y, z, w), fingers, joints,
        and the wrist force/torque (sensor frame, z up when the hand points down)."""
        d = self.scene.data
        pos, R = self.ctl.measured_pose()
        q = np.zeros(4)
        import_mujoco().mju_mat2Quat(q, R.reshape(-1))
        sd = d.sensordata
        return {"robot0_eef_pos": pos, "robot0_eef_quat": np.array([q[1], q[2], q[3], q[0]]),
                "robot0_gripper_qpos": d.qpos[self._fq].copy(), "robot0_joint_pos": d.qpos[self._q].copy(),
                "robot0_joint_vel": d.qvel[self._dq].copy(),
                "robot0_eef_force": np.array(sd[self._force:self._force + 3]),
                "robot0_eef_torque": np.array(sd[self._torque:self._torque + 3])}

    def perceived(self) -> dict[str, Observed]:
        """Every brick as the perception module reports it now (the true state never leaves this module)."""
        return self.perception.observe()

    def images(self, cameras: Sequence[str] = CAMERAS, depth: bool = False,
               segmentation: bool = False) -> dict[str, np.ndarray]:
        """``<camera>_image`` (H, W, 3) uint8 per camera; with ``depth`` ``<camera>_depth`` (H, W, 1) float32 m,
        with ``segmentation`` ``<camera>_segmentation`` (H, W, 1) int32 geom ids (-1: background).

        Raises:
            SimError: no OpenGL backend (set MUJOCO_GL=egl or osmesa).
        """
        r = self._get_renderer()
        d = self.scene.data
        out: dict[str, np.ndarray] = {}
        for cam in cameras:
            r.update_scene(d, camera=cam)
            out[f"{cam}_image"] = r.render().copy()
            if depth:
                r.enable_depth_rendering()
                out[f"{cam}_depth"] = r.render().astype(np.float32)[..., None]
                r.disable_depth_rendering()
            if segmentation:
                r.enable_segmentation_rendering()
                out[f"{cam}_segmentation"] = r.render()[..., :1].astype(np.int32)
                r.disable_segmentation_rendering()
        return out

    def _get_renderer(self):
        if self._renderer is None:
            from ..model.errors import SimError

            try:
                self._renderer = import_mujoco().Renderer(self.scene.model, height=self.height, width=self.width)
            except Exception as exc:  # the GL context is created here; say what to set
                raise SimError(f"cannot create an OpenGL context ({exc}); set MUJOCO_GL=egl or MUJOCO_GL=osmesa "
                               "before starting Python") from None
        return self._renderer

    def close(self) -> None:
        """Free the renderer (osmesa prints a ctypes error at exit if it is left open)."""
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    # ---------------------------------------------------------------- outcome
    def events(self) -> list[dict[str, Any]]:
        """The monitor's events so far (fast or lost bricks, robot-brick contacts), as dicts."""
        return [ev.to_dict() for ev in self.monitor.events]

    def warnings(self) -> dict[str, int]:
        """MuJoCo warnings so far (name -> count)."""
        return self.scene.warnings()

    def final_state(self, key: str, system: str, wall_s: float = 0.0,
                    planning_s: float | None = None) -> FinalState:
        """The state now in the scorer's format (the runner's :func:`.runner.final_state_of`: every brick's
        simulated pose, whether the robot touches one), naming ``system``."""
        from ..sim.run.runner import RAN, RunRecord, final_state_of

        rec = RunRecord(key, None, "", RAN, wall_s=wall_s, planning_s=planning_s, robot="panda",
                        perception={"name": self.perception.name})
        return dataclasses.replace(final_state_of(self.scene, rec), system=system)
