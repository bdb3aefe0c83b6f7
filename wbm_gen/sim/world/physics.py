"""Physical checks of the brick model: pull-apart (clutch) force, drift of spawned structures, speed."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ...model.profile import WorkspaceProfile, load_profile
from ...model.task import Brick, Task, make_task
from .params import SimParams, load_sim_params, with_overrides
from .scene import TARGET, build_scene, import_mujoco


def pull_apart_force(top_type: str, on: str = "plate", profile: WorkspaceProfile | None = None,
                     params: SimParams | None = None, rate: float = 20.0, separation: float = 0.002,
                     settle: float = 0.3, max_force: float = 60.0) -> float:
    """Force (N) needed to pull a seated brick straight up off the plate or off a brick below.

    The top brick is spawned seated; after ``settle`` s an upward force at its
    centre of mass ramps at ``rate`` N/s (the lower brick is held by an equal
    downward force so only the stud joint is loaded); the force at which the
    top brick has risen ``separation`` relative to its support is returned.

    Args:
        top_type: Catalog type of the pulled brick (e.g. ``brick_2x2``).
        on: ``plate``, or a catalog type for the brick below (spawned on the plate).
        profile: Workspace profile.
        params: Simulation parameters.
        rate: Force ramp (N/s); slow enough to be quasi-static.
        separation: Rise (m) that counts as pulled apart.
        settle: Seconds simulated before the ramp.
        max_force: Give up (returns ``inf``) beyond this force.
    """
    mj = import_mujoco()
    prof = profile or load_profile()
    cx = (prof.assembly_plate.xmin + prof.assembly_plate.xmax) / 2
    cy = prof.lattice_origin[1] + round(((prof.assembly_plate.ymin + prof.assembly_plate.ymax) / 2
                                         - prof.lattice_origin[1]) / prof.stud_pitch) * prof.stud_pitch
    bricks = []
    z = prof.assembly_z
    if on != "plate":
        bricks.append(Brick("base", on, "blue", (cx, cy, z), (0, 0, 0)))
        z += prof.layer_height
    bricks.append(Brick("top", top_type, "red", (cx, cy, z), (0, 0, 0)))
    # every body awake: a sleeping brick would not feel the ramp until it wakes
    prm = with_overrides(params or load_sim_params(), {"solver": {"sleep": False}})
    scene = build_scene(make_task(bricks), prof, prm, spawn=TARGET)
    m, d = scene.model, scene.data
    top = scene.bricks["top"]
    base = scene.bricks.get("base")
    scene.run_for(settle)
    z0 = d.xpos[top][2] - (d.xpos[base][2] if base is not None else 0.0)
    dt = m.opt.timestep
    f = 0.0
    while f < max_force:
        f += rate * dt
        d.xfrc_applied[top, 2] = f
        if base is not None:
            d.xfrc_applied[base, 2] = -f
        mj.mj_step(m, d)
        rise = d.xpos[top][2] - (d.xpos[base][2] if base is not None else 0.0) - z0
        if rise > separation:
            return f
    return float("inf")


@dataclass(frozen=True)
class DriftResult:
    """How far a structure spawned assembled moved.

    Attributes:
        max_drift: Largest brick displacement (m) after ``seconds``.
        worst: Name of the brick that moved most.
        seconds: Simulated time.
        steps_per_s: Wall-clock physics steps per second.
        contacts: Active contacts at the end.
    """

    max_drift: float
    worst: str
    seconds: float
    steps_per_s: float
    contacts: int


def spawned_drift(task: Task, seconds: float = 5.0, profile: WorkspaceProfile | None = None,
                  params: SimParams | None = None, sleep: bool = False) -> DriftResult:
    """Spawn a task's target assembled on the plate and measure every brick's drift after ``seconds``.

    Args:
        task: The task whose ``blocks`` are spawned.
        seconds: Simulated time.
        profile: Workspace profile.
        params: Simulation parameters.
        sleep: Allow MuJoCo's island sleeping (as the runner does). Off by default: a
            structure that falls asleep stops drifting, which is not the physics under test.
    """
    prm = with_overrides(params or load_sim_params(), {"solver": {"sleep": bool(sleep)}})
    scene = build_scene(task, profile, prm, spawn=TARGET)
    start = {n: scene.brick_pose(n)[0] for n in scene.bricks}
    n = max(1, int(round(seconds / scene.model.opt.timestep)))
    t0 = time.perf_counter()
    scene.step(n)
    wall = time.perf_counter() - t0
    drift = {k: float(np.linalg.norm(scene.brick_pose(k)[0] - p)) for k, p in start.items()}
    worst = max(drift, key=drift.get)
    return DriftResult(drift[worst], worst, seconds, n / wall, int(scene.data.ncon))
