"""Pictures: the arm is in them, and the target camera is close enough to see the product's bricks."""

from __future__ import annotations

import numpy as np

from wbm_gen.model import load_task
from wbm_gen.sim.world.params import load_sim_params
from wbm_gen.sim.world.render import render_image
from wbm_gen.sim.run.runner import AFTER_CAMERA, BEFORE_CAMERA, make_scene
from wbm_gen.sim.world.scene import INITIAL, TARGET

W, H = 160, 120


def _changed(a: np.ndarray, b: np.ndarray) -> float:
    """Fraction of pixels that differ between two pictures of one camera (more than 30 of 255 in a channel)."""
    return float((np.abs(a.astype(int) - b.astype(int)).max(axis=2) > 30).mean())


def test_the_arm_is_in_the_picture_and_the_target_camera_frames_the_product(gt, profile):
    task = load_task(gt(4, "task_007"))  # 12 bricks, 4 layers
    prm = load_sim_params()
    shot = {(robot, spawn, cam): render_image(make_scene(task, profile, prm, robot, spawn=spawn), cam, W, H)
            for robot in ("panda", "hand") for spawn in (INITIAL, TARGET) for cam in (BEFORE_CAMERA, AFTER_CAMERA)}
    # the whole-scene camera sees the Panda: swapping it for the small floating hand changes a large area
    assert _changed(shot["panda", INITIAL, BEFORE_CAMERA], shot["hand", INITIAL, BEFORE_CAMERA]) > 0.05
    # the product, assembled versus absent (its bricks on the pick plates instead): in the target camera it
    # fills a tenth of the frame or more; from the whole-scene camera the plate is small
    product = _changed(shot["panda", TARGET, AFTER_CAMERA], shot["panda", INITIAL, AFTER_CAMERA])
    assert product > 0.08
    far = _changed(shot["panda", TARGET, BEFORE_CAMERA], shot["panda", INITIAL, BEFORE_CAMERA])
    assert product > 2 * far
