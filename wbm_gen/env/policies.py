"""Policies for :class:`~wbm_gen.env.assembly.AssemblyEnv`: the protocol, the shipped ones, and loading one by name.

A policy is any object with ``reset(info)`` (called with the reset's ``info`` before an episode) and
``act(obs) -> action`` (a 7-vector in [-1, 1]), or a plain callable ``f(obs) -> action``. A policy may
set ``done = True`` to end its episode early (the scripted one does when its plan is finished).

- ``scripted``: the honest plan executor (:mod:`wbm_gen.sim.executor.process`) as a closed-loop policy. It
  plans from ``info["task"]`` (the target), and runs the executor, unchanged, in a worker thread on an
  :class:`~wbm_gen.sim.control.observed.ObservedPanda`: each 20 Hz action the executor's robot would send to the
  arm controller is handed back from :meth:`ScriptedPolicy.act`, and the executor resumes with the next
  observation. Proprioception and brick poses come from the observation only (state mode).
- ``random``: uniform actions from a numpy Generator seeded by ``info["episode_seed"]`` (else its own seed).
- ``module:attr``: an object, class (instantiated without arguments) or callable on the Python path.
"""

from __future__ import annotations

import importlib
import queue
import threading
from typing import Any, Callable, Mapping, Protocol, runtime_checkable

import numpy as np

from ..model.errors import UsageError

SHIPPED = ("scripted", "random")


@runtime_checkable
class Policy(Protocol):
    """What :func:`wbm_gen.env.evaluate` drives: ``reset(info)`` per episode, ``act(obs)`` per step."""

    def reset(self, info: Mapping[str, Any]) -> None: ...
    def act(self, obs: Mapping[str, np.ndarray]) -> np.ndarray: ...


class CallablePolicy:
    """A plain callable ``f(obs) -> action`` as a :class:`Policy`."""

    def __init__(self, fn: Callable[[Mapping[str, np.ndarray]], Any], name: str = "callable"):
        self.fn, self.name = fn, name

    def reset(self, info: Mapping[str, Any]) -> None:
        pass

    def act(self, obs: Mapping[str, np.ndarray]) -> np.ndarray:
        return np.asarray(self.fn(obs), dtype=float)


class RandomPolicy:
    """Uniform actions in [-1, 1]^7 from a numpy Generator (reseeded at each reset from ``info["episode_seed"]``).

    Args:
        seed: The Generator's seed when ``info`` carries no ``episode_seed``.
    """

    name = "random"

    def __init__(self, seed: int | None = 0):
        self.seed = seed
        self.rng = np.random.default_rng(seed)

    def reset(self, info: Mapping[str, Any]) -> None:
        self.rng = np.random.default_rng(info.get("episode_seed", self.seed))

    def act(self, obs: Mapping[str, np.ndarray]) -> np.ndarray:
        return self.rng.uniform(-1.0, 1.0, 7)


class _Stop(Exception):
    """Unwinds the executor's thread when an episode ends before its plan does."""


_DONE = object()


class ScriptedPolicy:
    """The honest executor as a closed-loop policy (see the module docstring).

    Args:
        profile: Workspace profile (default: the shipped one).
        params: Simulation parameters for the executor (default: the shipped ones).

    Attributes:
        done: The plan has been run to its end (then each action holds the pose).
        outcomes: The executor's per-step outcomes (:class:`wbm_gen.sim.StepOutcome`) once done.
        plan: The plan solved at the last reset.
    """

    name = "scripted"

    def __init__(self, profile=None, params=None):
        from ..model.profile import load_profile
        from ..sim.world.params import load_sim_params

        self.profile = profile or load_profile()
        self.params = params or load_sim_params()
        self._thread: threading.Thread | None = None
        self.done = False
        self.outcomes: list = []
        self.plan = None
        self.planning_s: float | None = None

    def reset(self, info: Mapping[str, Any]) -> None:
        """Stop a plan still running, and solve the new episode's target."""
        import time

        from ..model.task import Brick, Task
        from ..planner import solve

        self.close()
        self.info = info
        t = info["task"]
        task = Task(tuple(Brick(b["name"], b["type"], b["color"], tuple(b["pos"]), tuple(b["rotation"]))
                          for b in t["blocks"]), None, t.get("path"))
        self.task = task
        t0 = time.perf_counter()
        self.plan = solve(task, self.profile, task_path=t.get("path"))
        self.planning_s = time.perf_counter() - t0
        self.done = not self.plan.certified
        self.outcomes = []
        self._to_exec: queue.Queue = queue.Queue(maxsize=1)
        self._from_exec: queue.Queue = queue.Queue(maxsize=1)
        self._hold = np.zeros(7)
        self._hold[6] = -1.0

    def act(self, obs: Mapping[str, np.ndarray]) -> np.ndarray:
        if self.done:
            return self._hold.copy()
        if self._thread is None:
            self._thread = threading.Thread(target=self._execute, args=(obs,), daemon=True, name="scripted-policy")
            self._thread.start()
        else:
            self._to_exec.put(obs)
        item = self._from_exec.get()
        if item is _DONE:
            self.done = True
            self._thread.join()
            return self._hold.copy()
        if isinstance(item, BaseException):
            self.done = True
            self._thread.join()
            raise item
        self._hold = np.zeros(7)
        self._hold[6] = item[6]
        return item

    def _send(self, action: np.ndarray):
        self._from_exec.put(np.array(action, dtype=float))
        obs = self._to_exec.get()
        if obs is _DONE:
            raise _Stop()
        return obs

    def _execute(self, obs0: Mapping[str, np.ndarray]) -> None:
        from ..sim.executor.process import Executor
        from ..sim.control.observed import ObservedController, ObservedPanda, ObservedPerception

        try:
            info = self.info
            ctl = ObservedController(self.params, self._send, obs0, self.profile)
            robot = ObservedPanda(ctl, self.params)
            seen = ObservedPerception([b["name"] for b in info["bricks"]], lambda: ctl.obs, info.get("perception"))
            if "bricks_pos" not in obs0:
                seen.observe()  # the one clear refusal: no brick poses in this observation mode
            ex = Executor(robot, seen, self.task, self.profile, self.params)
            self.outcomes = ex.run_plan(self.plan)
            self._from_exec.put(_DONE)
        except _Stop:
            return
        except BaseException as exc:  # noqa: BLE001 - handed to the caller's thread, raised there
            self._from_exec.put(exc)

    def close(self) -> None:
        """Stop the executor's thread if an episode ended before the plan did."""
        th = self._thread
        if th is not None and th.is_alive():
            self._to_exec.put(_DONE)
            th.join()
        self._thread = None


def resolve_policy(spec: Any, *, seed: int | None = 0, profile=None, params=None):
    """A :class:`Policy` from ``scripted``, ``random``, ``module:attr``, or an object / callable given in code.

    ``module:attr`` is imported with importlib; a class is instantiated without arguments; an object with
    ``act`` is used as it is (``reset`` optional), any other callable is wrapped as ``f(obs) -> action``.

    Raises:
        UsageError: an unknown name, a module that does not import, an attribute that is missing or has no ``act``.
    """
    if not isinstance(spec, str):
        return _as_policy(spec, getattr(spec, "name", type(spec).__name__))
    if spec == "scripted":
        return ScriptedPolicy(profile, params)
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
            obj.reset = lambda info: None
        return obj
    if callable(obj):
        return CallablePolicy(obj, name)
    raise UsageError(f"policy {name!r} has no act(obs) method and is not callable",
                     hint="give an object with reset(info) and act(obs) -> action, or a function obs -> action")


def policy_name(spec: Any) -> str:
    """How outputs name a policy: the spec string, or the object's ``name`` / class name."""
    return spec if isinstance(spec, str) else str(getattr(spec, "name", type(spec).__name__))
