"""The RGB-D sensor model: datasheet depth noise, invalid edges and range, intrinsics round trip, calibration error."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wbm_gen.sim.sensors.rgbd import (CalibrationError, DepthSensor, back_project, intrinsics, min_z,
                                      overhead_sensor, project, sensor_depth, to_world)
from wbm_gen.sim.world.params import load_sim_params


@pytest.fixture(scope="module")
def d415() -> DepthSensor:
    return overhead_sensor(load_sim_params().perception_params)


def test_the_d415_is_the_datasheet_one(d415):
    assert (d415.width, d415.height, d415.vfov, d415.baseline, d415.subpixel) == (640, 480, 40.0, 0.055, 0.08)
    # Min-Z = f_px * baseline / 126 (the disparity search): 659.39 * 0.055 / 126 = 0.288 m here, and at the
    # datasheet's 1280x720 (f = 640 / tan(32.5 deg) = 1004.6 px) 0.439 m: its stated ~0.45 m
    assert d415.depth_unit == 0.001 and d415.min_range == pytest.approx(0.2878, abs=1e-4)
    assert min_z(1280, 720, 2 * math.degrees(math.atan(360 / (640 / math.tan(math.radians(32.5))))), 0.055,
                 126) == pytest.approx(0.4385, abs=1e-3)
    # 4:3 at the datasheet's 40 deg vertical, square pixels: f = 240 / tan(20 deg) = 659.4 px, ~51.8 deg across
    k = d415.intrinsics
    assert k.fx == k.fy == pytest.approx(659.39, abs=0.01)
    assert (k.cx, k.cy) == (320.0, 240.0)
    assert math.degrees(2 * math.atan(320 / k.fx)) == pytest.approx(51.8, abs=0.1)


@pytest.mark.parametrize("z", [0.9, 1.5])
def test_depth_noise_has_the_datasheet_rms_on_a_flat_image(d415, z):
    # datasheet: RMS = z^2 * subpixel / (f_px * baseline), worked by hand: f_px = 240 / tan(20 deg) = 659.39
    f_px = 240.0 / math.tan(math.radians(20.0))
    rms = z * z * 0.08 / (f_px * 0.055)  # 0.9 m: 1.787 mm; 1.5 m: 4.964 mm
    # the 1 mm quantisation adds a step^2 / 12 variance (Sheppard)
    expected = math.sqrt(rms ** 2 + 0.001 ** 2 / 12)
    flat = np.full((480, 640), z, np.float32)
    rng = np.random.default_rng(5)
    draws = np.concatenate([sensor_depth(flat, d415, rng).ravel() for _ in range(3)])
    assert np.all(draws > 0)  # a flat image has no edge: nothing is dropped
    assert np.std(draws) == pytest.approx(expected, rel=0.01)  # 920k draws: the std's own error is 0.07 %
    assert abs(np.mean(draws) - z) < 4 * rms / math.sqrt(draws.size) + 1e-6  # unbiased
    # z16 at 1 mm: every depth is a whole number of millimetres
    mm = draws.astype(np.float64) * 1000
    assert np.allclose(mm, np.round(mm), atol=1e-3)


def test_depth_is_invalid_behind_a_discontinuity_and_out_of_range(d415):
    img = np.full((480, 640), 0.9, np.float32)
    img[:, 320:] = 1.2  # a 30 cm step between columns 319 and 320
    img[:10, :10] = 0.2  # nearer than the D415's 0.29 m
    out = sensor_depth(img, d415, np.random.default_rng(0))
    assert np.all(out[20:, 320] == 0)  # the farther side of the step is lost
    assert np.all(out[20:, 319] > 0) and np.all(out[20:, 321] > 0)  # the nearer side and beyond are kept
    assert np.all(out[:9, :9] == 0)
    # the step's far column (480), the near patch (100) and its ring of 20 farther pixels, nothing else
    assert (out == 0).sum() == 480 + 100 + 20


def test_projection_and_back_projection_round_trip(d415):
    k = d415.intrinsics
    rng = np.random.default_rng(1)
    depth = rng.uniform(0.4, 2.0, (480, 640))
    depth[rng.random((480, 640)) < 0.1] = 0.0  # invalid pixels are skipped
    pts, rc = back_project(depth, k)
    assert len(pts) == int((depth > 0).sum())
    assert np.all(pts[:, 2] < 0)  # MuJoCo's camera looks along its -z
    uv, z = project(pts, k)
    assert np.allclose(uv, rc[:, ::-1] + 0.5, atol=1e-9)
    assert np.allclose(z, depth[rc[:, 0], rc[:, 1]])
    # the principal point's ray is the optical axis; the top row's centre is half the field of view up
    centre = back_project(np.full((480, 640), 1.0), k)[0].reshape(480, 640, 3)
    assert centre[240, 320, 0] == pytest.approx(0.5 / k.fx) and centre[240, 320, 1] == pytest.approx(-0.5 / k.fy)
    top = centre[0, 320]
    assert math.degrees(math.atan2(top[1], -top[2])) == pytest.approx(math.degrees(math.atan(239.5 / k.fy)))
    assert math.degrees(math.atan(240.0 / k.fy)) == pytest.approx(20.0)  # the top edge: half of MuJoCo's fovy
    assert intrinsics(640, 480, 40.0) == k


def test_the_calibration_error_has_the_set_size_and_moves_the_world_points():
    rng = np.random.default_rng(3)
    e = CalibrationError.draw(rng, 2.0, 0.2)
    assert np.linalg.norm(e.offset) == pytest.approx(0.002)
    angle = math.degrees(math.acos((np.trace(e.rotation) - 1) / 2))
    assert angle == pytest.approx(0.2, abs=1e-6)
    assert np.allclose(e.rotation @ e.rotation.T, np.eye(3))
    pos, mat = np.array([0.2, 0.0, 1.0]), np.eye(3)
    p_cam = np.array([[0.0, 0.0, -1.0]])  # 1 m in front of the camera
    true = to_world(p_cam, pos, mat)
    seen = to_world(p_cam, *e.believed(pos, mat))
    # 2 mm of offset plus 0.2 deg at 1 m (3.5 mm), at most
    assert 0 < np.linalg.norm(seen - true) <= 0.002 + math.radians(0.2) + 1e-9
    assert CalibrationError.draw(np.random.default_rng(3), 2.0, 0.2).offset.tolist() == e.offset.tolist()


def test_the_perception_section_is_typed_as_the_file_has_it():
    import dataclasses
    from importlib import resources

    import yaml

    shipped = yaml.safe_load(resources.files("wbm_gen.data").joinpath("sim.yaml").read_text())["perception"]
    got = dataclasses.asdict(load_sim_params().perception_params)
    assert set(got) == set(shipped)
    for k, v in shipped.items():
        assert got[k] == (tuple(v) if isinstance(v, list) else v), k
    assert type(got["width"]) is int and type(got["vfov"]) is float and type(got["baseline"]) is float
