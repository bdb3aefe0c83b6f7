"""A scripted pick and place of one brick from its known pose, for tests and benchmarks (not the executor).

It sees nothing: the pick pose is the task file's (as an oracle would give it), and it neither retries nor
checks what it did. It is what the controller's and the scene's tests measure a robot with.
"""

from __future__ import annotations

from typing import Any

from ...model.profile import WorkspaceProfile, load_profile
from ...model.task import Task
from ..control.commands import Grip, Move, Open, SetTarget, Wait
from ..control.driver import MotionDriver, RobotState, drive
from ..world.params import SimParams, load_sim_params
from ..executor.process import Process


def pick_and_place(robot: RobotState, initial: Any, step: Any, profile: WorkspaceProfile, params: SimParams,
                   clear_z: float = 0.15, press_depth: float = 0.012, grip_force: float | None = None) -> Process:
    """Pick ``initial`` across the plan step's grasp axis, lift it to ``clear_z``, carry it above its target, lower it
    until the wrist feels the studs at the seat height (``executor.seat_force``) or the hand is ``press_depth`` below
    it, release and rise.

    Returns (from the generator):
        ``grip_width`` (m), ``press_force`` (peak N) and ``hand_above_seat`` (m) at the end of the press.
    """
    H, gd = profile.layer_height, profile.gripper.grip_depth
    e = params.executor_params
    vs = e.vertical_speed
    local_x = (step.grasp.axis == "x") == (round(step.rotation[2] / 90.0) % 2 == 0)
    place_yaw = 0.0 if step.grasp.axis == "x" else 90.0
    pick_yaw = initial.rotation[2] + (0.0 if local_x else 90.0)
    # a parallel hand is half-turn symmetric: pick at the equivalent yaw that turns least on the way
    pick_yaw = place_yaw - (((place_yaw - pick_yaw + 90.0) % 180.0) - 90.0)
    width = profile.brick_types[step.type].studs[0 if local_x else 1] * profile.stud_pitch - profile.body_gap
    x, y, z = initial.pos
    top = z + H
    yield Move((*robot.target[:2], max(float(robot.target[2]), clear_z)), None, 2 * vs)
    yield Move((x, y, clear_z), pick_yaw, e.speed)
    yield Move((x, y, top + e.pregrasp_z), pick_yaw, vs)
    yield Open(float(step.grasp.opening), e.grip_time)
    # settled to 0.3 mm, not the default 1 mm: the compliant arm may still be moving when the fingers close, and a
    # brick gripped 1 mm off its centre lands beyond what the stud chamfers correct
    yield Move((x, y, top - gd), pick_yaw, vs, settle_tol=0.0003, max_settle=1.0)
    grip_width = yield Grip(width, grip_force, e.grip_time + 0.2)
    yield Move((x, y, clear_z), None, vs)
    tx, ty, tz = step.pos
    seat = tz + H - gd
    yield Move((tx, ty, clear_z), place_yaw, e.speed)
    yield Move((tx, ty, seat + 0.01), place_yaw, vs, settle_tol=0.0003, max_settle=1.0)
    tare = float(robot.force[2])
    zc, peak = seat + 0.01, 0.0
    while zc > seat - press_depth:
        zc -= vs / 4 * robot.dt
        yield SetTarget((tx, ty, zc))
        yield Wait(robot.dt)
        f = tare - float(robot.force[2])
        peak = max(peak, f)
        if f >= e.seat_force and robot.hand_pos[2] - seat < e.seat_check_tol:
            break
        if f >= e.press_force_max:
            break  # as the executor's press: pushed harder, a brick slips up the grip instead of going home
    yield Wait(e.press_time)
    above = float(robot.hand_pos[2] - seat)
    yield Open(float(step.grasp.opening), e.grip_time)
    yield Move((tx, ty, clear_z), None, vs)
    return {"grip_width": grip_width, "press_force": peak, "hand_above_seat": above}


def run_scripted(task: Task, plan: Any, profile: WorkspaceProfile | None = None, params: SimParams | None = None,
                 settle: float = 1.0, robot: str = "panda") -> tuple[Any, Any, list[dict]]:
    """Every step of a certified plan with :func:`pick_and_place` (pick poses from ``initial_blocks``), then ``settle``
    s of rest. Returns the scene, the robot and each step's :func:`pick_and_place` record."""
    from ..robots import make_robot, make_scene

    prof, prm = profile or load_profile(), params or load_sim_params()
    scene = make_scene(task, prof, prm, robot)
    arm = make_robot(scene)
    initial = {b.name: b for b in task.initial_blocks or ()}

    driver = MotionDriver(arm.spec(), prm, None, arm.planner())

    def process():
        infos = []
        for s in plan.steps:
            infos.append((yield from pick_and_place(driver.state, initial[s.name], s, prof, prm)))
        return infos

    driver.start(process())
    infos = drive(driver, arm.proprioception, arm.step)
    scene.run_for(settle)
    return scene, arm, infos
