"""The Franka Panda composed from the gymnasium-robotics assets: joints, datasheet limits, fingertip site, base pose."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from wbm_gen.model import load_task
from wbm_gen.model.errors import ProfileError
from wbm_gen.model.profile import RobotMount, load_profile, profile_from_mapping
from wbm_gen.sim.robots.kinematics import PREFIX, ZERO_OFFSET, build_robot, forward, hand_down_quat

#: Franka Emika Panda datasheet joint limits (rad), Franka Control Interface documentation,
#: "Robot and interface specifications", q_min / q_max, typed from the table (not from robot.py):
#: e.g. joint 4 -3.0718 .. -0.0698, joint 6 -0.0175 .. 3.7525.
DATASHEET = [(-2.8973, 2.8973), (-1.7628, 1.7628), (-2.8973, 2.8973), (-3.0718, -0.0698),
             (-2.8973, 2.8973), (-0.0175, 3.7525), (-2.8973, 2.8973)]
#: The same documentation's Denavit-Hartenberg parameters (Craig's convention): a, d, alpha per joint,
#: then the flange (d = 0.107).
DH = [(0.0, 0.333, 0.0), (0.0, 0.0, -math.pi / 2), (0.0, 0.316, math.pi / 2), (0.0825, 0.0, math.pi / 2),
      (-0.0825, 0.384, -math.pi / 2), (0.0, 0.0, math.pi / 2), (0.088, 0.0, math.pi / 2)]
FLANGE_D = 0.107


@pytest.fixture(scope="module")
def robot():
    return build_robot()


def _dh_flange(q) -> np.ndarray:
    """Flange frame (4x4) in the base frame from the datasheet's DH table."""
    T = np.eye(4)
    for (a, d, alpha), th in zip(DH + [(0.0, FLANGE_D, 0.0)], list(q) + [0.0]):
        ca, sa, ct, st = math.cos(alpha), math.sin(alpha), math.cos(th), math.sin(th)
        T = T @ np.array([[ct, -st, 0, a], [st * ca, ct * ca, -sa, -d * sa], [st * sa, ct * sa, ca, d * ca],
                          [0, 0, 0, 1]])
    return T


def _base(robot) -> np.ndarray:
    b = robot.base
    c, s = math.cos(math.radians(b.base_yaw)), math.sin(math.radians(b.base_yaw))
    T = np.eye(4)
    T[:3, :3] = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    T[:3, 3] = b.base_pos
    return T


def test_seven_arm_and_two_finger_joints(robot):
    m = robot.model
    names = [m.joint(i).name for i in range(m.njnt)]
    assert names == [f"{PREFIX}joint{i}" for i in range(1, 8)] + [f"{PREFIX}finger_left", f"{PREFIX}finger_right"]
    assert (m.nq, m.nv, m.nu) == (9, 9, 9)
    assert robot.arm_joints == tuple(names[:7]) and robot.finger_joints == tuple(names[7:])
    # every actuator is a position servo whose command range is its joint's range
    for i in range(m.nu):
        j = m.actuator_trnid[i][0]
        assert tuple(m.actuator_ctrlrange[i]) == pytest.approx(tuple(m.jnt_range[j]))


def test_limits_are_the_datasheets(robot):
    datasheet_zeros = robot.limits + np.array(ZERO_OFFSET)[:, None]
    assert datasheet_zeros == pytest.approx(np.array(DATASHEET), abs=1e-9)
    for n in robot.finger_joints:  # 80 mm stroke: 40 mm per finger
        assert tuple(robot.model.joint(n).range) == pytest.approx((0.0, 0.04))


@settings(max_examples=40, deadline=None)
@given(u=st.lists(st.floats(0.0, 1.0), min_size=7, max_size=7))
def test_joint_zeros_match_the_datasheet_chain(robot, u):
    """The model at q is the datasheet's DH chain at q + ZERO_OFFSET (flange position and approach axis)."""
    import mujoco as mj

    q = robot.limits[:, 0] + (robot.limits[:, 1] - robot.limits[:, 0]) * np.array(u)
    data = mj.MjData(robot.model)
    link7 = robot.model.body(PREFIX + "panda0_link7").id
    data.qpos[robot.arm_qpos] = q
    mj.mj_forward(robot.model, data)
    T = _base(robot) @ _dh_flange(q + np.array(ZERO_OFFSET))
    R7 = data.xmat[link7].reshape(3, 3)
    flange = data.xpos[link7] + FLANGE_D * R7[:, 2]
    # chain.xml rounds a quarter turn to 1.57 rad (0.8 mrad off) on two links: well under 1 mm here
    assert flange == pytest.approx(T[:3, 3], abs=5e-4)
    # the whole frame agrees, so joint 7's offset (a turn about the flange axis) is checked too
    angle = math.acos(min(1.0, (float(np.trace(T[:3, :3].T @ R7)) - 1) / 2))
    assert angle < 2e-3


def test_home_points_the_hand_down(robot):
    pos, R = forward(robot, robot.home)
    assert float(R[:, 2] @ np.array([0.0, 0.0, -1.0])) > math.cos(0.01)
    assert robot.joint_margin(robot.home) > 0.05


def test_fingertip_site_is_between_the_fingertips(robot):
    """The site sits at the lowest point of the finger collision geoms, midway between the fingers, x along closing."""
    mj = pytest.importorskip("mujoco")
    m = robot.model
    data = mj.MjData(m)
    data.qpos[:] = robot.home
    mj.mj_forward(m, data)
    pos, R = robot.ee_pose(data)
    fingers = [m.body(PREFIX + n).id for n in ("panda0_leftfinger", "panda0_rightfinger")]
    lowest = math.inf
    for g in range(m.ngeom):
        if m.geom_bodyid[g] not in fingers or m.geom_contype[g] == 0 and m.geom_conaffinity[g] == 0:
            continue
        Rg, c, size = data.geom_xmat[g].reshape(3, 3), data.geom_xpos[g], m.geom_size[g]
        if m.geom_type[g] == mj.mjtGeom.mjGEOM_CAPSULE:
            low = c[2] - abs(Rg[2, 2]) * size[1] - size[0]
        else:  # box
            low = c[2] - float(np.abs(Rg[2, :]) @ size)
        lowest = min(lowest, low)
    assert pos[2] == pytest.approx(lowest, abs=5e-4)
    left, right = data.xpos[fingers[0]].copy(), data.xpos[fingers[1]].copy()
    # the finger bodies' origins lie 9.5 cm up the hand, which home tilts by 0.8 mrad (1.57 for a quarter turn)
    assert pos[:2] == pytest.approx((left[:2] + right[:2]) / 2, abs=2e-4)
    # opening the left finger moves it along the site's x axis
    data.qpos[m.joint(robot.finger_joints[0]).qposadr[0]] -= 0.01
    mj.mj_forward(m, data)
    moved = data.xpos[fingers[0]] - left
    assert abs(float(moved @ R[:, 0])) == pytest.approx(0.01, abs=1e-6)


def test_hand_down_quat_is_the_site_convention():
    # yaw 90: fingers close along world y, approach straight down -> columns x=(0,1,0), z=(0,0,-1), y = z cross x
    w, x, y, z = hand_down_quat(90.0)
    R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                  [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                  [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    assert R[:, 0] == pytest.approx([0, 1, 0], abs=1e-12) and R[:, 2] == pytest.approx([0, 0, -1], abs=1e-12)


def test_base_pose_comes_from_the_profile():
    base = RobotMount("franka-panda", (0.1, -0.2, 0.0), 90.0)
    r = build_robot(base=base)
    data = pytest.importorskip("mujoco").MjData(r.model)
    pytest.importorskip("mujoco").mj_forward(r.model, data)
    link0 = r.model.body(PREFIX + "panda0_link0").id
    assert data.xpos[link0] == pytest.approx([0.1, -0.2, 0.0])
    assert data.xmat[link0].reshape(3, 3)[:, 0] == pytest.approx([0, 1, 0], abs=1e-12)  # x axis turned to +y
    assert r.model.geom("floor").pos[2] == load_profile().assembly_z


def test_shipped_profile_has_a_robot_section():
    robot = load_profile().robot
    assert robot is not None and robot.name == "franka-panda" and len(robot.base_pos) == 3


@pytest.mark.parametrize("section, where", [
    ({"name": "franka-panda", "base_pos": [0.1, "a", 0.0], "base_yaw": 0}, "$.robot.base_pos"),
    ({"name": "franka-panda", "base_pos": [0.1, 0.0], "base_yaw": 0}, "$.robot.base_pos"),
    ({"name": "franka-panda", "base_pos": [0.1, 0.0, 0.0], "base_yaw": float("nan")}, "$.robot.base_yaw"),
    ([0.1, 0.0, 0.0], "$.robot"),
])
def test_malformed_robot_section_is_a_located_profile_error(section, where):
    import yaml
    from importlib import resources

    data = yaml.safe_load(resources.files("wbm_gen.data").joinpath("workspace.yaml").read_text())
    data["robot"] = section
    with pytest.raises(ProfileError) as exc:
        profile_from_mapping(data, "my.yaml")
    assert exc.value.path == where and exc.value.file == "my.yaml"


def test_shipped_base_clears_the_plates_and_fits_the_cell(dataset, profile):
    """Link 0 (collision mesh within 0.1 m of its axis) stands off every plate; base + released bricks fit 1 x 1 m."""
    from wbm_gen.model.geometry import footprint

    x, y, _ = profile.robot.base_pos
    r = 0.1
    for q in (profile.assembly_plate, *profile.pick_plates):
        assert math.hypot(max(q.xmin - x, 0.0, x - q.xmax), max(q.ymin - y, 0.0, y - q.ymax)) >= r
    boxes = [footprint(b, profile) for p in sorted(dataset.glob("ground_truth/tier*/*.yaml"))
             for t in [load_task(p)] for b in list(t.blocks) + list(t.initial_blocks)]
    w = max(max(b.xmax for b in boxes), x + r) - min(min(b.xmin for b in boxes), x - r)
    h = max(max(b.ymax for b in boxes), y + r) - min(min(b.ymin for b in boxes), y - r)
    assert w <= 1.0 and h <= 1.0  # the paper's cell: 1 x 1 m on the floor
