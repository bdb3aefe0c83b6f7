"""The Panda task scene and the Panda robot, driven by motion commands through the motion driver, in physics."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest

from wbm_gen.sim.world.params import load_sim_params

from wbm_gen.model import load_task
from wbm_gen.model.final_state import FinalState
from wbm_gen.model.profile import load_profile
from wbm_gen.planner.search import solve
from wbm_gen.scoring.metrics import score_task
from wbm_gen.scoring.tolerances import load_tolerances
from wbm_gen.sim.control.commands import Close, Move, Open, SetTarget, Wait
from wbm_gen.sim.control.driver import run_commands
from wbm_gen.sim.run.scripted import run_scripted
from wbm_gen.sim.robots import make_robot
from wbm_gen.sim.robots.base import PROPRIO_KEYS
from wbm_gen.sim.robots.panda import build_panda_scene


@pytest.fixture(scope="module")
def task(gt):
    return load_task(gt(1, "task_001"))


@pytest.fixture()
def scene(task):
    return build_panda_scene(task)


def test_the_scene_has_the_panda_and_no_mocap_hand(scene, task):
    m = scene.model
    assert m.nmocap == 0 and m.neq == 0  # no mocap body, no weld: nothing drags the hand
    names = {m.body(i).name for i in range(m.nbody)}
    assert "hand" not in names and "hand_target" not in names
    assert {f"panda/panda0_link{i}" for i in range(8)} <= names
    # the task's bricks are there, where the task puts them
    for b in task.initial_blocks:
        assert scene.brick_pose(b.name)[0] == pytest.approx(b.pos, abs=1e-9)
    # arm gravity compensation on every robot body (the real arm compensates in firmware)
    robot_bodies = [i for i in range(m.nbody) if m.body(i).name.startswith("panda/")]
    assert all(m.body_gravcomp[i] == 1.0 for i in robot_bodies)
    # the arm is driven by position servos only: 7 arm + 2 finger actuators, nothing else
    assert m.nu == 9
    # the fingers are the hand's spring grip (GripperControl.grip aims 2 * force / gripper.finger_kp inside)
    kp = scene.params.gripper["finger_kp"]
    for n in ("panda/finger_left", "panda/finger_right"):
        a = [i for i in range(m.nu) if m.actuator_trnid[i][0] == m.joint(n).id][0]
        assert (m.actuator_gainprm[a][0], m.actuator_biasprm[a][1]) == (kp, -kp)


def _heading(obs) -> float:
    """The closing axis's heading (deg) from robosuite's (x, y, z, w) quaternion, by hand: R[1,0], R[0,0]."""
    x, y, z, w = obs["robot0_eef_quat"]
    return math.degrees(math.atan2(2 * (x * y + z * w), 1 - 2 * (y * y + z * z)))


def test_the_robot_reports_robosuites_proprioception(scene):
    r = make_robot(scene)
    assert r.name == "panda"
    obs = r.proprioception()
    assert {k: v.shape for k, v in obs.items()} == {k: (n,) for k, n in PROPRIO_KEYS.items()}
    # at rest the commanded pose is the measured one, and the commanded joints the measured joints
    assert np.linalg.norm(obs["robot0_eef_pos_cmd"] - obs["robot0_eef_pos"]) < 1e-9
    assert np.allclose(obs["robot0_joint_pos_cmd"], obs["robot0_joint_pos"])


def test_proprioception_at_rest(scene):
    r = make_robot(scene)
    run_commands(r, scene.params, [Wait(0.5)])
    obs = r.proprioception()
    assert float(np.sum(obs["robot0_gripper_qpos"])) == pytest.approx(0.08, abs=1e-3)  # 2 x 40 mm: the 80 mm stroke
    assert r.spec()["max_opening"] == pytest.approx(0.08)
    force, torque = obs["robot0_eef_force"], obs["robot0_eef_torque"]
    # the sensor carries link 7, the hand and the fingers: their mass (MuJoCo's subtree mass) times g, +z
    m = scene.model
    weight = m.body_subtreemass[m.body("panda/panda0_link7").id] * 9.81
    assert force[2] == pytest.approx(weight, abs=0.2)
    assert np.abs(force[:2]).max() < 0.2
    assert np.all(np.isfinite(torque))
    assert np.linalg.norm(obs["robot0_eef_pos_cmd"] - obs["robot0_eef_pos"]) < 1e-3


def test_move_reaches_a_pose_and_yaw(scene):
    r = make_robot(scene)
    start = r.proprioception()["robot0_eef_pos"]
    goal = start + np.array([-0.1, -0.05, -0.1])
    driver, (left,) = run_commands(r, scene.params, [Move(goal, 90.0, speed=0.3)])
    assert left <= 1e-3
    assert _heading(r.proprioception()) == pytest.approx(90.0, abs=0.58)  # within controller.move_rot_tol
    # 0.15 m at 0.3 m/s is 0.5 s of commanded motion (+ the trapezoid's ramps); the settle is bounded by 0.4 s
    assert driver.state.time <= 0.5 + 2.0 + 0.4 + 0.05
    assert not [e for e in r.events if not e.goal_reached]


def test_a_yaw_is_taken_modulo_a_half_turn_nearest_the_current_heading(scene):
    r = make_robot(scene)
    start = _heading(r.proprioception())  # the ready pose's heading, 144.1 deg at the profile's base
    assert start == pytest.approx(144.1, abs=0.5)
    here = r.proprioception()["robot0_eef_pos"]
    # yaw 0 and 180 are the same grasp for a parallel hand: 180 is 36 deg away, 0 is 144 deg away
    _, (left,) = run_commands(r, scene.params, [Move(here, 0.0, speed=0.3, max_settle=1.0)])
    assert left <= 1e-3
    # settled within controller.move_rot_tol, 0.01 rad = 0.57 deg
    assert abs(abs(_heading(r.proprioception())) - 180.0) <= 0.58


def test_every_wait_is_whole_control_ticks(scene):
    r = make_robot(scene)
    here = r.proprioception()["robot0_eef_pos"]
    run_commands(r, scene.params, [SetTarget(here + [0.0, 0.0, 0.02])] + [Wait(0.01)] * 4 + [Wait(0.1)])
    # 20 Hz: a wait shorter than a tick is one tick (4 x 50 ms), 0.1 s is two: 6 actions, 150 physics steps
    assert r.ctl.actions == 6
    assert scene.data.time == pytest.approx(0.3)


def test_close_on_nothing_and_open(scene):
    r = make_robot(scene)
    _, (closed, _) = run_commands(r, scene.params, [Close(0.5), Open(0.05, 1.0)])
    assert closed < 0.002  # the fingers meet
    # open ramps at gripper.close_speed (0.1 m/s): 0.5 s to command 5 cm, then the servo settles
    assert float(np.sum(r.proprioception()["robot0_gripper_qpos"])) == pytest.approx(0.05, abs=1e-3)


def test_the_panda_picks_and_places_a_tier1_task(task):
    """End to end in physics: both bricks of tier1/task_001, from their pick poses (the task file, as oracle
    perception would give them) onto their targets, scored by the scorer's tolerances."""
    prof = load_profile()
    plan = solve(task, prof)
    t0 = time.perf_counter()
    scene, r, infos = run_scripted(task, plan, prof, settle=0.5)
    wall = time.perf_counter() - t0
    # the fingers stopped on each brick (31.8 mm or wider along the grasp axis), not on nothing
    assert all(info["grip_width"] > 0.03 for info in infos)
    tol = load_tolerances()
    H = prof.layer_height
    for step, info in zip(plan.steps, infos):
        pos, _ = scene.brick_pose(step.name)
        assert math.hypot(pos[0] - step.pos[0], pos[1] - step.pos[1]) <= tol.planar
        assert abs(pos[2] - step.pos[2]) < H / 2
        # what the routine's wrist and hand height said is what happened: a brick it felt home (the hand at its
        # seat height) is seated; one it left high sits on the stud tops (4.5 mm up)
        felt_home = info["hand_above_seat"] < load_sim_params().executor_params.seat_check_tol
        assert felt_home == (abs(pos[2] - step.pos[2]) <= tol.seat_z)
    # the first brick, on the plate, goes home. This open-loop routine has no second look at the held brick (the
    # executor's observe_held): the second, gripped 1.8 mm off centre, stays on the stud tops under the compliant
    # arm's 30 N press, where the old 20x-stiff position servo forced it
    pos, _ = scene.brick_pose(plan.steps[0].name)
    assert abs(pos[2] - plan.steps[0].pos[2]) <= tol.seat_z
    final = FinalState.from_bricks("tier1/task_001", [scene.brick_observed(n) for n in scene.bricks],
                                   robot_contact=bool(scene.hand_touches()))
    assert score_task(task, final, prof).accuracy >= 0.5
    assert not [e for e in r.events if not e.goal_reached]
    assert scene.warnings() == {}
    print(f"simulated {scene.time:.2f} s in {wall:.2f} s: {scene.time / wall:.1f}x real time")


def test_joint7_turns_the_heading_the_other_way(scene):
    """The sign the driver's wrist-room rule assumes: +dq7 turns the downward hand by -dq7 in heading."""
    import mujoco as mj

    r = make_robot(scene)
    m, d = scene.model, scene.data
    a = m.joint("panda/joint7").qposadr[0]
    h0 = _heading(r.proprioception())
    d.qpos[a] += 0.1
    mj.mj_forward(m, d)
    assert _heading(r.proprioception()) - h0 == pytest.approx(-math.degrees(0.1), abs=1e-4)  # the site z axis is link 7's, down
