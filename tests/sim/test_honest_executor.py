"""The honest executor: no simulator state but through perception and proprioception; force seating at the
certified press; knocked bricks in the step record; the runner's event monitor; the wrist sensor."""

from __future__ import annotations

import ast
import gc
import math
from pathlib import Path

import numpy as np
import pytest

from sim_helpers import Wired, observe_with
from wbm_gen.model import load_task
from wbm_gen.planner import solve
from wbm_gen.sim import build_scene, load_sim_params, make_robot, run_task
from wbm_gen.sim.control.commands import Close, Move, Wait
from wbm_gen.sim.control.driver import run_commands
from wbm_gen.sim.robots.panda import build_panda_scene
from wbm_gen.sim.run import runner
from wbm_gen.sim.run.events import EventMonitor
from wbm_gen.sim.sensors.view import HonestyError
from wbm_gen.sim.world.scene import TARGET, import_mujoco

EXECUTOR = Path(__file__).resolve().parents[2] / "wbm_gen" / "sim" / "executor"


def _add_brick_sensor(spec) -> None:
    """A position sensor on a brick: the scene then has sensor data that is not the robot's."""
    spec.add_sensor(name="brick_probe", type=import_mujoco().mjtSensor.mjSENS_FRAMEPOS, objname="brick:4x2_brick_1",
                    objtype=import_mujoco().mjtObj.mjOBJ_BODY)


def _bypasses(robot, scene):
    """The seven ways round the robot's view a robot's code could try (issue 17), each given its own view."""
    mj = import_mujoco()
    m = scene.model
    brick = scene.bricks["4x2_brick_1"]
    adr = int(m.jnt_qposadr[m.body_jntadr[brick]])
    probe = [int(m.sensor(i).adr[0]) for i in range(m.nsensor) if m.sensor(i).name == "brick_probe"]
    v = robot.view
    out = {"qpos of a brick": lambda: v.qpos[adr], "geom_xpos": lambda: v.geom_xpos,
           "xipos": lambda: v.xipos, "cfrc_ext": lambda: v.cfrc_ext,
           "mj_contactForce": lambda: mj.mj_contactForce(m, v, 0, np.zeros(6)),
           'getattr(data, "x" + "pos")': lambda: getattr(v, "x" + "pos")[brick]}
    if probe:
        out["a brick's sensordata"] = lambda: v.sensordata[probe[0]]
    return out


@pytest.mark.parametrize("robot_name", ["panda", "hand"])
def test_every_way_round_the_robots_view_raises(gt, profile, robot_name):
    task = load_task(gt(1, "task_001"))
    if robot_name == "panda":
        scene = build_panda_scene(task, profile, edit=_add_brick_sensor)
    else:
        scene = build_scene(task, profile)
    robot = make_robot(scene)
    tried = _bypasses(robot, scene)
    assert len(tried) == (7 if robot_name == "panda" else 6)
    for what, reach in tried.items():
        with pytest.raises((HonestyError, TypeError)):
            reach()
            pytest.fail(f"{what} was read")
    # the robot's own entries are there: its proprioception is built from them
    assert np.all(np.isfinite(robot.proprioception()["robot0_eef_pos"]))
    # and the robot keeps no handle on the scene or its data
    assert not [k for k, val in vars(robot).items() if val is scene or val is scene.data]


def test_the_view_checks_every_form_of_index(gt, profile):
    """The view's checks take a fast path for ints, slices and index arrays: each form still sees only the robot's
    rows, whatever the sign or type of the index, for reads and writes alike."""
    scene = build_panda_scene(load_task(gt(1, "task_001")), profile)
    robot = make_robot(scene)
    v, d = robot.view, scene.data
    own = sorted(robot.ctl.arm_qpos.tolist())  # the arm's qpos addresses
    brick = int(scene.model.jnt_qposadr[scene.model.body_jntadr[scene.bricks["4x2_brick_1"]]])
    n = d.qpos.size
    assert v.qpos[own[0]] == d.qpos[own[0]] and v.qpos[np.int64(own[1])] == d.qpos[own[1]]
    np.testing.assert_array_equal(v.qpos[np.array(own)], d.qpos[own])
    np.testing.assert_array_equal(v.qpos[own[0]:own[-1] + 1], d.qpos[own[0]:own[-1] + 1])
    for idx in (brick, np.int32(brick), brick - n, [own[0], brick], np.array([brick]), slice(brick, brick + 3),
                slice(None), slice(None, None, -1), ..., None, np.arange(n) == brick):
        with pytest.raises(HonestyError):
            v.qpos[idx]
    with pytest.raises(IndexError):  # beyond the array: numpy's own refusal, as before
        v.qpos[n]
    act = int(robot.ctl._act[0])
    v.ctrl[act] = d.ctrl[act]
    with pytest.raises(HonestyError):
        v.qpos[own[0]] = 0.0  # read-only


def test_the_executor_holds_no_robot_perception_or_simulator(gt, profile):
    w = Wired(load_task(gt(1, "task_001")), profile)
    ex = w.ex
    with pytest.raises(AttributeError):
        getattr(ex.robot, "sc" + "ene")
    with pytest.raises(AttributeError):
        vars(ex.perception)["_scene"]
    # nothing the executor can reach is a MuJoCo state: it holds plan, target, profile and the robot's state
    assert _reachable_mujoco(ex) == []


def _reachable_mujoco(root) -> list:
    """Every MjData or MjModel reachable from ``root`` through object references (a brute-force walk)."""
    import mujoco

    seen, stack, found = set(), [root], []
    while stack:
        o = stack.pop()
        if id(o) in seen or isinstance(o, (type, type(gc), str, bytes, int, float)):
            continue
        seen.add(id(o))
        if isinstance(o, (mujoco.MjData, mujoco.MjModel)):
            found.append(o)
            continue
        stack.extend(gc.get_referents(o))
    return found


def test_the_scripted_policy_reaches_no_scene(gt, profile):
    """The env's scripted policy, after an episode's first steps: the only MuJoCo state it can reach is its own
    robot-only arm model for the wrist planner's IK (no brick in it)."""
    from wbm_gen.env import AssemblyEnv
    from wbm_gen.env.policies import ScriptedPolicy

    env = AssemblyEnv(gt(1, "task_001"), obs_mode="state")
    obs, _ = env.reset(seed=0)
    policy = ScriptedPolicy(profile)
    policy.reset(env.task_spec())
    for _ in range(30):
        obs, *_ = env.step(policy.act(obs))
    found = _reachable_mujoco(policy)
    env.close()
    models = {id(o): o for o in found if hasattr(o, "nbody")}
    assert models and all(not any(o.body(i).name.startswith("brick:") for i in range(o.nbody)) for o in models.values())
    datas = [o for o in found if not hasattr(o, "nbody")]
    assert all(d.qpos.size == 9 for d in datas)  # the arm's 7 joints and 2 fingers, nothing else


def test_executor_source_names_no_simulator_state():
    for path in EXECUTOR.glob("*.py"):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        imported = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        imported |= {n.module or "" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
        assert not {m for m in imported if m.endswith("scene") or "mujoco" in m}, (path.name, imported)
        forbidden = {"scene", "data", "model", "brick_pose", "brick_observed", "xpos", "xquat", "qpos", "qvel",
                     "contact", "bricks", "hand_touches", "warnings", "perception"}
        used = {n.attr for n in ast.walk(tree) if isinstance(n, ast.Attribute)}
        used |= {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}
        assert used & forbidden == set(), path.name


def _wired(task, profile, on_phase=None):
    w = Wired(task, profile, on_phase)
    return w, w.scene, w.monitor


def test_a_brick_knocked_over_during_a_step_shows_in_its_record(gt, profile):
    mujoco = import_mujoco()
    task = load_task(gt(1, "task_001"))
    plan = solve(task, profile)
    first, second = plan.steps
    done = []

    def knock(scene, state, brick):
        # while the second brick is carried, the first is knocked over beside its target
        if brick == second.name and state == "move" and not done:
            m, d = scene.model, scene.data
            adr = m.jnt_qposadr[m.body_jntadr[scene.bricks[first.name]]]
            d.qpos[adr:adr + 7] = (first.pos[0] + 0.09, first.pos[1], 0.05, math.cos(math.pi / 4),
                                   math.sin(math.pi / 4), 0.0, 0.0)  # on its side: 90 deg about x
            mujoco.mj_forward(m, d)
            done.append(True)

    w, _, _ = _wired(task, profile, knock)
    one = w.run(w.ex.run_step(first))
    assert one.ok and one.moved == {} and one.disturbed == []
    two = w.run(w.ex.run_step(second))
    assert done
    # 9 cm away and on its side (tilt ~90 deg): moved, and out of its tolerances as observed
    assert two.moved[first.name]["mm"] > 80 and two.moved[first.name]["tilt_deg"] > 60
    assert two.disturbed == [first.name] and not two.ok


def test_a_brick_flung_off_the_table_is_an_event_and_lands_on_the_floor(gt, profile):
    scene = build_scene(load_task(gt(1, "task_001")), profile)
    monitor = EventMonitor(scene)
    m, d = scene.model, scene.data
    name = "4x2_brick_1"
    dof = m.jnt_dofadr[m.body_jntadr[scene.bricks[name]]]
    d.qvel[dof:dof + 3] = (4.0, 0.0, 1.5)  # 4.3 m/s: off the table's +x edge (1.6 m away) within 0.5 s
    for _ in range(int(2.0 / m.opt.timestep)):
        scene.step()
        monitor()
    events = {(e.kind, e.brick): e for e in monitor.finish(scene.warnings())}
    assert events[("brick_fast", name)].value > 4.0
    assert ("left_workspace", name) in events
    # the floor (0.75 m below the table top) caught it: it rests there, not kilometres down
    floor = profile.assembly_z - scene.params.plate["thickness"] - scene.params.table["floor_depth"]
    assert abs(scene.brick_pose(name)[0][2] - floor) < 0.05
    rec = {"task": "tier1/task_001", "tier": 1, "status": "ran", "steps": [], "sim_s": 1.0, "wall_s": 1.0,
           "score": {"success": False, "accuracy": 0.5, "stability_violation_rate": 0.0},
           "events": [e.to_dict() for e in events.values()], "perception": {"name": "oracle"}}
    line = next(x for x in runner.render_table([rec]).splitlines() if x.startswith("tier1/task_001"))
    assert "events: brick_fast 4x2_brick_1" in line and "left_workspace" in line


def test_every_move_across_is_above_the_structure_plus_a_held_brick_plus_the_margin(gt, profile):
    """Transit: a horizontal move (more than 5 mm across) happens only at or above the tallest placed brick's
    top, plus a brick in the hand, plus ``executor.clearance_z`` -- by the true state, read here by the test."""
    task = load_task(gt(3, "task_004"))  # four bricks, three layers
    plan = solve(task, profile)
    w, scene, monitor = _wired(task, profile)
    ex, state = w.ex, w.driver.state
    H, margin = profile.layer_height, float(load_sim_params().executor["clearance_z"])
    checked = []

    def watched(process):
        out = None
        while True:
            try:
                cmd = process.send(out)
            except StopIteration as stop:
                return stop.value
            start = state.target.copy()
            out = yield cmd
            if isinstance(cmd, Move) and np.linalg.norm(np.asarray(cmd.pos[:2]) - start[:2]) > 0.005:
                placed = [scene.brick_pose(n)[0][2] + H for n in ex.placed]
                top = max(placed, default=profile.assembly_z)
                assert min(start[2], cmd.pos[2]) >= top + H + margin - 1e-6, (start, cmd.pos, top)
                checked.append(top)

    outcomes = w.run(watched(ex.run_plan(plan)))
    assert all(o.ok for o in outcomes)
    # moves were checked over a growing structure: up to the top of the brick placed before the last
    below_last = max(st.pos[2] + H for st in plan.steps[:-1])
    assert len(checked) >= 2 * len(plan.steps) and max(checked) >= below_last - 0.001


def test_hand_contact_with_the_structure_is_an_event_unless_it_is_the_brick_pressed(gt, profile):
    task = load_task(gt(1, "task_001"))
    top = task.blocks[1]
    for state, brick, expected in (("move", "another_brick", True), ("press", "another_brick", True),
                                   ("press", top.name, False)):
        scene = build_scene(task, profile, spawn=TARGET)
        monitor = EventMonitor(scene)
        hand = make_robot(scene, runner.physics_with(scene, monitor))
        monitor.phase(state, brick)
        # closed fingertips pushed 1 mm into the top brick's top face (the pads pass between its studs)
        run_commands(hand, scene.params, [Close(), Move((top.pos[0], top.pos[1], 0.1)),
                                          Move((top.pos[0], top.pos[1], top.pos[2] + profile.layer_height - 0.001),
                                               speed=0.05)])
        kinds = {(e.kind, e.brick) for e in monitor.events}
        assert (("hand_contact", top.name) in kinds) is expected, (state, kinds)


def test_the_wrist_sensor_reads_the_hand_weight_and_a_push_from_below(gt, profile):
    task = load_task(gt(1, "task_001"))
    scene = build_scene(task, profile, spawn=TARGET)
    hand = make_robot(scene)
    run_commands(hand, scene.params, [Wait(0.3)])
    g = scene.params.gripper
    # in free air the flange carries the hand and both fingers: (0.73 + 2 * 0.015) kg * 9.81 = 7.456 N, up
    weight = (g["hand_mass"] + 2 * g["finger_mass"]) * 9.81
    assert abs(hand.proprioception()["robot0_eef_force"][2] - weight) < 0.05
    top = task.blocks[1]
    face = top.pos[2] + profile.layer_height
    driver, _ = run_commands(hand, scene.params, [Close(), Move((top.pos[0], top.pos[1], face + 0.01)),
                                                  Move((top.pos[0], top.pos[1], face - 0.003), speed=0.02,
                                                       max_settle=0.0), Wait(0.2)])
    obs = hand.proprioception()
    assert weight - obs["robot0_eef_force"][2] > 2.0  # the brick pushes back up: the reading drops
    # stalled on the face: the hand there, its goal below it
    assert abs(obs["robot0_eef_pos"][2] - face) < 0.0015 and driver.state.target[2] < obs["robot0_eef_pos"][2] - 0.001


OFF_CENTRE = """\
blocks:
- {name: 4x2_brick_1, type: brick_4x2, color: red, pos: [0.0, 0.148, 0.0], rotation: [0, 0, 0]}
- {name: 4x2_brick_2, type: brick_4x2, color: blue, pos: [0.032, 0.148, 0.0191], rotation: [0, 0, 0]}
- {name: 2x2_brick_3, type: brick_2x2, color: green, pos: [0.048, 0.148, 0.0382], rotation: [0, 0, 0]}
initial_blocks:
- {name: 4x2_brick_1, type: brick_4x2, color: red, pos: [0.3, -0.12, 0.0495], rotation: [0, 0, 0]}
- {name: 4x2_brick_2, type: brick_4x2, color: blue, pos: [0.42, -0.12, 0.0495], rotation: [0, 0, 0]}
- {name: 2x2_brick_3, type: brick_2x2, color: green, pos: [0.3, -0.22, 0.0495], rotation: [0, 0, 0]}
"""


def test_the_executed_seat_press_is_the_plans_press_location(gt, profile, tmp_path):
    # a cantilever 4x2 half on a ground 4x2, a 2x2 on its free end: the 2x2's centre lies past the
    # ground brick, so the planner certifies a press over the ground brick's edge (x 0.032), 16 mm off centre
    path = tmp_path / "tier3" / "task_900.yaml"
    path.parent.mkdir()
    path.write_text(OFF_CENTRE)
    shift = load_sim_params().executor["support_shift_max"]
    for task_path in (gt(2, "task_079"), path):
        plan = solve(load_task(task_path), profile)
        rec = run_task(task_path, plan, profile=profile)
        assert rec.status == "ran"
        for st, out in zip(plan.steps, rec.steps):
            (seat,) = [p for p in out.presses if p["why"] == "seat"]
            centre = math.dist(st.press_location[:2], st.pos[:2]) < 1e-9
            assert seat["through_grip"] is centre
            # through the grip the press is aimed where the supporters are seen, at most support_shift_max
            # off in x and in y; with closed fingers it is the plan's location exactly
            lim = shift * math.sqrt(2) if centre else 0.0
            assert math.dist(seat["at"][:2], st.press_location[:2]) <= lim + 1e-6  # records round to 1 um
            assert seat["at"][2] == pytest.approx(st.press_location[2], abs=1e-6)
            assert all(p["at"] == pytest.approx(list(st.press_location), abs=1e-6) for p in out.presses
                       if p["why"] == "repress")
    assert plan.steps[-1].press_location[0] == pytest.approx(0.032)  # the off-centre case was exercised


def test_placed_bricks_are_tracked_over_noisy_observations_and_reset_when_they_move(gt, profile):
    from wbm_gen.runtime.seeds import perception_generator
    from wbm_gen.sim.sensors.perception import NoisyPerception, perception_spec

    mujoco = import_mujoco()
    task = load_task(gt(1, "task_001"))
    scene = build_scene(task, profile)
    # a jitter without bias: the tracked mean converges to the truth
    spec = perception_spec("noisy", bias_mm=0.0, yaw_bias_deg=0.0, jitter_mm=1.0, yaw_jitter_deg=1.0)
    seen = NoisyPerception(scene, perception_generator(1), spec)
    ex = Wired(task, profile, scene=scene, perception=seen, noise=(0.0, 0.001)).ex
    name = "4x2_brick_1"
    ex.placed = {name: task.blocks[0]}
    true = scene.brick_pose(name)[0][:2]
    for _ in range(100):
        observe_with(ex, seen)
    mean, k = ex.tracked[name]
    # 100 looks at 1 mm per axis: the mean is within 5 standard errors (5 * 1 mm / 10) of the truth
    assert k == 100 and np.all(np.abs(mean - true) < 0.0005)
    m, d = scene.model, scene.data
    adr = m.jnt_qposadr[m.body_jntadr[scene.bricks[name]]]
    d.qpos[adr] += 0.02  # it is knocked 2 cm along x: far beyond 3 * sqrt(2) sigma = 4.2 mm
    mujoco.mj_forward(m, d)
    observe_with(ex, seen)
    assert ex.tracked[name][1] == 1 and abs(ex.tracked[name][0][0] - true[0] - 0.02) < 0.005
