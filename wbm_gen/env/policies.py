"""Policies for :class:`~wbm_gen.env.assembly.AssemblyEnv`: the protocol, the shipped ones, and loading one by name.

A policy is any object with ``reset(spec)`` (called before an episode with the task spec,
:meth:`wbm_gen.env.assembly.AssemblyEnv.task_spec`, plus ``episode_seed``: never the env's ``info``) and
``act(obs) -> action`` (a 7-vector in [-1, 1]), or a plain callable ``f(obs) -> action``. A policy may
set ``done = True`` to end its episode early (the scripted one does when its plan is finished).

- ``scripted``: the honest plan executor (:mod:`wbm_gen.sim.executor`) as a closed-loop policy. It
  plans from ``spec["task"]`` (the target) and drives the executor through the runner's own motion driver
  (:class:`wbm_gen.sim.control.driver.MotionDriver`): each :meth:`ScriptedPolicy.act` hands the driver the
  observation and returns the one action it makes of it, synchronously (no thread). Proprioception and
  brick poses come from the observation only (state mode); a look the executor takes waits for the
  perception's next report (``bricks_age`` 0). It assumes perception errors (``executor.assumed_pose_bias`` and
  ``assumed_pose_jitter``, or ``assumed``), never the perception's true ones.
- ``random``: uniform actions from a numpy Generator seeded by ``spec["episode_seed"]`` (else its own seed).
- ``module:attr``: an object, class (instantiated without arguments) or callable on the Python path.
"""

from __future__ import annotations

import importlib
import math
from typing import Any, Callable, Iterable, Mapping, Protocol, runtime_checkable

import numpy as np

from ..model.errors import UsageError

SHIPPED = ("scripted", "random")


@runtime_checkable
class Policy(Protocol):
    """What :func:`wbm_gen.env.evaluate` drives: ``reset(spec)`` per episode, ``act(obs)`` per step."""

    def reset(self, spec: Mapping[str, Any]) -> None: ...
    def act(self, obs: Mapping[str, np.ndarray]) -> np.ndarray: ...


class CallablePolicy:
    """A plain callable ``f(obs) -> action`` as a :class:`Policy`."""

    def __init__(self, fn: Callable[[Mapping[str, np.ndarray]], Any], name: str = "callable"):
        self.fn, self.name = fn, name

    def reset(self, spec: Mapping[str, Any]) -> None:
        pass

    def act(self, obs: Mapping[str, np.ndarray]) -> np.ndarray:
        return np.asarray(self.fn(obs), dtype=float)


class RandomPolicy:
    """Uniform actions in [-1, 1]^7 from a numpy Generator (reseeded at each reset from ``spec["episode_seed"]``).

    Args:
        seed: The Generator's seed when ``spec`` carries no ``episode_seed``.
    """

    name = "random"

    def __init__(self, seed: int | None = 0):
        self.seed = seed
        self.rng = np.random.default_rng(seed)

    def reset(self, spec: Mapping[str, Any]) -> None:
        self.rng = np.random.default_rng(spec.get("episode_seed", self.seed))

    def act(self, obs: Mapping[str, np.ndarray]) -> np.ndarray:
        return self.rng.uniform(-1.0, 1.0, 7)


class ObservedPerception:
    """The perception module's reports as the state observation carries them (``bricks_*``).

    Args:
        names: Brick names in observation order (``spec["bricks"]``).
        latest: Returns the latest observation.
    """

    def fresh(self) -> bool:
        """The latest observation's brick poses were reported at this tick (``bricks_age`` 0): the motion driver
        holds still until then before it lets the executor look (a camera's next frame)."""
        o = self._latest()
        return "bricks_age" not in o or not np.any(np.asarray(o["bricks_age"]) > 0)


    def __init__(self, names: Iterable[str], latest: Callable[[], Mapping[str, np.ndarray]]):
        self._names = list(names)
        self._index = {n: k for k, n in enumerate(self._names)}
        self._latest = latest

    def observe(self, names: Iterable[str] | None = None) -> dict:
        """The latest observation's poses of ``names`` (default: every brick); a brick the report did not see
        (``bricks_present`` 0) is left out.

        Raises:
            UsageError: a name is not in view, or the observation has no brick poses (not state mode).
        """
        from ..sim.sensors.perception import Observed

        o = self._latest()
        if "bricks_pos" not in o:
            raise UsageError("the scripted policy needs brick poses: use obs_mode='state' (--obs state)")
        want = self._names if names is None else list(names)
        unknown = [n for n in want if n not in self._index]
        if unknown:
            raise UsageError(f"no brick named {', '.join(map(repr, unknown))} in view")
        idx = self._index
        seen = o.get("bricks_present")
        return {n: Observed(np.array(o["bricks_pos"][idx[n]], float), math.degrees(float(o["bricks_yaw"][idx[n]])),
                            math.degrees(float(o["bricks_tilt"][idx[n]])))
                for n in want if seen is None or seen[idx[n]]}


class ScriptedPolicy:
    """The honest executor as a closed-loop policy (see the module docstring).

    Args:
        profile: Workspace profile (default: the shipped one).
        params: Simulation parameters for the executor (default: the shipped ones).
        assumed: The perception errors the executor assumes (an
            :class:`~wbm_gen.sim.sensors.perception.AssumedNoise`; default: ``executor.assumed_pose_bias`` and
            ``assumed_pose_jitter`` of ``params``).

    Attributes:
        done: The plan has been run to its end (then each action holds the pose).
        outcomes: The executor's per-step outcomes (:class:`wbm_gen.sim.StepOutcome`) once done.
        plan: The plan solved at the last reset.
    """

    name = "scripted"

    def __init__(self, profile=None, params=None, assumed=None):
        from ..model.profile import load_profile
        from ..sim.sensors.perception import AssumedNoise, assumed_noise
        from ..sim.world.params import load_sim_params

        self.profile = profile or load_profile()
        self.params = params or load_sim_params()
        #: The perception errors the executor assumes.
        self.assumed = assumed_noise(self.params) if assumed is None else AssumedNoise(*assumed)
        self.done = False
        self.outcomes: list = []
        self.plan = None
        self.planning_s: float | None = None
        self._driver = None
        self._planner = None

    def reset(self, spec: Mapping[str, Any]) -> None:
        """Solve the new episode's target (``spec``: :meth:`~wbm_gen.env.assembly.AssemblyEnv.task_spec`) and start
        the executor on it."""
        import time

        from ..model.task import Brick, Task
        from ..planner import solve
        from ..sim.control.arm import WristPlanner
        from ..sim.control.driver import MotionDriver
        from ..sim.executor.process import Executor
        from ..sim.robots.kinematics import build_robot

        t = spec["task"]
        task = Task(tuple(Brick(b["name"], b["type"], b["color"], tuple(b["pos"]), tuple(b["rotation"]))
                          for b in t["blocks"]), None, None)
        self.task = task
        t0 = time.perf_counter()
        self.plan = solve(task, self.profile)
        self.planning_s = time.perf_counter() - t0
        self.done = not self.plan.certified
        self.outcomes = []
        self._hold = np.zeros(7)
        self._hold[6] = -1.0
        self._obs: Mapping[str, np.ndarray] = {}
        if self._planner is None:
            self._planner = WristPlanner(build_robot(self.profile), self.params)
        seen = ObservedPerception([b["name"] for b in spec["bricks"]], lambda: self._obs)
        self._driver = MotionDriver(spec["robot"], self.params, seen, self._planner)
        ex = Executor(self._driver.state, task, self.profile, self.params, noise=self.assumed)
        self._driver.start(ex.run_plan(self.plan))

    def act(self, obs: Mapping[str, np.ndarray]) -> np.ndarray:
        """The driver's action for this observation (the pose held, fingers as they were, once the plan is done)."""
        if self.done:
            return self._hold.copy()
        if "bricks_pos" not in obs:
            raise UsageError("the scripted policy needs brick poses: use obs_mode='state' (--obs state)")
        self._obs = obs
        action = self._driver.next_action(obs)
        if action is None:
            self.done = True
            self.outcomes = self._driver.result or []
            return self._hold.copy()
        self._hold = np.zeros(7)
        self._hold[6] = action[6]
        return action

    def close(self) -> None:
        """Nothing to stop: the policy runs in the caller's thread."""


def resolve_policy(spec: Any, *, seed: int | None = 0, profile=None, params=None,
                   assumed=None):
    """A :class:`Policy` from ``scripted``, ``random``, ``module:attr``, or an object / callable given in code.

    ``module:attr`` is imported with importlib; a class is instantiated without arguments; an object with
    ``act`` is used as it is (``reset`` optional), any other callable is wrapped as ``f(obs) -> action``.
    ``assumed``: the scripted policy's assumed perception errors (see :class:`ScriptedPolicy`).

    Raises:
        UsageError: an unknown name, a module that does not import, an attribute that is missing or has no ``act``.
    """
    if not isinstance(spec, str):
        return _as_policy(spec, getattr(spec, "name", type(spec).__name__))
    if spec == "scripted":
        return ScriptedPolicy(profile, params, assumed)
    if spec == "random":
        return RandomPolicy(seed)
    if ":" not in spec:
        raise UsageError(f"policy must be one of {', '.join(SHIPPED)} or module:attribute, not {spec!r}")
    mod_name, _, attr = spec.partition(":")
    try:
        module = importlib.import_module(mod_name)
    except Exception as exc:  # noqa: BLE001 - whatever the module raises, it is the user's to fix
        raise UsageError(f"policy {spec!r}: cannot import module {mod_name!r} ({type(exc).__name__}: {exc})",
                         hint="is it on the Python path (PYTHONPATH, or installed)?") from None
    obj = module
    for part in attr.split("."):
        if not hasattr(obj, part):
            raise UsageError(f"policy {spec!r}: module {mod_name!r} has no attribute {attr!r}")
        obj = getattr(obj, part)
    if isinstance(obj, type):
        try:
            obj = obj()
        except Exception as exc:  # noqa: BLE001
            raise UsageError(f"policy {spec!r}: the class cannot be made without arguments "
                             f"({type(exc).__name__}: {exc})") from None
    return _as_policy(obj, spec)


def _as_policy(obj: Any, name: str):
    if hasattr(obj, "act") and callable(obj.act):
        if not hasattr(obj, "reset"):
            obj.reset = lambda spec: None
        return obj
    if callable(obj):
        return CallablePolicy(obj, name)
    raise UsageError(f"policy {name!r} has no act(obs) method and is not callable",
                     hint="give an object with reset(spec) and act(obs) -> action, or a function obs -> action")


def policy_name(spec: Any) -> str:
    """How outputs name a policy: the spec string, or the object's ``name`` / class name."""
    return spec if isinstance(spec, str) else str(getattr(spec, "name", type(spec).__name__))
