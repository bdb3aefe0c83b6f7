"""One policy-driven episode on the Panda scene: what :mod:`wbm_gen.env` steps, observes and scores.

The Gymnasium environment (:mod:`wbm_gen.env`) never imports mujoco; this module holds everything
that touches the simulator for it:

- the policy cameras (:func:`wbm_gen.sim.sensors.cameras.add_policy_cameras`): an ``agentview`` camera
  (fixed, in front of the robot, looking at both plates) and an ``eye_in_hand`` camera (on link 7 beside
  the hand, looking along the fingers), the two views robosuite/LIBERO policies observe;
- :class:`PolicyEpisode`: the task's Panda scene with those cameras, the robot
  (:class:`wbm_gen.sim.robots.panda.Panda`, the runner's, with its 20 Hz delta-pose controller), the
  runner's event monitor and a perception module; :meth:`PolicyEpisode.step` applies one action, :meth:`~PolicyEpisode.proprioception`,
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
from ..sim.control.arm import ControlEvent
from ..sim.world.params import SimParams, load_sim_params
from ..sim.sensors.perception import ORACLE, Observed, make_perception
from ..sim.sensors.cameras import (AGENTVIEW, CAMERAS, EYE_IN_HAND, CameraRenderer,  # noqa: F401  (re-exported)
                                   add_policy_cameras)

class PolicyEpisode:
    """A task's Panda scene stepped by 20 Hz actions, with cameras, events and perception.

    Args:
        task: The task (with ``initial_blocks``: the bricks start on the pick plates).
        profile, params: Workspace profile and simulation parameters (default: the shipped ones).
        perception: ``oracle`` | ``noisy`` | ``camera`` or a spec (:func:`wbm_gen.sim.sensors.perception.make_perception`),
            seeded from the episode seed ``seed``.
        width, height: Camera image size (pixels).
        renderer: The cameras' renderer to draw with (of that size; kept by the caller across episodes, it is not
            closed with this one); default: one of its own, made at the first picture.
        perception_hz: How often the perception reports (Hz; default ``env.perception_hz`` of ``params``):
            :meth:`perceived` repeats its last report in between.
    """

    def __init__(self, task: Task, profile: WorkspaceProfile | None = None, params: SimParams | None = None, *,
                 perception: Any = ORACLE, seed: int | None = None, width: int = 128, height: int = 128,
                 renderer: CameraRenderer | None = None, perception_hz: float | None = None):
        from ..sim.robots import make_robot, make_scene
        from ..sim.run.events import EventMonitor
        from ..sim.run.runner import perception_cameras, physics_with
        from ..sim.sensors.perception import perception_spec

        self.profile = profile or load_profile()
        self.params = params or load_sim_params()
        perception = perception_spec(perception)
        more = perception_cameras(perception, self.profile, self.params)

        def cameras(spec) -> None:
            add_policy_cameras(spec, self.profile)
            if more is not None:  # the camera perception's overhead RGB-D camera
                more(spec)

        self.scene = make_scene(task, self.profile, self.params, "panda", edit=cameras)
        self.monitor = EventMonitor(self.scene)
        # the monitor cannot know which brick a policy means to handle: every robot-brick contact is an event
        self.monitor.phase("policy", "")
        self.robot = make_robot(self.scene, physics_with(self.scene, self.monitor))
        self.perception = make_perception(perception, self.scene, seed=seed)
        self.width, self.height = int(width), int(height)
        self._renderer, self._owns_renderer = renderer, renderer is None
        hz = self.params.env_params.perception_hz if perception_hz is None else float(perception_hz)
        if not (np.isfinite(hz) and hz > 0):
            from ..model.errors import UsageError

            raise UsageError(f"the perception rate must be a finite number of Hz > 0, got {perception_hz!r}",
                             hint="set env.perception_hz in the simulation parameters (sim.yaml)")
        self.perception_hz = float(hz)
        #: (the perception's last report, the simulated time it was made at, when the next one is due)
        self._report: tuple[dict[str, Observed], float, float] | None = None
        #: brick name -> (its pose's bytes, the brick as observed then): see :meth:`observed_bricks`
        self._observed: dict[str, tuple[bytes, Any]] = {}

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
        return dict(self.robot.spec())

    # ---------------------------------------------------------------- control
    def step(self, action: Sequence[float]) -> list[ControlEvent]:
        """One 20 Hz control step of the robot: the action's events."""
        return self.robot.step(action)

    # ------------------------------------------------------------ observation
    def proprioception(self) -> dict[str, np.ndarray]:
        """The robot's own state, robosuite's names (:data:`wbm_gen.sim.robots.base.PROPRIO_KEYS`): fingertip pose
        (quaternion x, y, z, w), fingers, joints, the wrist force/torque (sensor frame, z up when the hand points
        down), and the controller's commanded pose and joints."""
        return self.robot.proprioception()

    def perceived(self) -> tuple[dict[str, Observed], float]:
        """Every brick as the perception module last reported it, and how long ago (s).

        The perception reports at its own rate (:attr:`perception_hz`), on a grid of simulated time (k / rate), not
        at every control tick: between reports the last one is repeated, the held brick's pose too, so no brick is
        known better or more often than a camera-based estimator would give. The true state never leaves this
        module.
        """
        now, period = self.time, 1.0 / self.perception_hz
        if self._report is None or now >= self._report[2] - 1e-9:
            # the next report is due at the first grid point after now (1e-9 s: float sums of 2 ms physics steps)
            due = (np.floor(now / period + 1e-9) + 1.0) * period
            self._report = (self.perception.observe(), now, float(due))
        seen, at, _ = self._report
        return seen, now - at

    def images(self, cameras: Sequence[str] = CAMERAS, depth: bool = False,
               segmentation: bool = False) -> dict[str, np.ndarray]:
        """``<camera>_image`` (H, W, 3) uint8 per camera; with ``depth`` ``<camera>_depth`` (H, W, 1) float32 m,
        with ``segmentation`` ``<camera>_segmentation`` (H, W, 1) int32 geom ids (-1: background).

        Raises:
            SimError: no OpenGL backend (set MUJOCO_GL=egl or osmesa).
        """
        if self._renderer is None:
            self._renderer = CameraRenderer(self.width, self.height)
        return self._renderer.images(self.scene.model, self.scene.data, cameras, depth, segmentation)

    def close(self) -> None:
        """Free the renderer, unless it was lent by the caller (:class:`~wbm_gen.env.assembly.AssemblyEnv` keeps one
        across its episodes)."""
        if self._renderer is not None and self._owns_renderer:
            self._renderer.close()
        self._renderer = None

    # ---------------------------------------------------------------- outcome
    def events(self) -> list[dict[str, Any]]:
        """The monitor's events so far (fast or lost bricks, robot-brick contacts), as dicts."""
        return [ev.to_dict() for ev in self.monitor.events]

    def warnings(self) -> dict[str, int]:
        """MuJoCo warnings so far (name -> count)."""
        return self.scene.warnings()

    def observed_bricks(self) -> list[Any]:
        """Every brick as :meth:`~wbm_gen.sim.world.scene.Scene.brick_observed` gives it now (the scorer's input).

        The environment scores the state after every step; a brick whose simulated pose is bit-for-bit the last
        one's (at rest, or asleep) is not converted to a task brick again: the conversion (an exact quaternion to
        roll-pitch-yaw) was a fifth of a scripted policy's step.
        """
        d, out = self.scene.data, []
        for name, body in self.scene.bricks.items():
            pose = d.xpos[body].tobytes() + d.xquat[body].tobytes()
            seen = self._observed.get(name)
            if seen is None or seen[0] != pose:
                seen = self._observed[name] = (pose, self.scene.brick_observed(name))
            out.append(seen[1])
        return out

    def final_state(self, key: str, system: str, wall_s: float = 0.0,
                    planning_s: float | None = None) -> FinalState:
        """The state now in the scorer's format (the runner's :func:`.runner.final_state_of`: every brick's
        simulated pose, whether the robot touches one), naming ``system``."""
        from ..sim.run.runner import RAN, RunRecord, final_state_of

        rec = RunRecord(key, None, "", RAN, wall_s=wall_s, planning_s=planning_s, robot="panda",
                        perception={"name": self.perception.name})
        return dataclasses.replace(final_state_of(self.scene, rec, self.observed_bricks()), system=system)
