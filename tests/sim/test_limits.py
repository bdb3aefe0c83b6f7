"""The limits report: finite-difference rates against a hand derivation, and a limit crossed is an event."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from wbm_gen.sim.control.cartesian import rates
from wbm_gen.sim.robots import make_robot, make_scene
from wbm_gen.sim.robots.kinematics import hand_down_quat
from wbm_gen.sim.run.limits import CARTESIAN_QUANTITIES, JOINT_QUANTITIES, LimitsMonitor
from wbm_gen.sim.run.runner import physics_with, run_task
from wbm_gen.sim.world.params import load_sim_params

DT = 0.002


def _rotz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def test_rates_of_a_cubic_are_its_derivatives():
    # x(t) = c t^3 and a turn theta(t) = k t^3 about z: v = 3 c t^2, a = 6 c t, jerk = 6 c (the third difference of a
    # cubic is exact; the first and second lag by half and one step: central values at t - dt/2 and t - dt)
    c, k, n = 2.0, 5.0, 12
    t = np.arange(n) * DT + 0.1
    p = np.zeros((n, 3))
    p[:, 0] = c * t ** 3
    R = np.array([_rotz(k * x ** 3) for x in t])
    out = rates(p, R, DT)
    last = t[-1]
    assert out[-1, 0] == pytest.approx(3 * c * (last - DT / 2) ** 2, rel=1e-4)
    assert out[-1, 1] == pytest.approx(6 * c * (last - DT), rel=1e-4)
    assert out[-1, 2] == pytest.approx(6 * c, rel=1e-4)
    assert out[-1, 3] == pytest.approx(3 * k * (last - DT / 2) ** 2, rel=1e-4)
    assert out[-1, 5] == pytest.approx(6 * k, rel=1e-3)
    # the first rows lack the earlier samples their rates need
    assert out[0].tolist() == [0.0] * 6
    assert out[1, 1] == 0.0 and out[2, 2] == 0.0
    # with history: only the rows after it are returned, the same values
    assert rates(p, R, DT, skip=4) == pytest.approx(out[4:])


@pytest.fixture(scope="module")
def tier1(dataset):
    from wbm_gen.model.task import load_task

    return load_task(dataset / "ground_truth" / "tier1" / "task_001.yaml")


def test_a_limit_below_what_the_arm_does_is_a_limit_exceeded_event(tier1):
    from wbm_gen.model.profile import load_profile

    prm = load_sim_params()
    scene = make_scene(tier1, load_profile(), prm, "panda")
    watch: list = []
    arm = make_robot(scene, physics_with(scene, lambda: [w() for w in watch]))
    strict = dataclasses.replace(prm.arm_params, max_joint_velocity=(0.05,) * 7)
    honest, tight = LimitsMonitor(scene, arm.ctl), LimitsMonitor(scene, arm.ctl, strict)
    watch += [honest, tight]
    p, _ = arm.ctl.measured_pose()
    arm.ctl.move_to(p + np.array([0.1, 0.05, 0.05]), hand_down_quat(30.0), speed=0.3)
    full, low = honest.report(), tight.report()
    assert full["exceeded"] == 0 and full["worst"]["ratio"] <= 1.0
    peak = max(v["velocity"]["peak"] for v in full["joints"].values())
    assert peak > 0.05  # the move is faster than the strict limit
    kinds = {e.kind for e in tight.events}
    assert kinds == {"limit_exceeded"}
    assert any(e.brick.startswith("velocity") for e in tight.events)
    assert low["worst"]["ratio"] == pytest.approx(peak / 0.05, rel=0.02)


def test_a_run_record_carries_the_limits_report(dataset, tmp_path):
    rec = run_task(dataset / "ground_truth" / "tier1" / "task_001.yaml", out_dir=tmp_path)
    assert rec.score["success"]
    d = json.loads((tmp_path / "tier1" / "task_001.run.json").read_text())
    lim = d["limits"]
    assert set(lim["joints"]) == {f"joint{i}" for i in range(1, 8)}
    for q in lim["joints"].values():
        assert set(q) == set(JOINT_QUANTITIES)
    assert set(lim["cartesian"]) == set(CARTESIAN_QUANTITIES)
    assert lim["worst"]["ratio"] <= 1.0 and lim["exceeded"] == 0
    assert 0.0 < lim["grasp_force"]["peak"] <= 70.0
    assert not [e for e in d["events"] if e["kind"] == "limit_exceeded"]
