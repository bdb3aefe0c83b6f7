"""The pick layout of an episode: the task's initial bricks, jittered from the episode's seed."""

from __future__ import annotations

from ...model.profile import WorkspaceProfile
from ...model.task import Brick, Task
from ...runtime.seeds import layout_generator


def jitter_initial(task: Task, seed: int | None, profile: WorkspaceProfile) -> Task:
    """The task with its initial bricks moved by up to 1 mm and 1 deg, drawn from the episode seed ``seed``
    (:func:`wbm_gen.runtime.seeds.layout_generator`: the same task under any path jitters alike); unchanged for
    seed None."""
    if seed is None or task.initial_blocks is None:
        return task
    rng = layout_generator(seed)
    moved = []
    for b in task.initial_blocks:
        dx, dy = rng.uniform(-0.001, 0.001, 2)
        dyaw = float(rng.uniform(-1.0, 1.0))
        moved.append(Brick(b.name, b.type, b.color, (b.pos[0] + dx, b.pos[1] + dy, b.pos[2]),
                           (b.rotation[0], b.rotation[1], b.rotation[2] + dyaw)))
    return Task(task.blocks, tuple(moved), task.path, task.document)
