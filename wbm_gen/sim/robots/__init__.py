"""The robots a task scene can hold, by name: one :class:`~.base.Robot` interface, a registry, scene + robot."""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Any, Callable

from ...model.errors import UsageError


@dataclass(frozen=True)
class RobotEntry:
    """A robot of the registry.

    Attributes:
        description: How outputs describe it.
        scene: ``module:Class`` (in this package) of its :class:`~..world.scene.Scene` subclass, which attaches it.
        robot: ``module:Class`` of its :class:`~.base.Robot`.
    """

    description: str
    scene: str
    robot: str


#: The robot a run drives unless told: the Franka Panda; ``hand`` is the mocap-driven idealised gripper.
DEFAULT = "panda"
#: The registry: a new robot adds an entry here (its scene class and its robot class).
REGISTRY = {
    "hand": RobotEntry("mocap-driven idealised Franka-Hand gripper", "hand_model:HandScene", "mocap_hand:MocapHand"),
    "panda": RobotEntry("Franka Panda arm (gymnasium-robotics assets) through the 20 Hz delta-pose controller",
                        "panda_model:PandaScene", "panda:Panda"),
}
#: The robots by name, with how outputs describe them.
ROBOTS = {name: e.description for name, e in REGISTRY.items()}


def check_robot(robot: str) -> str:
    """``robot`` if it is one of :data:`ROBOTS`.

    Raises:
        UsageError: any other name.
    """
    if robot not in REGISTRY:
        raise UsageError(f"robot must be one of {', '.join(REGISTRY)}, not {robot!r}")
    return robot


def robot_entry(robot: str) -> RobotEntry:
    """The registry's entry of ``robot`` (see :func:`check_robot`)."""
    return REGISTRY[check_robot(robot)]


def _load(path: str) -> Any:
    module, name = path.split(":")
    return getattr(importlib.import_module(f".{module}", __package__), name)


def make_scene(task, profile, params, robot: str = DEFAULT, spawn: str = "initial", edit=None):
    """The task's scene with ``robot`` attached, bricks spawned at ``spawn`` (``initial`` or ``target``); ``edit`` is
    called with the composed spec before it compiles (e.g. to add cameras)."""
    from ..world.scene import build_scene

    return build_scene(task, profile, params, spawn=spawn, robot=_load(robot_entry(robot).scene), edit=edit)


def make_robot(scene: Any, step_physics: Callable[[], None] | None = None):
    """The robot ``scene`` holds (:func:`make_scene`), stepping the physics with ``step_physics``."""
    for entry in REGISTRY.values():
        if type(scene) is _load(entry.scene):
            return _load(entry.robot)(scene, step_physics)
    raise UsageError(f"no robot of the registry has a scene of type {type(scene).__name__}")
