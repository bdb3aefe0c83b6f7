"""The camera perception: released initial layouts found from rendered RGB-D images, named right, within bounds, and
without reading a simulated brick pose."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wbm_gen.model import UsageError, load_task
from wbm_gen.model.rotation import yaw_of_quat
from wbm_gen.scoring.pose import symmetry, wrap
from wbm_gen.sim import build_scene
from wbm_gen.sim.sensors.camera_perception import CameraPerception, CameraSettings
from wbm_gen.sim.sensors.cameras import RGBD_OVERHEAD, add_perception_camera
from wbm_gen.sim.sensors.rgbd import back_project, to_world
from wbm_gen.sim.world.compose import spawned_bricks

#: Bounds of the estimate with a perfectly calibrated camera (the D415's noise only). Measured on these layouts:
#: planar <= 1.1 mm, yaw <= 0.5 deg, height <= 0.5 mm.
PLANAR_P95_MM, YAW_P95_DEG, Z_MAX_MM = 2.0, 1.5, 2.0


def _scene(gt, profile, tier, name):
    return build_scene(load_task(gt(tier, name)), profile, edit=lambda spec: add_perception_camera(spec, profile))


@pytest.fixture(scope="module")
def scenes(gt, profile):
    return {key: _scene(gt, profile, *key) for key in ((1, "task_001"), (4, "task_007"))}


def _truth(scene):
    out = {}
    for n in scene.bricks:
        p, q = scene.brick_pose(n)
        out[n] = (p.copy(), float(yaw_of_quat(q)))
    return out


def _errors(scene, seen, truth):
    """Per name: (planar mm, |yaw| deg, |z| mm) against the nearest true brick, and whether that one is of the same
    type and colour (identical bricks are interchangeable, as the scorer counts them)."""
    kinds = {b.name: (b.type, b.color) for b in spawned_bricks(scene.task, scene.spawn)}
    out = {}
    for n, o in seen.items():
        t = min(truth, key=lambda m: np.linalg.norm(truth[m][0] - o.pos))  # in 3-D: a stack shares its x, y
        e = o.pos - truth[t][0]
        sym = symmetry(kinds[n][0], scene.profile)
        out[n] = (math.hypot(e[0], e[1]) * 1000, abs(wrap(o.yaw - truth[t][1], sym)), abs(e[2]) * 1000,
                  kinds[t] == kinds[n])
    return out


@pytest.mark.parametrize("key", [(1, "task_001"), (4, "task_007")])
def test_every_pick_brick_is_found_named_by_type_and_colour_within_bounds(scenes, key):
    scene = scenes[key]
    p = CameraPerception(scene, np.random.default_rng(1), CameraSettings(calibration_mm=0, calibration_deg=0))
    truth = _truth(scene)
    errs = []
    for _ in range(2):
        seen = p.observe()
        assert sorted(seen) == sorted(scene.bricks)  # every brick of the pick area seen
        e = _errors(scene, seen, truth)
        assert all(same for *_, same in e.values())  # each name on a brick of its type and colour
        # and no two names on one brick
        assert len({min(truth, key=lambda m: np.hypot(*(truth[m][0][:2] - o.pos[:2]))) for o in seen.values()}) \
            == len(seen)
        errs += list(e.values())
    planar, yaw, z = (np.array([x[i] for x in errs]) for i in range(3))
    assert np.percentile(planar, 95) <= PLANAR_P95_MM, planar
    assert np.percentile(yaw, 95) <= YAW_P95_DEG, yaw
    assert z.max() <= Z_MAX_MM, z
    assert max(abs(o.tilt) for o in seen.values()) < 3.0  # flat on the plate, within the scorer's 3 deg
    # the diagnostics agree (they match identical bricks as the scorer does)
    d = [r for r in p.diagnostics if r["seen"]]
    assert len(d) == 2 * len(scene.bricks)
    assert max(r["planar_mm"] for r in d) == pytest.approx(planar.max(), abs=1e-6)
    assert p.count == 2 and len(p.seconds) == 2


def test_a_calibration_error_shifts_the_estimate_by_about_its_size(scenes):
    scene = scenes[(4, "task_007")]
    mm, deg = 2.0, 0.2
    p = CameraPerception(scene, np.random.default_rng(2), CameraSettings(calibration_mm=mm, calibration_deg=deg))
    e = _errors(scene, p.observe(), _truth(scene))
    planar = np.array([x[0] for x in e.values()])
    assert len(e) == len(scene.bricks) and all(x[3] for x in e.values())
    # at most the offset plus the turn at the camera's range (~1 m), plus the estimate's own error
    assert planar.max() <= mm + 1000 * math.radians(deg) * 1.0 + PLANAR_P95_MM
    assert p.describe()["calibration_mm"] == mm and "2 mm / 0.2 deg" in p.describe()["note"]


def test_the_estimate_reads_no_simulated_brick_pose(scenes, monkeypatch):
    scene = scenes[(1, "task_001")]
    truth = _truth(scene)
    p = CameraPerception(scene, np.random.default_rng(3),
                         CameraSettings(calibration_mm=0, calibration_deg=0, diagnostics=False))

    def refuse(*_a, **_k):
        raise AssertionError("the estimate read a simulated brick pose")

    monkeypatch.setattr(scene, "brick_pose", refuse)
    monkeypatch.setattr(scene, "brick_observed", refuse)
    monkeypatch.setattr(p, "_diagnostic_truth", refuse)
    monkeypatch.setattr(p, "_true", refuse)  # the base class's truth (its own diagnostics' source)
    # the bricks' body poses and joint positions garbled: only the rendered geometry (geom poses) stays
    d = scene.data
    saved = d.xpos.copy(), d.xquat.copy(), d.qpos.copy()
    ids = list(scene.bricks.values())
    try:
        d.xpos[ids] = np.nan
        d.xquat[ids] = np.nan
        d.qpos[:] = np.nan
        seen = p.observe()
    finally:
        d.xpos[:], d.xquat[:], d.qpos[:] = saved
    e = _errors(scene, seen, truth)
    assert sorted(seen) == sorted(scene.bricks)
    assert max(x[0] for x in e.values()) <= PLANAR_P95_MM and all(x[3] for x in e.values())


def test_identical_bricks_keep_their_names_as_they_move_and_a_hidden_one_is_not_seen(gt, profile):
    from wbm_gen.sim.world.common import import_mujoco

    scene = _scene(gt, profile, 4, "task_007")
    mj = import_mujoco()
    p = CameraPerception(scene, np.random.default_rng(4), CameraSettings(calibration_mm=0, calibration_deg=0))
    first = p.observe()
    kinds = {b.name: (b.type, b.color) for b in spawned_bricks(scene.task, scene.spawn)}
    twins = [n for n in first if list(kinds.values()).count(kinds[n]) > 1]
    assert twins  # tier4/task_007 has identical bricks
    a = twins[0]
    adr = scene.model.jnt_qposadr[scene.model.body_jntadr[scene.bricks[a]]]
    # move whichever brick the name a was put on by 2 cm in y, and hide another brick far off the table
    moved = min(scene.bricks, key=lambda m: np.hypot(*(scene.brick_pose(m)[0][:2] - first[a].pos[:2])))
    madr = scene.model.jnt_qposadr[scene.model.body_jntadr[scene.bricks[moved]]]
    hidden = next(n for n in scene.bricks if kinds[n] != kinds[a])
    hadr = scene.model.jnt_qposadr[scene.model.body_jntadr[scene.bricks[hidden]]]
    q0 = scene.data.qpos.copy()
    try:
        scene.data.qpos[madr + 1] += 0.02
        scene.data.qpos[hadr:hadr + 3] = (3.0, 3.0, 0.0)
        mj.mj_forward(scene.model, scene.data)
        after = p.observe()
    finally:
        scene.data.qpos[:] = q0
        mj.mj_forward(scene.model, scene.data)
    assert adr >= 0
    assert hidden not in after  # not seen: left out, not guessed
    assert {"observation": 2, "brick": hidden, "seen": False} in p.diagnostics
    assert np.hypot(*(after[a].pos[:2] - first[a].pos[:2] - (0.0, 0.02))) < 0.002  # a followed its brick
    for n in after:
        if n not in (a, hidden):
            assert np.hypot(*(after[n].pos[:2] - first[n].pos[:2])) < 0.003  # the others kept theirs


def test_the_overhead_camera_sees_the_plates_where_the_profile_puts_them(scenes):
    scene = scenes[(1, "task_001")]
    p = CameraPerception(scene, np.random.default_rng(0), CameraSettings(calibration_mm=0, calibration_deg=0))
    img = p._renderers[RGBD_OVERHEAD].images(scene.model, scene.data, (RGBD_OVERHEAD,), depth=True)
    k = p.sensors[RGBD_OVERHEAD].intrinsics
    pts, _ = back_project(img[f"{RGBD_OVERHEAD}_depth"][..., 0], k)
    world = to_world(pts, *p._camera_pose(RGBD_OVERHEAD))
    # the true depth back-projected through the intrinsics puts the first pick plate's left edge where it is: its
    # top at pick_z within 3 mm inside the edge, the table (4 mm below the assembly plate's top) 3 mm outside it
    pl = scene.profile.pick_plates[0]
    band = (world[:, 1] > pl.ymin + 0.05) & (world[:, 1] < pl.ymax - 0.05)
    inside = band & (world[:, 0] > pl.xmin + 0.003) & (world[:, 0] < pl.xmin + 0.02)
    outside = band & (world[:, 0] < pl.xmin - 0.003) & (world[:, 0] > pl.xmin - 0.02)
    assert inside.sum() > 1000 and outside.sum() > 1000
    assert np.allclose(world[inside, 2], scene.profile.pick_z, atol=2e-4)
    table = scene.profile.assembly_z - float(scene.params.plate["thickness"])
    assert np.allclose(world[outside, 2], table, atol=2e-4)


def test_ideal_segmentation_says_so_and_finds_the_same(scenes):
    scene = scenes[(1, "task_001")]
    p = CameraPerception(scene, np.random.default_rng(5),
                         CameraSettings(calibration_mm=0, calibration_deg=0, segmentation="ideal"))
    seen = p.observe()
    assert sorted(seen) == sorted(scene.bricks)
    assert "segmentation buffer" in p.describe()["note"] and p.describe()["segmentation"] == "ideal"
    assert "segmentation buffer" not in CameraPerception(scene, np.random.default_rng(5)).describe()["note"]


def test_a_scene_without_the_camera_or_a_bad_setting_is_refused(gt, profile, scenes):
    bare = build_scene(load_task(gt(1, "task_001")), profile)
    assert bare.model.ncam == scenes[(1, "task_001")].model.ncam - 1  # default models are left as they were
    with pytest.raises(UsageError, match=RGBD_OVERHEAD):
        CameraPerception(bare, np.random.default_rng(0))
    with pytest.raises(UsageError, match="segmentation"):
        CameraPerception(scenes[(1, "task_001")], np.random.default_rng(0), CameraSettings(segmentation="magic"))
    with pytest.raises(UsageError, match="'nope'"):
        CameraPerception(scenes[(1, "task_001")], np.random.default_rng(0)).observe(["nope"])


def test_a_brick_held_under_the_palm_is_seen_by_the_wrist_camera_only(gt, profile):
    from wbm_gen.sim.world.common import import_mujoco

    scene = _scene(gt, profile, 1, "task_001")
    mj, m, d = import_mujoco(), scene.model, scene.data
    name, lift = "4x2_brick_1", 0.1
    pos = scene.brick_pose(name)[0]
    # the hand put where it holds the brick 10 cm up: its fingertips grip_depth below the brick's top
    hand = m.jnt_qposadr[m.joint("hand").id]
    d.qpos[hand:hand + 3] = pos + (0.0, 0.0, profile.layer_height - profile.gripper.grip_depth + lift)
    brick = m.jnt_qposadr[m.body_jntadr[scene.bricks[name]]]
    d.qpos[brick + 2] += lift
    mj.mj_forward(m, d)
    held = scene.brick_pose(name)[0]
    overhead = CameraPerception(scene, np.random.default_rng(6), CameraSettings(calibration_mm=0, calibration_deg=0,
                                                                                wrist=False))
    assert name not in overhead.observe()  # the palm hides it from above
    both = CameraPerception(scene, np.random.default_rng(6), CameraSettings(calibration_mm=0, calibration_deg=0))
    assert list(both.sensors) == [RGBD_OVERHEAD, "wrist"]
    o = both.observe()[name]
    assert np.hypot(*(o.pos[:2] - held[:2])) < 0.002 and abs(o.pos[2] - held[2]) < 0.001
    assert "RealSense D405" in both.describe()["note"]


def test_a_partly_covered_brick_of_a_built_target_is_fitted_and_a_covered_one_left_out(gt, profile):
    from wbm_gen.sim.world.scene import TARGET

    # tier3/task_004's target: blue 2x2_brick_1 and red 2x2_brick_2 side by side on the plate, red 2x2_brick_3
    # across both (half of each hidden), yellow 2x2_brick_4 exactly on brick_3 (which is then hidden whole)
    task = load_task(gt(3, "task_004"))
    scene = build_scene(task, profile, spawn=TARGET, edit=lambda spec: add_perception_camera(spec, profile))
    p = CameraPerception(scene, np.random.default_rng(7), CameraSettings(calibration_mm=0, calibration_deg=0))
    truth = _truth(scene)
    seen = p.observe()
    assert "2x2_brick_3" not in seen  # covered whole: not seen, not guessed
    assert {"2x2_brick_1", "2x2_brick_4"} <= set(seen)
    e = _errors(scene, seen, truth)
    assert e["2x2_brick_1"][0] <= PLANAR_P95_MM and e["2x2_brick_1"][3]  # half hidden: the known footprint fitted
    assert e["2x2_brick_1"][2] <= Z_MAX_MM and e["2x2_brick_4"][2] <= Z_MAX_MM
    assert p.confidence["2x2_brick_1"] < p.confidence["2x2_brick_4"]


def test_on_the_panda_the_policy_wrist_camera_is_used_and_the_pick_area_found(gt, profile):
    from wbm_gen.sim.robots.panda_model import build_panda_scene
    from wbm_gen.sim.sensors.cameras import EYE_IN_HAND, add_policy_cameras

    def edit(spec):
        add_policy_cameras(spec, profile)
        add_perception_camera(spec, profile)

    scene = build_panda_scene(load_task(gt(4, "task_007")), profile, edit=edit)
    p = CameraPerception(scene, np.random.default_rng(8), CameraSettings())  # sim.yaml's 2 mm / 0.2 deg
    assert list(p.sensors) == [RGBD_OVERHEAD, EYE_IN_HAND]
    e = _errors(scene, p.observe(), _truth(scene))
    assert len(e) == len(scene.bricks) and all(x[3] for x in e.values())
    assert max(x[0] for x in e.values()) <= 2.0 + 1000 * math.radians(0.2) + PLANAR_P95_MM


def test_colour_segmentation_agrees_with_the_renderer_s_own(scenes):
    from wbm_gen.sim.sensors.segment import colour_masks

    scene = scenes[(4, "task_007")]
    p = CameraPerception(scene, np.random.default_rng(9), CameraSettings(segmentation="ideal"))
    img = p._renderers[RGBD_OVERHEAD].images(scene.model, scene.data, (RGBD_OVERHEAD,), segmentation=True)
    truth = p._ideal_masks(img[f"{RGBD_OVERHEAD}_segmentation"][..., 0])  # MuJoCo's: which brick each pixel shows
    mine = colour_masks(img[f"{RGBD_OVERHEAD}_image"], p._hues, p._pp.min_saturation, p._pp.hue_tolerance)
    brick = np.any(list(truth.values()), axis=0)
    for colour, m in mine.items():
        t = truth[colour]
        # by colour alone (no height yet), most of each brick (measured 86-96 %: its edge pixels blend with the
        # background, its shaded sides are greyer)
        assert (m & t).sum() >= 0.8 * t.sum(), colour
        assert (m & ~brick).sum() <= 0.001 * (~brick).sum(), colour  # and next to nothing else


def test_the_same_seed_sees_the_same_and_another_seed_not(scenes):
    scene = scenes[(1, "task_001")]

    def looks(seed):
        p = CameraPerception(scene, np.random.default_rng(seed), CameraSettings(diagnostics=False))
        return [(n, o.pos.tolist(), o.yaw) for _ in range(2) for n, o in sorted(p.observe().items())], p.calibration

    (a, ca), (b, cb), (c, cc) = looks(11), looks(11), looks(12)
    assert a == b and np.array_equal(ca["rgbd_overhead"].offset, cb["rgbd_overhead"].offset)
    assert a != c and not np.array_equal(ca["rgbd_overhead"].offset, cc["rgbd_overhead"].offset)
    assert a[:2] != a[2:]  # each observation draws its depth noise afresh


def test_make_perception_makes_it_and_the_base_protocol_holds(scenes):
    from wbm_gen.sim import make_perception

    scene = scenes[(1, "task_001")]
    p = make_perception("camera", scene, seed=3)
    assert isinstance(p, CameraPerception) and p.describe()["name"] == "camera"
    seen = p.observe()
    assert p.first is not None and sorted(p.first) == sorted(scene.bricks)
    assert all(0.0 < o.confidence <= 1.0 for o in seen.values())
    # the base class's diagnostic: (planar m, yaw deg) per reported pose, identical bricks matched
    assert len(p.errors) == len(seen) and max(e[0] for e in p.errors) < 0.01
    one = p.observe(["4x2_brick_1"])
    assert list(one) == ["4x2_brick_1"] and len(p.errors) == len(seen) + 1
