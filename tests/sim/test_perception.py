"""Perception: the oracle reports the simulator exactly; the noisy one is seeded, per observation, of the asked sigma."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from wbm_gen.model import UsageError, load_task
from wbm_gen.model.rotation import tilt_of_quat, yaw_of_quat
from wbm_gen.sim import build_scene, make_perception
from wbm_gen.runtime.seeds import perception_generator
from wbm_gen.sim.sensors.perception import NoisyPerception, Perception


@pytest.fixture(scope="module")
def scene(gt, profile):
    return build_scene(load_task(gt(1, "task_001")), profile)


def test_oracle_reports_the_simulated_pose_exactly(scene):
    seen = make_perception("oracle", scene).observe()
    assert sorted(seen) == sorted(scene.bricks)
    for name, o in seen.items():
        pos, q = scene.brick_pose(name)
        assert np.array_equal(o.pos, pos) and o.yaw == yaw_of_quat(q) and o.tilt == tilt_of_quat(q)
    assert make_perception("oracle", scene).describe()["note"].startswith("oracle: exact")


def test_observe_takes_names_and_refuses_an_unknown_one(scene):
    p = Perception(scene)
    assert list(p.observe(["4x2_brick_2"])) == ["4x2_brick_2"]
    with pytest.raises(UsageError, match="'nope'"):
        p.observe(["nope"])


def test_noisy_perception_is_deterministic_per_episode_seed_and_leaves_the_simulation_alone(scene):
    from wbm_gen.runtime.seeds import episode_seed

    def draws(seed, key):
        p = make_perception("noisy", scene, seed=episode_seed(seed, key), pose_noise_mm=1.0, yaw_noise_deg=1.0)
        return [(o.pos.tolist(), o.yaw) for _ in range(5) for o in p.observe().values()]

    qpos = scene.data.qpos.copy()
    a = draws(3, "tier1/task_001")
    assert a == draws(3, "tier1/task_001")
    assert a != draws(4, "tier1/task_001") and a != draws(3, "tier1/task_002")
    # every observation draws afresh: the same brick is reported differently each time
    assert a[0] != a[2]
    assert np.array_equal(scene.data.qpos, qpos)  # it perturbs what it reports, never the simulator


def test_noisy_errors_have_the_requested_sigma_and_leave_height_and_tilt_exact(scene):
    sigma_mm, sigma_deg, n = 1.5, 2.0, 3000
    p = NoisyPerception(scene, perception_generator(7), sigma_mm, sigma_deg)
    pos, q = scene.brick_pose("4x2_brick_1")
    yaw, tilt = yaw_of_quat(q), tilt_of_quat(q)
    obs = [p.observe(["4x2_brick_1"])["4x2_brick_1"] for _ in range(n)]
    dx = np.array([(o.pos[0] - pos[0]) * 1000 / sigma_mm for o in obs])
    dy = np.array([(o.pos[1] - pos[1]) * 1000 / sigma_mm for o in obs])
    dyaw = np.array([(o.yaw - yaw) / sigma_deg for o in obs])
    for z in (dx, dy, dyaw):
        # standardised errors: the sum of squares is chi-square with n degrees of freedom, mean n and
        # standard deviation sqrt(2n) = 77.5; 5 of those is a 1-in-3-million false alarm. The mean of n
        # standard normals has standard deviation 1/sqrt(n): 5 / sqrt(n) = 0.091
        assert abs(float(np.sum(z ** 2)) - n) < 5 * math.sqrt(2 * n)
        assert abs(float(np.mean(z))) < 5 / math.sqrt(n)
    # x and y errors independent: their correlation is within 5 / sqrt(n) of 0
    assert abs(float(np.corrcoef(dx, dy)[0, 1])) < 5 / math.sqrt(n)
    assert all(o.pos[2] == pos[2] and o.tilt == tilt for o in obs)
    d = p.describe()
    assert (d["name"], d["pose_noise_mm"], d["yaw_noise_deg"]) == ("noisy", 1.5, 2.0)


def test_zero_noise_is_the_oracle_and_bad_choices_are_usage_errors(scene):
    p = make_perception("noisy", scene, pose_noise_mm=0.0, yaw_noise_deg=0.0)
    o, exact = p.observe(), Perception(scene).observe()
    assert all(np.array_equal(o[k].pos, exact[k].pos) and o[k].yaw == exact[k].yaw for k in o)
    with pytest.raises(UsageError, match="oracle, noisy"):
        make_perception("camera", scene)
    with pytest.raises(UsageError, match="pose_noise_mm"):
        make_perception("noisy", scene, pose_noise_mm=float("nan"))
    with pytest.raises(UsageError, match="yaw_noise_deg"):
        make_perception("noisy", scene, yaw_noise_deg=-1.0)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), s1=st.floats(0.1, 5.0), s2=st.floats(0.1, 5.0))
def test_noise_scales_with_its_sigma_draw_for_draw(scene, seed, s1, s2):
    # the same generator draws the same standard normals: the reported error is sigma times them, so
    # the errors at two sigmas are in the ratio of the sigmas, and height and tilt never move
    a = NoisyPerception(scene, perception_generator(seed), s1, s1).observe()
    b = NoisyPerception(scene, perception_generator(seed), s2, s2).observe()
    exact = Perception(scene).observe()
    for n in exact:
        ea, eb = a[n].pos - exact[n].pos, b[n].pos - exact[n].pos
        assert np.allclose(eb * s1, ea * s2, rtol=0, atol=1e-12)
        assert math.isclose((b[n].yaw - exact[n].yaw) * s1, (a[n].yaw - exact[n].yaw) * s2, abs_tol=1e-9)
        assert ea[2] == eb[2] == 0.0 and a[n].tilt == b[n].tilt == exact[n].tilt
