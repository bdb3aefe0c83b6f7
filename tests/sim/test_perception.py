"""Perception: the oracle reports the simulator exactly; the noisy one carries a bias per brick that more looks do
not average away, plus a per-look jitter, and sees a held brick only through the wrist camera."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from wbm_gen.model import UsageError, load_task
from wbm_gen.model.rotation import tilt_of_quat, yaw_of_quat
from wbm_gen.runtime.seeds import perception_generator
from wbm_gen.sim import build_scene, make_perception
from wbm_gen.sim.sensors.perception import NoisyPerception, Perception, PerceptionSpec, perception_spec
from wbm_gen.sim.world.scene import import_mujoco

BRICK = "4x2_brick_1"


@pytest.fixture(scope="module")
def scene(gt, profile):
    return build_scene(load_task(gt(1, "task_001")), profile)


def _noisy(scene, seed, bias=1.0, yaw_bias=1.0, jitter=0.3, yaw_jitter=0.3):
    spec = perception_spec("noisy", bias_mm=bias, yaw_bias_deg=yaw_bias, jitter_mm=jitter, yaw_jitter_deg=yaw_jitter)
    return NoisyPerception(scene, perception_generator(seed), spec)


def _move(scene, name, dx):
    m, d = scene.model, scene.data
    adr = m.jnt_qposadr[m.body_jntadr[scene.bricks[name]]]
    d.qpos[adr] += dx
    import_mujoco().mj_forward(m, d)


def test_oracle_reports_the_simulated_pose_exactly(scene):
    seen = make_perception("oracle", scene).observe()
    assert sorted(seen) == sorted(scene.bricks)
    for name, o in seen.items():
        pos, q = scene.brick_pose(name)
        assert np.array_equal(o.pos, pos) and o.yaw == yaw_of_quat(q) and o.tilt == tilt_of_quat(q)
    p = make_perception("oracle", scene)
    assert p.describe()["note"].startswith("oracle: exact")
    p.observe()
    assert all(e == (0.0, 0.0) for e in p.errors) and sorted(p.first) == sorted(scene.bricks)


def test_observe_takes_names_and_refuses_an_unknown_one(scene):
    p = Perception(scene)
    assert list(p.observe(["4x2_brick_2"])) == ["4x2_brick_2"]
    assert p.first is None  # a look at some bricks is not the layout
    with pytest.raises(UsageError, match="'nope'"):
        p.observe(["nope"])


def test_noisy_perception_is_deterministic_per_episode_seed_and_leaves_the_simulation_alone(scene):
    from wbm_gen.runtime.seeds import episode_seed

    def draws(seed, key):
        p = make_perception("noisy", scene, seed=episode_seed(seed, key))
        return [(o.pos.tolist(), o.yaw) for _ in range(5) for o in p.observe().values()]

    qpos = scene.data.qpos.copy()
    a = draws(3, "tier1/task_001")
    assert a == draws(3, "tier1/task_001")
    assert a != draws(4, "tier1/task_001") and a != draws(3, "tier1/task_002")
    assert a[0] != a[2]  # the jitter: each look at a still brick differs a little
    assert np.array_equal(scene.data.qpos, qpos)  # it perturbs what it reports, never the simulator


def test_a_bias_does_not_average_out(scene):
    """Many looks at a still brick give the biased pose. The first look draws the brick's bias (three standard
    normals times the bias sigmas) and then its jitter, so the bias is the first three draws of the same
    generator, taken independently here."""
    n = 400
    p = _noisy(scene, seed=11)
    looks = [p.observe([BRICK])[BRICK] for _ in range(n)]
    pos, q = scene.brick_pose(BRICK)
    z = perception_generator(11).normal(0.0, 1.0, 3)
    bias = np.array([z[0] * 0.001, z[1] * 0.001])
    mean = np.mean([o.pos[:2] for o in looks], axis=0)
    # the mean of n looks is the true pose plus the bias, to 5 standard errors of the 0.3 mm jitter ...
    assert np.all(np.abs(mean - (pos[:2] + bias)) < 5 * 0.0003 / math.sqrt(n))
    assert abs(np.mean([o.yaw for o in looks]) - (yaw_of_quat(q) + z[2])) < 5 * 0.3 / math.sqrt(n)
    # ... and the looks scatter about it by the jitter: sum of squares chi-square with 2n dof
    dev = (np.array([o.pos[:2] for o in looks]) - (pos[:2] + bias)) / 0.0003
    assert abs(float(np.sum(dev ** 2)) - 2 * n) < 5 * math.sqrt(4 * n)


def test_across_episodes_the_mean_of_many_looks_spreads_by_the_bias(scene):
    # 300 episodes of 30 looks each: the mean's error per axis has sigma hypot(1, 0.3 / sqrt(30)) = 1.0015 mm, not
    # the 0.18 mm independent draws would average to
    means = np.array([np.mean([p.observe([BRICK])[BRICK].pos[0] for _ in range(30)])
                      for p in (_noisy(scene, seed=s) for s in range(300))])
    z = (means - scene.brick_pose(BRICK)[0][0]) / (math.hypot(1.0, 0.3 / math.sqrt(30)) * 0.001)
    assert abs(float(np.sum(z ** 2)) - 300) < 5 * math.sqrt(600)


def test_the_bias_is_drawn_again_when_the_brick_comes_to_rest_elsewhere(gt, profile):
    sc = build_scene(load_task(gt(1, "task_001")), profile)
    p = _noisy(sc, seed=2, jitter=0.0, yaw_jitter=0.0)
    first = p.observe([BRICK])[BRICK].pos - sc.brick_pose(BRICK)[0]
    _move(sc, BRICK, 0.0004)  # within a millimetre: the same place, the same bias
    assert np.allclose(p.observe([BRICK])[BRICK].pos - sc.brick_pose(BRICK)[0], first, atol=1e-12)
    _move(sc, BRICK, 0.02)  # 2 cm away: seen afresh
    again = p.observe([BRICK])[BRICK].pos - sc.brick_pose(BRICK)[0]
    # each look draws three normals of bias when the brick is somewhere new, then three of (here zero) jitter:
    # the first bias, its jitter, the second look's jitter, then the second bias
    z = perception_generator(2).normal(0.0, 1.0, 12)
    assert np.allclose(first[:2], z[:2] * 0.001) and np.allclose(again[:2], z[9:11] * 0.001)


def test_a_held_brick_is_seen_by_the_wrist_camera_only_with_a_bias_of_its_own(gt, profile, monkeypatch):
    sc = build_scene(load_task(gt(1, "task_001")), profile)
    p = _noisy(sc, seed=4, jitter=0.0, yaw_jitter=0.0)
    on_table = p.observe([BRICK])[BRICK].pos - sc.brick_pose(BRICK)[0]
    monkeypatch.setattr(type(sc), "held_bricks", lambda self: [BRICK])
    held = [p.observe([BRICK])[BRICK].pos - sc.brick_pose(BRICK)[0] for _ in range(3)]
    # the fixed cameras' bias and a (zero) jitter, then the wrist camera's bias
    z = perception_generator(4).normal(0.0, 1.0, 9)
    assert np.allclose(held[0][:2], z[6:8] * 0.001) and np.allclose(held[2], held[0], atol=1e-12)
    assert not np.allclose(held[0], on_table)
    monkeypatch.setattr(type(sc), "held_bricks", lambda self: [])
    # let go where it was: the fixed cameras see it again, as they did (it did not move)
    assert np.allclose(p.observe([BRICK])[BRICK].pos - sc.brick_pose(BRICK)[0], on_table, atol=1e-12)


def test_a_brick_the_fingers_pinch_is_held(gt, monkeypatch):
    """The hand scene's executor grasps the first brick: at the look above its target the scene says it is held,
    and while the hand is away from it no brick is."""
    from wbm_gen.sim.sensors import perception as per

    seen_held: list[tuple[tuple[str, ...] | None, list[str]]] = []

    class Spy(per.Perception):
        def observe(self, names=None):
            seen_held.append((None if names is None else tuple(names), self._scene.held_bricks()))
            return super().observe(names)

    from wbm_gen.sim import run_task

    monkeypatch.setattr(per, "make_perception", lambda spec, scene, seed=None: Spy(scene))
    rec = run_task(gt(1, "task_001"), robot="hand")
    assert rec.score["success"]
    looks_at_held = [(n, h) for n, h in seen_held if n is not None]
    assert looks_at_held and all(h == list(n) for n, h in looks_at_held)
    assert seen_held[0] == (None, [])  # the first look, at the layout, with nothing in the hand


def test_zero_errors_are_the_oracle_and_bad_choices_are_usage_errors(scene):
    p = make_perception(perception_spec("noisy", bias_mm=0, yaw_bias_deg=0, jitter_mm=0, yaw_jitter_deg=0), scene)
    o, exact = p.observe(), Perception(scene).observe()
    assert all(np.array_equal(o[k].pos, exact[k].pos) and o[k].yaw == exact[k].yaw for k in o)
    with pytest.raises(UsageError, match="oracle, noisy, camera"):
        make_perception("sonar", scene)
    with pytest.raises(UsageError, match="bias mm"):
        perception_spec("noisy", bias_mm=float("nan"))
    with pytest.raises(UsageError, match="yaw jitter deg"):
        perception_spec("noisy", yaw_jitter_deg=-1.0)
    with pytest.raises(UsageError, match="add --perception noisy"):
        perception_spec("oracle", jitter_mm=0.5)
    assert perception_spec("noisy") == PerceptionSpec("noisy", 1.0, 1.0, 0.3, 0.3)  # the documented defaults


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), s1=st.floats(0.1, 5.0), s2=st.floats(0.1, 5.0))
def test_errors_scale_with_their_sigmas_draw_for_draw(scene, seed, s1, s2):
    # the same generator draws the same standard normals: the reported error is sigma times them, so the errors
    # at two sigmas (bias and jitter scaled alike) are in the ratio of the sigmas; height and tilt never move
    a = _noisy(scene, seed, s1, s1, 0.3 * s1, 0.3 * s1).observe()
    b = _noisy(scene, seed, s2, s2, 0.3 * s2, 0.3 * s2).observe()
    exact = Perception(scene).observe()
    for n in exact:
        ea, eb = a[n].pos - exact[n].pos, b[n].pos - exact[n].pos
        assert np.allclose(eb * s1, ea * s2, rtol=0, atol=1e-12)
        assert math.isclose((b[n].yaw - exact[n].yaw) * s1, (a[n].yaw - exact[n].yaw) * s2, abs_tol=1e-9)
        assert ea[2] == eb[2] == 0.0 and a[n].tilt == b[n].tilt == exact[n].tilt
