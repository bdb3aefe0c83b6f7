"""The honest executor: no simulator state but through perception and proprioception; force seating at the
certified press; knocked bricks in the step record; the runner's event monitor; the wrist sensor."""

from __future__ import annotations

import ast
import math
from pathlib import Path

import numpy as np
import pytest

from wbm_gen.model import load_task
from wbm_gen.planner import solve
from wbm_gen.sim import Executor, GripperControl, Perception, build_scene, load_sim_params, run_task
from wbm_gen.sim.run import runner
from wbm_gen.sim.run.events import EventMonitor
from wbm_gen.sim.world.scene import TARGET, import_mujoco

EXECUTOR = Path(__file__).resolve().parents[2] / "wbm_gen" / "sim" / "executor.py"


class _Rows:
    """Rows of a MjData array, readable only at the ``allowed`` indices."""

    def __init__(self, array, allowed, what):
        self._a, self._allowed, self._what = array, set(allowed), what

    def __getitem__(self, idx):
        if isinstance(idx, (int, np.integer)) and int(idx) in self._allowed:
            return self._a[idx]
        raise AssertionError(f"the robot read {self._what}[{idx!r}]")


class _Guarded:
    """A view of a MuJoCo object that lets through only ``allowed`` attributes (and guarded ``rows``)."""

    def __init__(self, obj, allowed, rows=None, what="data"):
        self.__dict__.update(_o=obj, _allowed=set(allowed), _rows=rows or {}, _what=what)

    def __getattr__(self, name):
        if name in self._rows:
            return _Rows(getattr(self._o, name), self._rows[name], f"{self._what}.{name}")
        if name in self._allowed:
            return getattr(self._o, name)
        raise AssertionError(f"the robot read {self._what}.{name}")


class GuardedScene:
    """What the robot may reach of a scene: actuators, the wrist sensor, the hand body's pose, the finger
    joints, and stepping. Any brick pose (``brick_pose``, ``xpos`` of a brick, its ``qpos``) raises."""

    def __init__(self, scene):
        m = scene.model
        hand = m.body("hand").id
        fingers = [int(m.joint(n).qposadr[0]) for n in ("finger_left", "finger_right")]
        data = _Guarded(scene.data, {"mocap_pos", "mocap_quat", "ctrl", "sensordata", "time"},
                        {"xpos": [hand], "xquat": [hand], "qpos": fingers})
        model = _Guarded(m, {"body_mocapid", "body", "joint", "actuator", "actuator_ctrlrange", "sensor",
                             "sensor_adr", "opt"}, what="model")
        self.__dict__.update(_scene=scene, data=data, model=model, params=scene.params, profile=scene.profile)

    def step(self, n: int = 1) -> None:
        self._scene.step(n)

    def __getattr__(self, name):
        raise AssertionError(f"the robot read scene.{name}")


def test_the_guard_bites(gt, profile):
    scene = build_scene(load_task(gt(1, "task_001")), profile)
    g = GuardedScene(scene)
    brick = scene.bricks["4x2_brick_1"]
    for reach in (lambda: g.brick_pose("4x2_brick_1"), lambda: g.data.xpos[brick], lambda: g.data.qpos[0],
                  lambda: g.data.contact, lambda: g.model.body_pos, lambda: g.bricks):
        with pytest.raises(AssertionError, match="the robot read"):
            reach()
    assert np.array_equal(g.data.xpos[scene.model.body("hand").id], scene.data.xpos[scene.model.body("hand").id])


def test_the_executor_reaches_no_brick_pose_but_through_perception(gt, profile, monkeypatch):
    # the runner's wiring, with the robot given a scene whose brick states raise: only the perception
    # module and the event monitor (both handed the real scene by the runner) read them
    monkeypatch.setattr(runner, "make_robot", lambda scene, on_step=None: GripperControl(GuardedScene(scene), on_step))
    rec = run_task(gt(2, "task_004"), profile=profile, robot="hand")
    assert rec.status == "ran" and rec.score["success"] is True, (rec.error, rec.score)
    assert all(s.status == "placed" for s in rec.steps)


def test_the_panda_control_reads_no_brick_state():
    """The Panda's side of the executor (PandaControl and the controller under it) steps the real MjData, so
    it cannot be handed a guarded scene: its source is checked instead. It reads the arm's and fingers'
    joints, the fingertip site and the wrist sensor, and no brick body, contact or velocity of the scene."""
    from wbm_gen.sim.control import arm as controller
    from wbm_gen.sim.robots import panda

    forbidden = {"bricks", "brick_pose", "brick_observed", "xpos", "xquat", "xmat", "qvel", "contact", "cvel",
                 "hand_touches", "warnings", "perception"}
    for module, cls in ((panda, "PandaControl"), (controller, "ArmController")):
        tree = ast.parse(Path(module.__file__).read_text(encoding="utf-8"))
        (node,) = [n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == cls]
        used = {n.attr for n in ast.walk(node) if isinstance(n, ast.Attribute)}
        assert used & forbidden == set(), (cls, used & forbidden)


def test_executor_source_names_no_simulator_state():
    tree = ast.parse(EXECUTOR.read_text(encoding="utf-8"))
    imported = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    imported |= {n.module or "" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    assert not {m for m in imported if m.endswith("scene") or "mujoco" in m}, imported
    forbidden = {"scene", "data", "model", "brick_pose", "brick_observed", "xpos", "xquat", "qpos", "qvel",
                 "contact", "bricks", "hand_touches", "warnings"}
    used = {n.attr for n in ast.walk(tree) if isinstance(n, ast.Attribute)}
    used |= {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}
    assert used & forbidden == set()


def _wired(task, profile, on_phase=None):
    scene = build_scene(task, profile)
    monitor = EventMonitor(scene)

    def phase(state, brick):
        monitor.phase(state, brick)
        if on_phase is not None:
            on_phase(scene, state, brick)

    ex = Executor(GripperControl(scene, monitor), Perception(scene), task, profile, load_sim_params(), phase)
    return ex, scene, monitor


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

    ex, _, _ = _wired(task, profile, knock)
    one = ex.run_step(first)
    assert one.ok and one.moved == {} and one.disturbed == []
    two = ex.run_step(second)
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
    ex, scene, monitor = _wired(task, profile)
    H, margin = profile.layer_height, float(ex.e["clearance_z"])
    robot, checked = ex.robot, []
    move = robot.move_to

    def watched(pos, yaw=None, speed=0.25, **kw):
        start = robot.target.copy()
        out = move(pos, yaw, speed, **kw)
        if np.linalg.norm(np.asarray(pos[:2]) - start[:2]) > 0.005:
            placed = [scene.brick_pose(n)[0][2] + H for n in ex.placed]
            top = max(placed, default=profile.assembly_z)
            assert min(start[2], pos[2]) >= top + H + margin - 1e-6, (start, pos, top)
            checked.append(top)
        return out

    robot.move_to = watched
    outcomes = ex.run_plan(plan)
    assert all(o.ok for o in outcomes)
    # moves were checked over a growing structure: up to the top of the brick placed before the last
    below_last = max(st.pos[2] + H for st in plan.steps[:-1])
    assert len(checked) >= 2 * len(plan.steps) and max(checked) >= below_last - 0.001


def test_hand_contact_with_the_structure_is_an_event_outside_a_press_only(gt, profile):
    task = load_task(gt(1, "task_001"))
    top = task.blocks[1]
    for state, expected in (("move", True), ("press", False)):
        scene = build_scene(task, profile, spawn=TARGET)
        monitor = EventMonitor(scene)
        hand = GripperControl(scene, monitor)
        monitor.phase(state, "another_brick")
        hand.close()
        hand.move_to((top.pos[0], top.pos[1], 0.1))
        # closed fingertips pushed 1 mm into the top brick's top face (the pads pass between its studs)
        hand.move_to((top.pos[0], top.pos[1], top.pos[2] + profile.layer_height - 0.001), speed=0.05)
        kinds = {(e.kind, e.brick) for e in monitor.events}
        assert (("hand_contact", top.name) in kinds) is expected, (state, kinds)


def test_the_wrist_sensor_reads_the_hand_weight_and_a_push_from_below(gt, profile):
    task = load_task(gt(1, "task_001"))
    scene = build_scene(task, profile, spawn=TARGET)
    hand = GripperControl(scene)
    hand.wait(0.3)
    g = scene.params.gripper
    # in free air the flange carries the hand and both fingers: (0.73 + 2 * 0.015) kg * 9.81 = 7.456 N, up
    weight = (g["hand_mass"] + 2 * g["finger_mass"]) * 9.81
    assert abs(hand.wrench()[0][2] - weight) < 0.05
    top = task.blocks[1]
    hand.close()
    face = top.pos[2] + profile.layer_height
    hand.move_to((top.pos[0], top.pos[1], face + 0.01))
    hand.move_to((top.pos[0], top.pos[1], face - 0.003), speed=0.02, max_settle=0.0)
    hand.wait(0.2)
    assert weight - hand.wrench()[0][2] > 2.0  # the brick pushes back up: the reading drops
    assert abs(hand.hand_pos[2] - face) < 0.0015 and hand.target[2] < hand.hand_pos[2] - 0.001  # stalled on the face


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
    from wbm_gen.sim.sensors.perception import NoisyPerception, perception_rng

    mujoco = import_mujoco()
    task = load_task(gt(1, "task_001"))
    scene = build_scene(task, profile)
    ex = Executor(GripperControl(scene), NoisyPerception(scene, perception_rng(1, "track"), 1.0, 1.0), task,
                  profile, load_sim_params())
    name = "4x2_brick_1"
    ex.placed = {name: task.blocks[0]}
    true = scene.brick_pose(name)[0][:2]
    for _ in range(100):
        ex.observe()
    mean, k = ex.tracked[name]
    # 100 looks at 1 mm per axis: the mean is within 5 standard errors (5 * 1 mm / 10) of the truth
    assert k == 100 and np.all(np.abs(mean - true) < 0.0005)
    m, d = scene.model, scene.data
    adr = m.jnt_qposadr[m.body_jntadr[scene.bricks[name]]]
    d.qpos[adr] += 0.02  # it is knocked 2 cm along x: far beyond 3 * sqrt(2) sigma = 4.2 mm
    mujoco.mj_forward(m, d)
    ex.observe()
    assert ex.tracked[name][1] == 1 and abs(ex.tracked[name][0][0] - true[0] - 0.02) < 0.005
