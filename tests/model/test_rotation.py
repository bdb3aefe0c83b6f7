"""wbm_gen.model.rotation: the data's conventions, hand-derived values, round trips, closed forms equal to scipy."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from wbm_gen.model.rotation import (quat_to_rpy, rotate_xy, rpy_to_quat, tilt_heading, tilt_of_quat, yaw_cos_sin,
                                    yaw_of_quat, yaw_quat)

angles = st.floats(-360.0, 360.0, allow_nan=False)
S = math.sqrt(0.5)


def _matrix(rpy) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll), multiplied out from the three elementary rotations."""
    r, p, y = np.radians(rpy)
    rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def _same_rotation(q1, q2, tol=1e-9) -> bool:
    """q and -q are one rotation."""
    d = abs(float(np.dot(q1, q2)))
    return abs(d - 1.0) < tol


def _angle_diff(a: float, b: float) -> float:
    """|a - b| in degrees, modulo 360 (so 180 and -180 agree)."""
    d = (a - b) % 360.0
    return min(d, 360.0 - d)


# ---------------------------------------------------------------- hand-derived values


def test_rotate_xy_hand_values():
    # a quarter turn takes x to y and y to -x; a half turn flips both
    assert rotate_xy(1.0, 0.0, 90) == pytest.approx((0.0, 1.0), abs=1e-15)
    assert rotate_xy(0.0, 1.0, 90) == pytest.approx((-1.0, 0.0), abs=1e-15)
    assert rotate_xy(2.0, 3.0, 180) == pytest.approx((-2.0, -3.0), abs=1e-15)
    # 45 deg: (1, 0) -> (sqrt(1/2), sqrt(1/2))
    assert rotate_xy(1.0, 0.0, 45) == pytest.approx((S, S), abs=1e-15)
    # into the frame of a body at yaw 90, world +x is the body's -y
    assert rotate_xy(1.0, 0.0, -90) == pytest.approx((0.0, -1.0), abs=1e-15)
    assert yaw_cos_sin(60) == pytest.approx((0.5, math.sqrt(3) / 2), abs=1e-15)


def test_yaw_quat_hand_values():
    # a turn by t about z is (cos t/2, 0, 0, sin t/2)
    assert yaw_quat(0) == (1.0, 0.0, 0.0, 0.0)
    assert yaw_quat(90) == pytest.approx((S, 0, 0, S), abs=1e-15)
    assert yaw_quat(180) == pytest.approx((0, 0, 0, 1), abs=1e-15)
    assert yaw_of_quat((S, 0, 0, S)) == pytest.approx(90.0, abs=1e-12)
    assert yaw_of_quat((0, 0, 0, 1)) == pytest.approx(180.0, abs=1e-12)
    assert yaw_of_quat((S, 0, 0, -S)) == pytest.approx(-90.0, abs=1e-12)


def test_rpy_quat_hand_values():
    # roll 90 about x: (cos 45, sin 45, 0, 0); pitch 90 about y: (cos 45, 0, sin 45, 0)
    assert rpy_to_quat((90, 0, 0)) == pytest.approx((S, S, 0, 0), abs=1e-12)
    assert rpy_to_quat((0, 90, 0)) == pytest.approx((S, 0, S, 0), abs=1e-12)
    assert rpy_to_quat((0, 0, 90)) == pytest.approx((S, 0, 0, S), abs=1e-12)
    # Rz(90) Rx(90) = (S, 0, 0, S) * (S, S, 0, 0) = (1/2, 1/2, 1/2, 1/2) by the Hamilton product
    assert rpy_to_quat((90, 0, 90)) == pytest.approx((0.5, 0.5, 0.5, 0.5), abs=1e-12)
    assert quat_to_rpy((0.5, 0.5, 0.5, 0.5)) == pytest.approx((90, 0, 90), abs=1e-9)
    # any non-zero norm: a scaled quaternion is the same rotation
    assert quat_to_rpy((2.0, 0.0, 0.0, 2.0)) == pytest.approx((0, 0, 90), abs=1e-9)


def test_only_the_zero_quaternion_is_refused():
    with pytest.raises(ValueError, match="zero norm"):
        quat_to_rpy((0.0, 0.0, 0.0, 0.0))
    # any other magnitude keeps its rotation: a tiny w alone is the identity, a huge x alone a half roll
    assert quat_to_rpy((1e-320, 0.0, 0.0, 0.0)) == (0.0, 0.0, 0.0)
    assert quat_to_rpy((0.0, 1e308, 0.0, 0.0))[0] == pytest.approx(180.0)


def test_gimbal_lock_gives_a_valid_rotation_without_warning(recwarn):
    q = rpy_to_quat((30, 90, 20))
    rpy = quat_to_rpy(q)
    assert rpy[1] == pytest.approx(90.0, abs=1e-6) and rpy[2] == 0.0
    assert np.allclose(_matrix(rpy), _matrix((30, 90, 20)), atol=1e-9)
    assert [w for w in recwarn if "imbal" in str(w.message)] == []


def test_tilt_heading_hand_values():
    assert tilt_heading((0, 0, 37)) == pytest.approx((0.0, 37.0), abs=1e-12)
    # roll 10 about x leaves the x axis flat: tilt 10, heading = yaw
    assert tilt_heading((10, 0, 37)) == pytest.approx((10.0, 37.0), abs=1e-9)
    # pitch 20 tips the x axis up but keeps its heading
    assert tilt_heading((0, 20, -50)) == pytest.approx((20.0, -50.0), abs=1e-9)
    # x axis vertical (pitch 90): the heading falls back to the yaw
    assert tilt_heading((0, 90, 15)) == pytest.approx((90.0, 15.0), abs=1e-9)
    # a roll of 30 about x is (cos 15, sin 15, 0, 0): tilt 30; any yaw on top leaves it
    assert tilt_of_quat((math.cos(math.radians(15)), math.sin(math.radians(15)), 0, 0)) == pytest.approx(30.0)
    assert tilt_of_quat(yaw_quat(123)) == 0.0
    assert tilt_of_quat((0, 1, 0, 0)) == pytest.approx(180.0)  # upside down


# ---------------------------------------------------------------- round trips and scipy


@settings(max_examples=200, deadline=None)
@given(angles, st.floats(-89.0, 89.0), angles)
def test_rpy_quat_round_trip(r, p, y):
    q = rpy_to_quat((r, p, y))
    assert math.isclose(sum(c * c for c in q), 1.0, abs_tol=1e-12)
    back = quat_to_rpy(q)
    assert np.allclose(_matrix(back), _matrix((r, p, y)), atol=1e-9)
    assert -180.0 <= back[0] <= 180.0 and -90.0 <= back[1] <= 90.0 and -180.0 <= back[2] <= 180.0
    # the conversion matches the hand-multiplied matrix, not only itself
    x, yy, z, w = Rotation.from_matrix(_matrix((r, p, y))).as_quat()
    assert _same_rotation(q, (w, x, yy, z))


@settings(max_examples=200, deadline=None)
@given(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1))
def test_quat_rpy_round_trip(w, x, y, z):
    n = math.sqrt(w * w + x * x + y * y + z * z)
    assume(n > 1e-3)
    q = (w / n, x / n, y / n, z / n)
    assert _same_rotation(rpy_to_quat(quat_to_rpy(q)), q, tol=1e-9)


@settings(max_examples=200, deadline=None)
@given(angles, st.floats(-1, 1), st.floats(-1, 1))
def test_rotate_xy_equals_scipy(yaw, x, y):
    ref = Rotation.from_euler("z", yaw, degrees=True).apply([x, y, 0.0])
    assert rotate_xy(x, y, yaw) == pytest.approx((ref[0], ref[1]), abs=1e-12)
    # the inverse turn is exact: the frame change negates the sine bit for bit
    c, s = yaw_cos_sin(yaw)
    assert yaw_cos_sin(-yaw) == (c, -s)
    assert rotate_xy(x, y, -yaw) == (c * x + s * y, -s * x + c * y)


@settings(max_examples=200, deadline=None)
@given(angles)
def test_yaw_quat_equals_scipy(yaw):
    x, y, z, w = Rotation.from_euler("z", yaw, degrees=True).as_quat()
    assert _same_rotation(yaw_quat(yaw), (w, x, y, z), tol=1e-12)
    assert _same_rotation(yaw_quat(yaw), rpy_to_quat((0, 0, yaw)), tol=1e-12)


@settings(max_examples=200, deadline=None)
@given(angles, st.floats(-89.0, 89.0), angles)
def test_yaw_of_quat_is_the_heading_of_the_x_axis(r, p, y):
    q = rpy_to_quat((r, p, y))
    m = _matrix((r, p, y))
    assert _angle_diff(yaw_of_quat(q), math.degrees(math.atan2(m[1, 0], m[0, 0]))) < 1e-7
    assert _angle_diff(yaw_of_quat(q), quat_to_rpy(q)[2]) < 1e-7


@settings(max_examples=200, deadline=None)
@given(angles, st.floats(-89.0, 89.0), angles)
def test_tilt_heading_equals_scipy(r, p, y):
    m = Rotation.from_euler("xyz", [r, p, y], degrees=True).as_matrix()
    tilt, heading = tilt_heading((r, p, y))
    up = m[:, 2]
    ref = math.degrees(math.atan2(math.hypot(up[0], up[1]), up[2]))  # well conditioned at every tilt
    # acos / asin of a value within 1e-16 of 1 are off by up to sqrt(2e-16) rad = 1e-6 deg: that is their floor
    assert tilt == pytest.approx(ref, abs=1e-5)
    assert tilt_of_quat(rpy_to_quat((r, p, y))) == pytest.approx(ref, abs=1e-5)
    assert _angle_diff(heading, math.degrees(math.atan2(m[1, 0], m[0, 0]))) < 1e-7


def test_rotation_angle_is_the_angle_between_two_frames():
    import numpy as np

    from wbm_gen.model.rotation import rotation_angle

    c, s = math.cos(0.3), math.sin(0.3)
    rz = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    assert rotation_angle(rz, np.eye(3)) == pytest.approx(0.3)   # a 0.3 rad turn about z
    assert rotation_angle(rz @ rz, rz) == pytest.approx(0.3)     # the same turn, from elsewhere
    assert rotation_angle(np.diag([1, -1, -1]), np.eye(3)) == pytest.approx(math.pi)  # a half roll
