"""Bricks hold by physics alone: seated stacks stay, unsupported bricks fall, clutch force in the Duplo range."""

from __future__ import annotations

import numpy as np

from wbm_gen.model import Brick, load_task, make_task
from wbm_gen.sim import build_scene
from wbm_gen.sim.world.physics import pull_apart_force, spawned_drift
from wbm_gen.sim.world.scene import TARGET


def test_two_brick_stack_stays_seated_after_one_second(gt, profile):
    task = load_task(gt(1, "task_001"))
    scene = build_scene(task, profile, spawn=TARGET)
    scene.run_for(1.0)
    for b in task.blocks:
        pos = scene.brick_observed(b.name).pos
        assert np.linalg.norm(np.subtract(pos, b.pos)) < 3e-4


def test_a_brick_with_nothing_under_it_falls(profile):
    # the same second layer without its support: no weld or snap keeps it up
    task = make_task([Brick("top", "brick_4x2", "red", (0.0, 0.148, 0.0191), (0, 0, 0))])
    scene = build_scene(task, profile, spawn=TARGET)
    scene.run_for(0.5)
    assert scene.brick_observed("top").pos[2] < 0.005


def test_cantilever_structure_drifts_under_a_millimetre(gt, profile):
    r = spawned_drift(load_task(gt(4, "task_002")), seconds=1.0, profile=profile)
    assert r.max_drift < 1e-3


def test_pull_apart_force_is_in_the_duplo_range(profile):
    f = pull_apart_force("brick_2x2", "plate", profile)
    assert 6.0 <= f <= 18.0
