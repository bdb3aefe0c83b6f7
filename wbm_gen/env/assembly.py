"""``wbm_gen/Assembly-v0``: a WorkBenchMark task as a Gymnasium environment on the simulated Franka Panda.

Observation (a ``spaces.Dict``; robosuite/LIBERO names, so policy code written for them maps onto it):

======================== ============== ======= ===========================================================
key                      shape          dtype   meaning
======================== ============== ======= ===========================================================
``agentview_image``      (H, W, 3)      uint8   fixed camera in front of the robot (``obs_mode="rgb"``)
``eye_in_hand_image``    (H, W, 3)      uint8   camera on the hand, looking along the fingers (rgb)
``<camera>_depth``       (H, W, 1)      float32 depth in m (rgb, ``depth=True``)
``<camera>_segmentation`` (H, W, 1)     int32   MuJoCo geom id per pixel, -1 background (rgb, ``segmentation=True``)
``robot0_eef_pos``       (3,)           float64 fingertip point (midway between the fingertips, lower end), world m
``robot0_eef_quat``      (4,)           float64 its orientation, quaternion (x, y, z, w) as robosuite
``robot0_gripper_qpos``  (2,)           float64 finger joints, m each (0 closed .. 0.04 open)
``robot0_joint_pos``     (7,)           float64 arm joints, rad
``robot0_joint_vel``     (7,)           float64 arm joint velocities, rad/s
``robot0_eef_force``     (3,)           float64 wrist force, N (sensor frame: z up with the hand down)
``robot0_eef_torque``    (3,)           float64 wrist torque, N m (same frame)
``robot0_eef_pos_cmd``   (3,)           float64 the controller's commanded fingertip point (libfranka's O_T_EE_c), m
``robot0_eef_quat_cmd``  (4,)           float64 its commanded orientation, quaternion (x, y, z, w)
``robot0_joint_pos_cmd`` (7,)           float64 the controller's commanded arm joints (libfranka's q_d), rad
``bricks_pos``           (B, 3)         float64 perceived footprint centre, bottom face, m (``obs_mode="state"``)
``bricks_yaw``           (B,)           float64 perceived heading of each brick's x axis, rad (state)
``bricks_tilt``          (B,)           float64 perceived angle of its up axis from vertical, rad (state)
``bricks_present``       (B,)           int8    1 for a brick of this task the last report saw, 0 for padding or unseen
``bricks_age``           (B,)           float64 s since the perception reported these poses, 0 when fresh (state)
======================== ============== ======= ===========================================================

(``brick_poses=True`` adds the ``bricks_*`` keys in rgb mode too.)

Bricks are in ``task_spec()["bricks"]`` order (the task's ``initial_blocks``), padded to ``B`` = ``max_bricks``.
Their poses come from the perception module (``oracle``: exact; ``noisy``: a seeded bias per brick plus jitter
per report; ``camera``: estimated from rendered RGB-D images), never from the true state, at the perception's own rate (``env.perception_hz`` in ``sim.yaml``,
5 Hz): between reports the observation repeats the last one, the held brick's too, and ``bricks_age``
says how old it is. State mode never renders.

Action: ``Box(-1, 1, (7,))`` = ``[dx, dy, dz, dax, day, daz, grip]``, robosuite's OSC_POSE semantics at
20 Hz (:mod:`wbm_gen.sim.control.arm`): up to 5 cm and 0.5 rad (axis-angle, world frame) per step from
the commanded fingertip pose; grip -1 open, +1 closed.

Success: the scorer (:func:`wbm_gen.scoring.score_task`) passes the state (every target brick within the
scoring tolerances, the product exactly the target, the robot touching no brick: it has let go) and has
passed it at every step for ``env.success_settle`` s (``sim.yaml``, 1 s): a structure that topples right
after the last brick is let go is no success. ``terminated`` then, and the episode is scored then;
``truncated`` at the tier's step budget (``env.max_steps`` in the tier profile,
``wbm_gen/data/tiers/released.yaml``). Reward: 1.0 at that success, else 0; ``reward_type="dense"`` gives
the fraction of target connections realised (the scorer's accuracy) until then.

What a policy may know is :meth:`AssemblyEnv.task_spec` (``wbm-gen eval`` hands a policy that and the
observations, never ``info``): the instruction, the target, the bricks in observation order (name, type,
colour), the robot's specification, the perception's rate and the step budget. Never the task file, the
pick layout (the cameras and the perception see it) or the perception's error.

``info`` is for logging: at reset ``instruction``, ``task`` (key, tier, target bricks), ``bricks``,
``robot``, ``perception`` (its rate), ``max_steps``; every step also ``step``, ``sim_time``, and the
simulator's truth: ``is_success`` and ``success`` (the same flag, Gymnasium-Robotics' and ManiSkill's
names: the settled success above), ``bricks_placed`` (target bricks at their target pose), ``accuracy``
and ``events`` (new this step: the controller's joint-limit / unreachable goals and the monitor's fast or
lost bricks and robot-brick contacts).
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Any, Sequence

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from ..model.errors import UsageError
from ..model.profile import WorkspaceProfile, load_profile
from .tasks import Entry, entries, image_size as _image_size, step_budget  # noqa: F401  (step_budget re-exported)

ENV_ID = "wbm_gen/Assembly-v0"
OBS_MODES = ("rgb", "state")
REWARD_TYPES = ("sparse", "dense")
CAMERAS = ("agentview", "eye_in_hand")
PROPRIO = {"robot0_eef_pos": 3, "robot0_eef_quat": 4, "robot0_gripper_qpos": 2, "robot0_joint_pos": 7,
           "robot0_joint_vel": 7, "robot0_eef_force": 3, "robot0_eef_torque": 3, "robot0_eef_pos_cmd": 3,
           "robot0_eef_quat_cmd": 4, "robot0_joint_pos_cmd": 7}


class AssemblyEnv(gym.Env):
    """A WorkBenchMark task on the simulated Panda (see the module docstring for the exact spec).

    Args:
        task: A ground-truth task file, :class:`~wbm_gen.model.Task` or :class:`~wbm_gen.model.TaskRef`.
        tasks: A :class:`~wbm_gen.model.TaskSet` or paths (files, folders, release roots, globs); each
            ``reset`` picks one with the environment's seeded generator (``options={"task": key}`` names one).
        obs_mode: ``rgb`` (camera images + proprioception) or ``state`` (proprioception + perceived brick poses;
            never renders).
        image_size: Camera image size, an int or (height, width).
        depth, segmentation: Add depth / segmentation images (rgb mode).
        reward_type: ``sparse`` (1 on success) or ``dense`` (fraction of target connections realised).
        max_steps: Step budget (default: the tier's, :func:`step_budget`).
        max_bricks: Rows of the brick arrays (default: the most bricks of any task given).
        perception: ``oracle`` | ``noisy`` | ``camera``, or a :class:`~wbm_gen.sim.sensors.perception.PerceptionSpec`
            (a noisy one's bias and jitter; a name takes the defaults, 1 mm / 1 deg bias, 0.3 / 0.3 jitter).
        brick_poses: Add the perceived brick poses (``bricks_*``) to the observation (default: in state mode
            only; with rgb, e.g. to record a scripted policy's demonstrations with images).
        jitter: Jitter each reset's pick layout by up to 1 mm / 1 deg, seeded by the environment's generator
            (``options={"layout_seed": S}`` jitters exactly as ``wbm-gen run --seed S``).
        profile: Workspace profile (default: the shipped one).
        sim_params: Simulation parameters (:class:`wbm_gen.sim.SimParams`; default: the shipped ones).
        tier_profile: Tier profile holding the step budgets.
        render_mode: ``rgb_array`` (``render()`` returns the agent view).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(self, task: Any = None, tasks: Any = None, *, obs_mode: str = "rgb",
                 image_size: int | Sequence[int] = 128, depth: bool = False, segmentation: bool = False,
                 reward_type: str = "sparse", max_steps: int | None = None, max_bricks: int | None = None,
                 perception: Any = "oracle",
                 jitter: bool = False, brick_poses: bool | None = None, profile: WorkspaceProfile | None = None,
                 sim_params: Any = None,
                 tier_profile: str | Path = "released", render_mode: str | None = "rgb_array"):
        from ..sim.sensors.perception import perception_spec

        if obs_mode not in OBS_MODES:
            raise UsageError(f"obs_mode must be one of {', '.join(OBS_MODES)}, not {obs_mode!r}")
        if reward_type not in REWARD_TYPES:
            raise UsageError(f"reward_type must be one of {', '.join(REWARD_TYPES)}, not {reward_type!r}")
        if render_mode not in (None, "rgb_array"):
            raise UsageError(f"render_mode must be 'rgb_array' or None, not {render_mode!r}")
        if max_steps is not None and not (isinstance(max_steps, (int, np.integer)) and max_steps >= 1):
            raise UsageError(f"max_steps must be an integer >= 1, got {max_steps!r}")
        self.obs_mode, self.reward_type, self.render_mode = obs_mode, reward_type, render_mode
        self.height, self.width = _image_size(image_size)
        self.depth, self.segmentation = bool(depth), bool(segmentation)
        self.profile = profile or load_profile()
        self.sim_params = sim_params
        self.tier_profile = tier_profile
        self.perception = perception_spec(perception)
        self.jitter = bool(jitter)
        self.brick_poses = obs_mode == "state" if brick_poses is None else bool(brick_poses)
        self._max_steps = max_steps
        self.entries = entries(task, tasks, self.profile)
        most = max(len(e.task(self.profile).initial_blocks) for e in self.entries)
        if max_bricks is not None and most > max_bricks:
            raise UsageError(f"max_bricks={max_bricks} is fewer than the {most} bricks of a task given")
        self.max_bricks = int(max_bricks or most)
        self.action_space = spaces.Box(-1.0, 1.0, (7,), np.float32)
        self.observation_space = self._space()
        self._episode = None
        self._entry: Entry | None = None
        self._frame: tuple[int, np.ndarray] | None = None
        # the cameras' renderer outlives an episode: the next one reuses it if its scene renders alike
        self._cameras: Any = None

    # --------------------------------------------------------------- spaces
    def _space(self) -> spaces.Dict:
        f = lambda *shape: spaces.Box(-np.inf, np.inf, shape, np.float64)  # noqa: E731
        d: dict[str, spaces.Space] = {}
        if self.obs_mode == "rgb":
            for cam in CAMERAS:
                d[f"{cam}_image"] = spaces.Box(0, 255, (self.height, self.width, 3), np.uint8)
                if self.depth:
                    d[f"{cam}_depth"] = spaces.Box(0.0, np.inf, (self.height, self.width, 1), np.float32)
                if self.segmentation:
                    d[f"{cam}_segmentation"] = spaces.Box(-1, 2**31 - 1, (self.height, self.width, 1), np.int32)
        for k, n in PROPRIO.items():
            d[k] = f(n)
        if self.brick_poses:
            b = self.max_bricks
            d["bricks_pos"], d["bricks_yaw"], d["bricks_tilt"] = f(b, 3), f(b), f(b)
            d["bricks_present"] = spaces.Box(0, 1, (b,), np.int8)
            d["bricks_age"] = spaces.Box(0.0, np.inf, (b,), np.float64)
        return spaces.Dict(d)

    # ---------------------------------------------------------------- reset
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        """Lay out a task (the one given, or one of the set drawn with the seeded generator) and observe it.

        ``options``: ``task`` (a key of the set), ``layout_seed`` (jitter the pick layout as
        ``wbm-gen run --seed``), ``perception_seed`` (the noisy perception's seed; default: drawn).
        """
        from .episode import PolicyEpisode
        from ..sim.world.layout import jitter_initial

        super().reset(seed=seed)
        opts = dict(options or {})
        self._close_episode()
        if "task" in opts:
            hits = [e for e in self.entries if e.key == opts["task"]]
            if not hits:
                raise UsageError(f"no task {opts['task']!r} in this environment's set")
            entry = hits[0]
        else:
            entry = self.entries[int(self.np_random.integers(len(self.entries)))] if len(self.entries) > 1 \
                else self.entries[0]
        task = entry.task(self.profile)
        draw = int(self.np_random.integers(2**31))
        layout = opts.get("layout_seed", draw if self.jitter else None)
        seen_seed = int(opts.get("perception_seed", draw))
        self._entry = entry
        if self._cameras is None:
            from ..sim.sensors.cameras import CameraRenderer

            self._cameras = CameraRenderer(self.width, self.height)
        self._episode = PolicyEpisode(jitter_initial(task, layout, self.profile), self.profile, self.sim_params,
                                      perception=self.perception, seed=seen_seed,
                                      width=self.width, height=self.height, renderer=self._cameras)
        self._steps = 0
        #: simulated time since which the scorer has passed the state at every step (None: it does not now)
        self._success_since: float | None = None
        self._seen_events = 0
        self._score_key: Any = None
        self._score: Any = None
        self._t0 = time.perf_counter()
        self.max_steps = self._max_steps or step_budget(entry.tier, self.tier_profile)
        obs = self._observe()
        spec = self.task_spec()
        return obs, {**spec, "task": {"key": entry.key, **spec["task"]}, **self._metrics(self._outcome(), [], False)}

    def task_spec(self) -> dict[str, Any]:
        """What a policy may know of the episode besides its observations (``wbm-gen eval`` hands it this).

        Returns:
            ``instruction`` (the target in plain language), ``task`` (``tier``, target ``blocks``), ``bricks``
            (observation order: name, type, colour), ``robot`` (rates, action scales, gripper stroke, wrist
            range), ``perception`` (``rate_hz``), ``max_steps``. Not the task file, its key or the pick layout
            (the cameras see it), nor the perception's error (a robot does not know it).
        """
        from .instruction import instruction

        if self._episode is None:
            raise UsageError("call reset() before task_spec()")
        e, ep = self._entry, self._episode
        task = e.task(self.profile)
        kinds = {b.name: b for b in task.initial_blocks}
        return {"instruction": instruction(task, self.profile),
                "task": {"tier": e.tier, "blocks": [b.to_dict() for b in task.blocks]},
                "bricks": [{"name": n, "type": kinds[n].type, "color": kinds[n].color} for n in ep.bricks],
                "robot": ep.robot_spec(), "perception": {"rate_hz": ep.perception_hz}, "max_steps": self.max_steps}

    # ----------------------------------------------------------------- step
    def step(self, action):
        if self._episode is None:
            raise UsageError("call reset() before step()")
        a = np.asarray(action, dtype=float).reshape(-1)
        control = self._episode.step(a)
        self._steps += 1
        obs = self._observe()
        s = self._outcome()
        events = [ev.to_dict() for ev in control]
        mon = self._episode.monitor.events
        events += [ev.to_dict() for ev in mon[self._seen_events:]]
        self._seen_events = len(mon)
        # a success counts once it has held for the settle time: the scorer's verdict (robot let go included) at
        # every step since; a structure that topples after the last brick is let go never gets there
        now = self._episode.time
        if not s.success:
            self._success_since = None
        elif self._success_since is None:
            self._success_since = now
        terminated = self._success_since is not None and now - self._success_since >= self._settle - 1e-9
        reward = 1.0 if terminated else (float(s.accuracy) if self.reward_type == "dense" else 0.0)
        truncated = not terminated and self._steps >= self.max_steps
        return obs, reward, terminated, truncated, self._metrics(s, events, terminated)

    @property
    def _settle(self) -> float:
        return float(self._episode.params.env_params.success_settle)

    @property
    def success_pending(self) -> bool:
        """The scorer passes the state now but it has not held for ``env.success_settle`` yet: an episode whose
        policy is done is stepped on until it settles or fails (:func:`wbm_gen.env.evaluate.rollout`)."""
        return self._success_since is not None and self._episode.time - self._success_since < self._settle - 1e-9

    def _metrics(self, s, events: list[dict[str, Any]], success: bool) -> dict[str, Any]:
        return {"step": self._steps, "sim_time": round(self._episode.time, 4), "is_success": bool(success),
                "success": bool(success), "bricks_placed": int(s.bricks_ok), "accuracy": float(s.accuracy),
                "events": events}

    def _observe(self) -> dict[str, np.ndarray]:
        ep = self._episode
        obs: dict[str, np.ndarray] = {}
        if self.obs_mode == "rgb":
            obs.update(ep.images(CAMERAS, self.depth, self.segmentation))
            self._frame = (self._steps, obs["agentview_image"])
        obs.update(ep.proprioception())
        if self.brick_poses:
            b = self.max_bricks
            pos, yaw, tilt = np.zeros((b, 3)), np.zeros(b), np.zeros(b)
            present, age = np.zeros(b, np.int8), np.zeros(b)
            seen, old = ep.perceived()
            for k, name in enumerate(ep.bricks):
                o = seen.get(name)
                if o is None:  # not seen (a camera perception's occluded brick): no pose, not present
                    continue
                pos[k], yaw[k], tilt[k], present[k] = o.pos, math.radians(o.yaw), math.radians(o.tilt), 1
                age[k] = round(old, 9)
            obs.update(bricks_pos=pos, bricks_yaw=yaw, bricks_tilt=tilt, bricks_present=present, bricks_age=age)
        return obs

    # -------------------------------------------------------------- outcome
    def final_state(self, system: str = "wbm-gen env", wall_s: float | None = None, planning_s: float | None = None):
        """The state now in the scorer's format (:class:`~wbm_gen.model.final_state.FinalState`); ``wall_s``
        defaults to the time since the reset."""
        wall = time.perf_counter() - self._t0 if wall_s is None else wall_s
        return self._episode.final_state(self._entry.key, system, wall_s=wall, planning_s=planning_s)

    def _outcome(self):
        """The scorer's verdict on the state now; scored again only when the state the scorer reads changed."""
        from ..scoring import score_task

        final = self._episode.final_state(self._entry.key, "")
        key = (final.blocks, final.robot_contact)
        if key != self._score_key:
            self._score = score_task(self._entry.task(self.profile), final, self.profile, task=self._entry.key,
                                     tier=self._entry.tier)
            self._score_key = key
        return self._score

    @property
    def episode(self):
        """The running :class:`wbm_gen.env.episode.PolicyEpisode` (for runners and tests; a policy never sees it)."""
        return self._episode

    @property
    def task_entry(self) -> tuple[str, int | None, str | None]:
        """(key, tier, path) of the task laid out."""
        e = self._entry
        return e.key, e.tier, e.path

    # --------------------------------------------------------------- render
    def render(self):
        """The agent view now, (H, W, 3) uint8 (rendered on demand; in rgb mode the observation's frame)."""
        if self._episode is None:
            raise UsageError("call reset() before render()")
        if self._frame is not None and self._frame[0] == self._steps:
            return self._frame[1]
        img = self._episode.images(("agentview",))["agentview_image"]
        self._frame = (self._steps, img)
        return img

    def _close_episode(self) -> None:
        if self._episode is not None:
            self._episode.close()
        self._frame = None

    def close(self):
        """End the episode and free the cameras' renderer."""
        self._close_episode()
        if self._cameras is not None:
            self._cameras.close()


def reset_options(seed: int, jitter: bool = True) -> dict[str, Any]:
    """The :meth:`AssemblyEnv.reset` options of an episode whose seed is ``seed``
    (:func:`wbm_gen.runtime.seeds.episode_seed`): its perception draws from that seed, and so does its pick
    layout's jitter (as ``wbm-gen run --seed`` jitters; none when ``jitter`` is False). ``wbm-gen eval``
    and ``wbm-gen demos`` reset their episodes with these, so ``eval --seed S`` replays ``demos --seed S``.

    Args:
        seed: The episode's seed.
        jitter: Jitter the pick layout (``wbm-gen eval`` without ``--seed`` does not).
    """
    options: dict[str, Any] = {"perception_seed": int(seed)}
    if jitter:
        options["layout_seed"] = int(seed)
    return options
