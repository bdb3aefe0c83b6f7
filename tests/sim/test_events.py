"""The event monitor's contacts in every executor state, and the push it records on the brick a press presses.

Expected values come from outside the monitor: which brick the fingertips are put on (the scene is composed so
they must touch it), the wrist force sensor (the hand hangs from it: what it stops carrying is what the bricks
push back with), a held brick's weight (its body mass from the model), and the executor's own wrist readings.
"""

from __future__ import annotations

import pytest

from wbm_gen.model import load_task
from wbm_gen.sim import build_scene, make_robot, run_task
from wbm_gen.sim.control.commands import Close, Grip, Move, Open, Wait
from wbm_gen.sim.control.driver import run_commands
from wbm_gen.sim.run import runner
from wbm_gen.sim.run.events import EventMonitor
from wbm_gen.sim.world.scene import INITIAL, TARGET

#: Two 2x2 bricks side by side on the plate (their bodies 32 mm apart along x, the body gap between them).
SIDE_BY_SIDE = """\
blocks:
- {name: 2x2_brick_1, type: brick_2x2, color: red, pos: [0.0, 0.148, 0.0], rotation: [0, 0, 0]}
- {name: 2x2_brick_2, type: brick_2x2, color: blue, pos: [0.032, 0.148, 0.0], rotation: [0, 0, 0]}
initial_blocks:
- {name: 2x2_brick_1, type: brick_2x2, color: red, pos: [0.3, -0.12, 0.0495], rotation: [0, 0, 0]}
- {name: 2x2_brick_2, type: brick_2x2, color: blue, pos: [0.42, -0.12, 0.0495], rotation: [0, 0, 0]}
"""


@pytest.fixture
def side_by_side(tmp_path):
    path = tmp_path / "side.yaml"
    path.write_text(SIDE_BY_SIDE)
    return load_task(path)


def _wired(task, profile, spawn=TARGET):
    """The runner's wiring on the hand scene: the monitor watching every physics step of the mocap hand."""
    scene = build_scene(task, profile, spawn=spawn)
    mon = EventMonitor(scene)
    return scene, mon, make_robot(scene, runner.physics_with(scene, mon))


def _check(mon: EventMonitor, state: str, brick: str):
    """Enter ``state`` handling ``brick`` and run one check of the scene as it is now; that check's press record."""
    mon.phase(state, brick)
    for _ in range(mon.every):
        mon()
    mon.finish({})
    return mon.presses[-1] if mon.presses and mon.presses[-1].t0 == mon.scene.time else None


def _press_down(hand, scene, xy, face: float, yaw: float = 0.0) -> float:
    """Closed fingertips above ``xy``, the wrist's reading there (the tare), then pushed 2 mm into the top face at
    height ``face`` and held (the mocap stalls on the face): returns the push the wrist feels (N)."""
    run_commands(hand, scene.params, [Close(), Move((xy[0], xy[1], face + 0.03), yaw), Wait(0.2)])
    tare = float(hand.proprioception()["robot0_eef_force"][2])
    run_commands(hand, scene.params, [Move((xy[0], xy[1], face - 0.002), yaw, speed=0.02, max_settle=0.0),
                                      Wait(0.3)])
    return tare - float(hand.proprioception()["robot0_eef_force"][2])


def test_the_push_on_the_pressed_brick_is_what_the_wrist_stops_carrying(side_by_side, profile):
    a, _ = side_by_side.blocks
    scene, mon, hand = _wired(side_by_side, profile)
    mon.phase("press", a.name)
    wrist = _press_down(hand, scene, a.pos[:2], a.pos[2] + profile.layer_height)
    assert scene.hand_touches() == [a.name] and wrist > 20.0
    assert not [e for e in mon.events if e.kind == "hand_contact"]  # the brick pressed is expected
    now = _check(mon, "press", a.name)
    # the hand is still: the brick's push up is what the wrist no longer carries of the hand's weight
    assert now.checks == 1 and now.force_n == pytest.approx(wrist, abs=0.05)
    # over the whole press, the peak the monitor kept is at least that
    first = mon.presses[0]
    assert first.brick == a.name and first.checks > 10 and first.force_n >= wrist - 0.05


def test_a_press_that_touches_the_neighbour_is_an_event_on_the_neighbour_only(side_by_side, profile):
    a, b = side_by_side.blocks
    scene, mon, hand = _wired(side_by_side, profile)
    mon.phase("press", a.name)
    # fingertips on the joint between the two: a press meant for a comes down on b's edge too
    wrist = _press_down(hand, scene, ((a.pos[0] + b.pos[0]) / 2, a.pos[1]), a.pos[2] + profile.layer_height)
    assert scene.hand_touches() == sorted([a.name, b.name])
    (ev,) = [e for e in mon.events if e.kind == "hand_contact"]
    assert ev.brick == b.name and ev.state == f"press {a.name}" and ev.value > 10
    # the two bricks share the push the wrist feels: each one's share is the monitor's push on the brick pressed
    on_a = _check(mon, "press", a.name).force_n
    on_b = _check(mon, "press", b.name).force_n
    assert 0.1 * wrist < on_a < 0.9 * wrist and on_a + on_b == pytest.approx(wrist, abs=0.1)


@pytest.mark.parametrize("state", ["observe", "park", "move", "release", "repress", "straighten"])
def test_touching_a_brick_the_state_does_not_handle_is_an_event_in_every_state(side_by_side, profile, state):
    a, b = side_by_side.blocks
    scene, mon, hand = _wired(side_by_side, profile)
    mon.phase("move", "")
    _press_down(hand, scene, a.pos[:2], a.pos[2] + profile.layer_height)
    assert scene.hand_touches() == [a.name]

    def touched(brick: str):
        """(whether a check in ``state`` handling ``brick`` saw a hand_contact on a, its press record)."""
        m = EventMonitor(scene)
        pr = _check(m, state, brick)
        return bool([e for e in m.events if e.kind == "hand_contact" and e.brick == a.name]), pr

    # the state handles b (the step's brick, say): touching a is a collision, whatever the state
    assert touched(b.name)[0]
    # the state handles a: expected, unless the state handles no brick (the robot stands and looks, or parks)
    seen, pr = touched(a.name)
    assert seen is (state in ("observe", "park"))
    # a press record only in a pressing state
    assert (pr is not None) is (state in ("repress", "straighten")) and (pr is None or pr.force_n > 20.0)


def test_a_brick_held_in_the_grip_weighs_on_the_press_record_and_its_neighbours_are_no_robot_contact(
        side_by_side, profile):
    a, b = side_by_side.blocks
    scene, mon, hand = _wired(side_by_side, profile, spawn=INITIAL)
    (x, y, z) = next(ib.pos for ib in side_by_side.initial_blocks if ib.name == a.name)
    top = z + profile.layer_height
    width = 2 * profile.stud_pitch - profile.body_gap
    mon.phase("grasp", a.name)
    run_commands(hand, scene.params, [Open(), Move((x, y, top + 0.03)), Move((x, y, top - profile.gripper.grip_depth)),
                                      Grip(width), Move((x, y, top + 0.05)), Wait(0.3)])
    assert scene.hand_touches() == [a.name]
    mass = float(scene.model.body_subtreemass[scene.bricks[a.name]])
    # carried still in the air, the grip holds the brick up against its weight: a push of minus its weight
    assert _check(mon, "press", a.name).force_n == pytest.approx(-mass * 9.81, abs=0.01)
    # set down on b's top, the held brick is pushed into b: brick on brick, not the robot's contact with b
    bx, by, bz = b.pos
    mon.phase("press", a.name)
    run_commands(hand, scene.params, [Move((bx, by, bz + 2 * profile.layer_height + 0.03)),
                                      Move((bx, by, bz + 2 * profile.layer_height - profile.gripper.grip_depth
                                            + 0.001), speed=0.02, max_settle=0.0), Wait(0.2)])
    assert scene.hand_touches() == [a.name]
    assert not [e for e in mon.events if e.kind == "hand_contact"]


def test_a_run_records_every_press_and_straighten_names_the_brick_it_presses(gt, profile):
    # tier2/task_079 on the hand: seating the last 2x2 tips the cantilever under it, the executor straightens
    rec = run_task(gt(2, "task_079"), profile=profile, robot="hand")
    assert rec.score["success"] is True
    assert not [e for e in rec.events if e["kind"] == "hand_contact"]
    presses = [p for s in rec.steps for p in s.presses]
    # one record per press the executor made, in order; a set-down and its press are two
    assert len(rec.presses) == len(presses)
    last = rec.steps[-1]
    straightened = [p["brick"] for p in rec.presses if p["state"] == "straighten"]
    assert straightened and set(straightened) == set(last.straightened)
    for mine, theirs in zip(rec.presses, presses):
        assert mine["state"] == {"seat": "press", "set_down": "press"}.get(theirs["why"], theirs["why"])
        # the executor reads its wrist at the 20 Hz ticks, the monitor every 10 ms (not at the same instants: up
        # to 8 ms apart, while the push ramps by tens of newtons a second): the monitor's peak is the executor's
        # or more, but for that offset
        assert mine["force_n"] >= theirs["force_n"] - 1.0, (mine, theirs)
        assert mine["checks"] > 0 and mine["t0"] <= mine["t_peak"] <= mine["t1"]
