"""The executor's geometry helpers: pure functions, each against a hand derivation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wbm_gen.model.task import Brick
from wbm_gen.sim.executor import geometry as geo
from wbm_gen.sim.sensors.perception import Observed


def _b(name, x, y, z=0.0, kind="brick_2x2", yaw=0):
    return Brick(name, kind, "red", (x, y, z), (0, 0, yaw))


def test_held_sigma_is_the_inverse_variance_combination():
    # two equal estimates of 1 mm: 1 / sqrt(1/1 + 1/1) = 0.7071 mm
    assert geo.held_sigma(0.001, 0.001, 1) == pytest.approx(0.001 / math.sqrt(2))
    # 20 looks at 1 mm are 1 / sqrt(20) mm; with the grasp's 1 mm: 1 / sqrt(20 + 1) mm = 0.2182 mm
    assert geo.held_sigma(0.001, 0.001, 20) == pytest.approx(0.001 / math.sqrt(21))
    assert geo.held_sigma(0.0, 0.001, 20) == 0.0  # exact looks know the place exactly
    assert geo.held_sigma(0.001, 0.0, 4) == pytest.approx(0.0005)  # no grasp estimate: the looks alone


def test_look_weight():
    assert geo.look_weight(0.0, 0.001, 1) == 1.0  # exact looks: all weight on them
    assert geo.look_weight(0.001, 0.0, 1) == 0.0  # no creep: the grasp's estimate holds
    assert geo.look_weight(0.001, 0.001, 1) == pytest.approx(0.5)
    # 4 looks halve the looks' sigma: weights 1 / 0.25 against 1 / 1 -> 0.8
    assert geo.look_weight(0.001, 0.001, 4) == pytest.approx(0.8)


def test_moved_limit():
    assert geo.moved_limit(0.0, 0.001) == 0.001
    # the difference of two looks at 1 mm has sigma sqrt(2) mm; three of those: 4.243 mm
    assert geo.moved_limit(0.001, 0.001) == pytest.approx(0.0042426, abs=1e-7)


def test_top_of_structure(profile):
    H = profile.layer_height
    assert geo.top_of_structure([], profile) == pytest.approx(profile.assembly_z + H)
    flat = Observed(np.array([0.0, 0.1, H]), 0.0, 0.0)
    assert geo.top_of_structure([flat], profile) == pytest.approx(2 * H)
    # a brick on its side: its far corner is half the largest brick's diagonal (4x2: sqrt(4^2 + 2^2) * 16 mm / 2)
    side = Observed(np.array([0.0, 0.1, 0.0]), 0.0, 90.0)
    assert geo.top_of_structure([side], profile) == pytest.approx(math.hypot(4, 2) * 0.016 / 2, abs=1e-12)


def test_neighbours_on_a_layer(profile):
    # 2x2 bodies are 31.8 mm on a 32 mm pitch: side by side they are one 0.2 mm body gap apart
    left, me, right = _b("l", 0.0, 0.148), _b("m", 0.032, 0.148), _b("r", 0.064, 0.148)
    assert geo.neighbours(me, [], profile) == ([0.0, 0.0], False)
    assert geo.neighbours(me, [left], profile) == ([1.0, 0.0], False)  # pushed +x, away from the low side
    assert geo.neighbours(me, [right], profile) == ([-1.0, 0.0], False)
    assert geo.neighbours(me, [left, right], profile) == ([0.0, 0.0], True)  # between two: no side to go
    # the layer above is not beside it, nor a brick two studs away
    assert geo.neighbours(me, [_b("up", 0.0, 0.148, profile.layer_height)], profile) == ([0.0, 0.0], False)
    assert geo.neighbours(me, [_b("far", -0.032, 0.148)], profile) == ([0.0, 0.0], False)


def test_tracked_update():
    t = {}
    m, k = geo.tracked_update(t, "a", np.array([0.0, 0.0]), 0.001)
    assert (k, m.tolist()) == (1, [0.0, 0.0])
    t["a"] = (m, k)
    m, k = geo.tracked_update(t, "a", np.array([0.0004, 0.0]), 0.001)
    assert k == 2 and m == pytest.approx([0.0002, 0.0])
    t["a"] = (m, k)
    # 2 cm away: it moved, the mean starts again from this look
    m, k = geo.tracked_update(t, "a", np.array([0.02, 0.0]), 0.001)
    assert k == 1 and m.tolist() == [0.02, 0.0]


def test_pose_errors_modulo_symmetry(profile):
    target = _b("t", 0.0, 0.148)
    # a 2x2 is quarter-turn symmetric: 91 deg is 1 deg off; 3 mm and 4 mm in plane are 5 mm
    exy, ez, eyaw, tilt = geo.pose_errors(target, (0.003, 0.152, 0.001), 91.0, 2.0, profile)
    assert (round(exy, 9), round(ez, 9), round(eyaw, 9), tilt) == (0.005, 0.001, 1.0, 2.0)
    # a 4x2 only half-turn symmetric: 90 deg is 90 deg off
    assert geo.pose_errors(_b("t", 0, 0.148, kind="brick_4x2"), (0, 0.148, 0), 90.0, 0.0, profile)[2] == \
        pytest.approx(90.0)
