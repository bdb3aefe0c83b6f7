"""The composed task world builds exactly the model the MJCF-text scenes of commit c99f8b8 built."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from model_digest import CASES, build, digest

REFERENCE = json.loads((Path(__file__).resolve().parents[1] / "data" / "world_digests.json").read_text())


def test_the_reference_was_made_with_the_pinned_mujoco():
    import mujoco

    assert REFERENCE["mujoco"] == mujoco.__version__, "regenerate: python tests/sim/model_digest.py --write ..."


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_composed_scene_equals_the_mjcf_scene(dataset, case):
    cid, *rest = case
    want, got = REFERENCE["cases"][cid], digest(build(dataset, *rest))
    assert got["sizes"] == want["sizes"]
    differ = sorted(g for g in want["groups"].keys() | got["groups"].keys()
                    if want["groups"].get(g) != got["groups"].get(g))
    assert differ == []


def test_look_at_aims_a_camera_at_its_target():
    from wbm_gen.sim.world.compose import look_at
    from wbm_gen.sim.world.scene import import_mujoco

    mj = import_mujoco()
    spec = mj.MjSpec()
    pos, target = np.array([1.0, -1.0, 1.0]), np.array([0.2, 0.1, 0.1])
    spec.worldbody.add_camera(name="c", pos=pos.tolist(), xyaxes=look_at(pos, target).tolist())
    m = spec.compile()
    d = mj.MjData(m)
    mj.mj_forward(m, d)
    frame = d.cam_xmat[0].reshape(3, 3)
    ahead = (target - pos) / np.linalg.norm(target - pos)
    assert np.allclose(-frame[:, 2], ahead) and abs(frame[2, 0]) < 1e-12  # looks along -z; x level (z up)


def test_the_world_holds_no_robot_and_each_robot_attaches_itself(gt, profile):
    from wbm_gen.model import load_task
    from wbm_gen.sim.robots.kinematics import PREFIX
    from wbm_gen.sim.robots.panda_model import PandaScene, build_panda_scene
    from wbm_gen.sim.world.compose import compose_world
    from wbm_gen.sim.world.params import load_sim_params
    from wbm_gen.sim.world.scene import build_scene

    task = load_task(gt(1, "task_001"))
    bare = compose_world(task, profile, load_sim_params()).compile()
    assert (bare.nu, bare.nsensor, bare.neq, bare.nmocap) == (0, 0, 0, 0)
    assert bare.nbody == 2 + len(task.initial_blocks)  # the world, the assembly plate, the bricks
    hand = build_scene(task, profile).model
    assert hand.body("hand_target").mocapid[0] == 0 and hand.sensor("wrist_force").id == 0
    panda = build_scene(task, profile, robot="panda")
    assert isinstance(panda, PandaScene) and panda.robot is not None
    m = panda.model
    names = {m.body(i).name for i in range(m.nbody)}
    assert not names & {"hand_target", "flange", "hand", "finger_left", "finger_right"}
    assert all(m.actuator(i).name.startswith(PREFIX) for i in range(m.nu)) and m.nmocap == 0
    assert build_panda_scene(task, profile).model.nbody == m.nbody


def test_an_unknown_robot_is_a_usage_error(gt, profile):
    from wbm_gen.model import UsageError, load_task
    from wbm_gen.sim.world.scene import build_scene

    with pytest.raises(UsageError, match="robot must be one of hand, panda, not 'ur5'"):
        build_scene(load_task(gt(1, "task_001")), profile, robot="ur5")
