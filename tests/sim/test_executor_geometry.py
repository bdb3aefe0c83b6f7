"""The executor's geometry helpers: pure functions, each against a hand derivation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wbm_gen.model.task import Brick
from wbm_gen.sim.executor import geometry as geo
from wbm_gen.sim.sensors.perception import AssumedNoise as N, Observed


def _b(name, x, y, z=0.0, kind="brick_2x2", yaw=0):
    return Brick(name, kind, "red", (x, y, z), (0, 0, yaw))


def test_held_sigma_is_the_inverse_variance_combination():
    # two equal estimates of 1 mm: 1 / sqrt(1/1 + 1/1) = 0.7071 mm
    assert geo.held_sigma(N(0.0, 0.001), 0.001, 1) == pytest.approx(0.001 / math.sqrt(2))
    # 20 looks with a 1 mm jitter are 1 / sqrt(20) mm; with the grasp's 1 mm: 1 / sqrt(20 + 1) mm = 0.2182 mm
    assert geo.held_sigma(N(0.0, 0.001), 0.001, 20) == pytest.approx(0.001 / math.sqrt(21))
    # a 1 mm bias stays however many looks: the looks' mean is 1 mm off, with the grasp's 1 mm 0.7071 mm
    assert geo.held_sigma(N(0.001, 0.0), 0.001, 20) == pytest.approx(0.001 / math.sqrt(2))
    assert geo.held_sigma(N(), 0.001, 20) == 0.0  # exact looks know the place exactly
    assert geo.held_sigma(N(0.0, 0.001), 0.0, 4) == pytest.approx(0.0005)  # no grasp estimate: the looks alone


def test_look_weight():
    assert geo.look_weight(N(), 0.001, 1) == 1.0  # exact looks: all weight on them
    assert geo.look_weight(N(0.0, 0.001), 0.0, 1) == 0.0  # no creep: the grasp's estimate holds
    assert geo.look_weight(N(0.0, 0.001), 0.001, 1) == pytest.approx(0.5)
    # 4 looks halve the jitter: weights 1 / 0.25 against 1 / 1 -> 0.8
    assert geo.look_weight(N(0.0, 0.001), 0.001, 4) == pytest.approx(0.8)
    # ... but not a bias: 1 mm bias and 1 mm jitter over 4 looks is 1.118 mm: 1 / (1 + 1.25) = 0.444
    assert geo.look_weight(N(0.001, 0.001), 0.001, 4) == pytest.approx(1 / 2.25)


@pytest.mark.parametrize("bias,jitter", [(0.001, 0.0003), (0.0005, 0.001), (0.0001, 0.002), (0.002, 0.0)])
def test_useful_looks_is_the_fewest_within_five_percent_of_the_bias(bias, jitter):
    cap = 500
    # brute force: the first k whose mean's error hypot(b, j / sqrt(k)) is within 5 % of the bias alone
    want = next((k for k in range(1, cap + 1) if math.hypot(bias, jitter / math.sqrt(k)) <= 1.05 * bias), cap)
    assert geo.useful_looks(N(bias, jitter), cap) == want
    assert geo.useful_looks(N(bias, jitter), 3) == min(3, want)


def test_useful_looks_without_bias_or_noise():
    assert geo.useful_looks(N(), 20) == 1  # exact looks (the oracle assumed): one look is as good as many
    assert geo.useful_looks(N(0.0, 0.001), 20) == 20  # jitter alone: every look helps, up to the cap
    assert geo.useful_looks(N(0.001, 0.0), 20) == 1  # a bias alone: more looks change nothing


def test_moved_limit():
    assert geo.moved_limit(N(), 0.001) == 0.001
    # the difference of two looks with 1 mm jitter has sigma sqrt(2) mm; three of those: 4.243 mm
    assert geo.moved_limit(N(0.0, 0.001), 0.001) == pytest.approx(0.0042426, abs=1e-7)
    # a still brick keeps its bias: only the jitter makes two looks differ
    assert geo.moved_limit(N(0.005, 0.001), 0.001) == pytest.approx(0.0042426, abs=1e-7)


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


def test_search_tries_move_away_from_neighbours_and_finely_between_two():
    s, f = 0.0012, 0.00015
    # no neighbour: each way along x, then y, then the four diagonals
    assert geo.search_tries([0.0, 0.0], (False, False), s, f, 8) == [
        (s, 0.0), (-s, 0.0), (0.0, s), (0.0, -s), (s, s), (-s, s), (s, -s), (-s, -s)]
    assert len(geo.search_tries([0.0, 0.0], (False, False), s, f, 3)) == 3
    # a neighbour on the low x side (push +1): along x only away from it, and so the diagonals
    assert geo.search_tries([1.0, 0.0], (False, False), s, f, 8) == [
        (s, 0.0), (0.0, s), (0.0, -s), (s, s), (s, -s)]
    # between two along x: fine steps there, coarse along y, no diagonal (no coarse move along x)
    assert geo.search_tries([0.0, 0.0], (True, False), s, f, 8) == [
        (f, 0.0), (-f, 0.0), (2 * f, 0.0), (-2 * f, 0.0), (0.0, s), (0.0, -s)]


def test_between_axes(profile):
    row = [_b(f"b{i}", 0.032 * i, 0.148) for i in range(3)]  # 2x2 bricks a body gap apart along x
    assert geo.between_axes(row[1], [row[0], row[2]], profile) == (True, False)
    assert geo.between_axes(row[1], [row[0]], profile) == (False, False)
    col = [_b(f"c{i}", 0.0, 0.032 * i) for i in range(3)]
    assert geo.between_axes(col[1], [col[0], col[2]], profile) == (False, True)
    above = _b("up", 0.032, 0.148, z=profile.layer_height)
    assert geo.between_axes(above, [row[0], row[2]], profile) == (False, False)  # another layer is not beside
