"""The robots a task scene can hold, by name: one :class:`~.base.Robot` interface, a registry, scene + robot."""

from __future__ import annotations

from typing import Any, Callable

from ...model.errors import UsageError

#: The robot a run drives unless told: the Franka Panda; ``hand`` is the mocap-driven idealised gripper.
DEFAULT = "panda"
#: The robots by name, with how outputs describe them.
ROBOTS = {"hand": "mocap-driven idealised Franka-Hand gripper",
          "panda": "Franka Panda arm (gymnasium-robotics assets) through the 20 Hz delta-pose controller"}


def check_robot(robot: str) -> str:
    """``robot`` if it is one of :data:`ROBOTS`.

    Raises:
        UsageError: any other name.
    """
    if robot not in ROBOTS:
        raise UsageError(f"robot must be one of {', '.join(ROBOTS)}, not {robot!r}")
    return robot


def make_scene(task, profile, params, robot: str = DEFAULT, spawn: str = "initial", edit=None):
    """The task's scene with ``robot`` in it, bricks spawned at ``spawn`` (``initial`` or ``target``)."""
    check_robot(robot)
    if robot == "panda":
        from .panda_model import build_panda_scene

        return build_panda_scene(task, profile, params, spawn=spawn, edit=edit)
    from ..world.scene import build_scene

    return build_scene(task, profile, params, spawn=spawn)


def make_robot(scene: Any, step_physics: Callable[[], None] | None = None):
    """The robot ``scene`` holds (:func:`make_scene`), stepping the physics with ``step_physics``."""
    from .panda_model import PandaScene

    if isinstance(scene, PandaScene):
        from .panda import Panda

        return Panda(scene, step_physics)
    from .mocap_hand import MocapHand

    return MocapHand(scene, step_physics)
