"""The plan executor: the paper's per-step state machine as a decision process that yields motion commands.

It sees the plan and target, the robot's proprioception (a :class:`~wbm_gen.sim.control.driver.RobotState`)
and what it asks the perception for (``Observe``); it holds no robot, perception or simulator.
:meth:`Executor.run_plan` is a generator of :mod:`~wbm_gen.sim.control.commands` that a
:class:`~wbm_gen.sim.control.driver.MotionDriver` carries out, in the runner and the env's scripted policy alike.

Phases per plan step: :meth:`~Executor.pick` (``observe`` -> ``pregrasp`` -> [``centre``] -> ``open`` ->
``descend`` -> ``grasp`` -> ``lift``, retried when the fingers say the brick did not come along),
:meth:`~Executor.carry` (``move`` above the target at a height clear of the tallest perceived structure,
aimed at where its supporters are perceived; ``observe_held``: the held brick looked at again, it may have
crept in the grip), :meth:`~Executor.seat` (``press`` until the wrist force and the hand's height say the
studs engaged, through the grip at the brick's centre, else set down, ``release`` and pressed with closed
fingers at the plan's press location), :meth:`~Executor.verify` (``observe``; ``repress`` a brick that sits
high; ``straighten`` placed bricks found tilted; judge the step by the scoring tolerances as observed).
"""

from __future__ import annotations

import math
from typing import Any, Generator

import numpy as np

from ...model.grasp import hand_yaw
from ...model.plan import Plan, PlanStep
from ...model.profile import WorkspaceProfile
from ...model.rotation import rotate_xy
from ...model.task import Task
from ...scoring.pose import planar_distance, wrap
from ..control.commands import Grip, Move, Observe, Open, Phase, Report, Wait
from ..control.driver import RobotState
from ..sensors.perception import AssumedNoise, Observed
from ..world.params import SimParams
from . import geometry as geo
from .belief import Belief
from .outcome import Grasp, StepOutcome, press_record
from .seating import Seating

#: A generator of motion commands (what the executor's phases are); its return value is the phase's result.
Process = Generator[Any, Any, Any]


class Executor(Seating, Belief):
    """Runs plan steps as commands, deciding from proprioception and perception alone.

    Args:
        robot: The robot's state as the driver updates it (proprioception at the last tick).
        task: The task (its target; the plan's steps name its bricks).
        profile: Workspace profile.
        params: Simulation parameters (the ``executor`` section).
        noise: The perception errors the executor assumes (:class:`AssumedNoise`, bias and jitter): they set how
            many looks at a held brick are taken and how they are weighed (zero: exact). A setting
            (``executor.assumed_pose_bias`` / ``assumed_pose_jitter``), never the perception's true errors.

    Whenever it enters a state it yields ``Phase(state, brick)``, and after each plan step ``Report(outcome)``:
    whoever drives it may watch (the runner's event monitor, progress); the executor holds no callback.
    """

    def __init__(self, robot: RobotState, task: Task, profile: WorkspaceProfile, params: SimParams,
                 noise: AssumedNoise = AssumedNoise()):
        super().__init__(task, profile, params, noise)
        self.robot = robot

    # ----------------------------------------------------------------- helpers
    def _enter(self, out: StepOutcome | None, state: str) -> Process:
        if out is not None:
            out.states.append(state)
        yield Phase(state, self._brick)

    def observe(self) -> Process:
        """A new observation of every brick in view (kept as :attr:`seen`; placed bricks also in :attr:`tracked`)."""
        self.take((yield Observe()))
        return self.seen

    def transit(self, xy, yaw: float | None, z: float | None = None) -> Process:
        """Rise straight up to at least ``z`` (default :meth:`transport_z`), then move across to ``xy`` at that height.

        Never a diagonal move near the structure: a finger sweeping down across placed bricks knocks them over.
        """
        r = self.robot
        z = max(self.transport_z() if z is None else z, float(r.target[2]))
        here = r.target
        if z > here[2] + 1e-6:
            yield Move((here[0], here[1], z), None, self.e.vertical_speed * 2)
        yield Move((xy[0], xy[1], z), yaw, self.e.speed)

    # -------------------------------------------------------------------- plan
    def run_plan(self, plan: Plan) -> Process:
        """Run every step of ``plan`` in order (each reported as done), then park the hand and let the scene settle.

        Returns (from the generator):
            The steps' outcomes.
        """
        outcomes = []
        for step in plan.steps:
            o = yield from self.run_step(step)
            outcomes.append(o)
            yield Report(o)
        yield from self.park()
        return outcomes

    def park(self) -> Process:
        """Open, rise clear of everything, move to the home pose, and wait ``settle_time``."""
        e = self.e
        self._brick = ""
        yield from self._enter(None, "park")
        yield Open(None, e.grip_time)
        ap = self.prof.assembly_plate
        home = ((ap.xmin + ap.xmax) / 2 + 0.25, (ap.ymin + ap.ymax) / 2 - 0.2)
        yield from self.transit(home, 0.0, self.transport_z() + 0.1)
        yield Wait(e.settle_time)

    def run_step(self, step: PlanStep) -> Process:
        """Pick the step's brick, carry it above its target, seat it where the plan certified, verify what was observed.

        Returns (from the generator):
            The step's :class:`StepOutcome`.
        """
        out = StepOutcome(step.step, step.name, "grasp_failed")
        self._brick = step.name
        yield from self._enter(out, "observe")
        yield from self.observe()
        before = {n: self.seen[n] for n in self.placed if n in self.seen}
        if step.name not in self.seen:
            out.status, out.detail = "missing", f"no brick named {step.name!r} in view"
            return out
        grasp = yield from self.pick(out, step)
        if grasp is None:
            out.sim_time = self.robot.time
            return out
        out.detail = ""
        aim, hand_xy, seat_hand_z = yield from self.carry(out, step, grasp)
        yield from self.seat(out, step, aim, hand_xy, seat_hand_z)
        yield from self.verify(out, step, before)
        # leave upwards: the next move starts with a rise, never across the structure
        yield from self.transit(self.robot.target[:2], None)
        out.sim_time = self.robot.time
        return out

    # ------------------------------------------------------------------ phases
    def pick(self, out: StepOutcome, step: PlanStep) -> Process:
        """Grasp the step's brick where it is perceived, retrying when the fingers say it did not come along.

        Returns (from the generator):
            The grasp (where the brick sits in the hand, the turn to the place heading), or None when every
            attempt failed (``out.detail`` says how).
        """
        r, e, prof = self.robot, self.e, self.prof
        H, grip_depth = prof.layer_height, prof.gripper.grip_depth
        opening = min(r.max_opening, float(step.grasp.opening))
        local, nominal, target_hand_yaw = self._closing(step)
        for attempt in range(1, e.retries + 2):
            out.attempts = attempt
            if attempt > 1:
                yield from self._enter(out, "observe")
                yield from self.observe()
            o = self.seen.get(step.name)
            if o is None:
                out.status, out.detail = "missing", f"{step.name!r} not seen before grasp attempt {attempt}"
                return None
            pick_yaw = o.yaw + (0.0 if local == "x" else 90.0)
            # the hand is symmetric under a half turn: take the pick yaw that turns least on the way
            turn = wrap(target_hand_yaw - pick_yaw, 180.0)
            pick_yaw = target_hand_yaw - turn
            top = float(o.pos[2]) + H
            above = (o.pos[0], o.pos[1], top + e.pregrasp_z)
            yield from self._enter(out, "pregrasp")
            yield from self.transit(o.pos[:2], pick_yaw, max(self.transport_z(), above[2]))
            yield Move(above, pick_yaw, e.vertical_speed)
            squeezed = e.centre_squeeze
            if squeezed:
                yield from self._centre(out, step, local, above, pick_yaw)
            yield from self._enter(out, "open")
            yield Open(self.pick_opening(self.robot.max_opening, nominal), e.grip_time)
            yield from self._enter(out, "descend")
            yield Move((o.pos[0], o.pos[1], top - grip_depth), pick_yaw, e.vertical_speed)
            yield from self._enter(out, "grasp")
            width = yield Grip(nominal, None, e.grip_time)
            # where the brick sits in the hand: its bottom as perceived below the measured hand; centred in
            # plane by the two squeezes (without the centring squeeze: centred along the closing axis by the
            # fingers, as perceived along the other)
            rel = np.asarray(o.pos, float) - r.hand_pos
            if squeezed:
                rel[:2] = 0.0
            else:
                close_dir = np.array([math.cos(math.radians(pick_yaw)), math.sin(math.radians(pick_yaw)), 0.0])
                rel[:2] -= close_dir[:2] * float(rel[:2] @ close_dir[:2])
            yield from self._enter(out, "lift")
            yield Move((o.pos[0], o.pos[1], top - grip_depth + e.grasp_check_lift), None, e.vertical_speed)
            lifted = r.opening
            if abs(width - nominal) < e.grasp_width_tol and abs(lifted - nominal) < e.grasp_width_tol:
                return Grasp(rel, turn)
            out.detail = (f"grasp attempt {attempt} failed: fingers at {width * 1000:.1f} mm, "
                          f"{lifted * 1000:.1f} mm after the lift, for a {nominal * 1000:.1f} mm brick")
            yield Open(opening, e.grip_time)
            yield Move((*r.target[:2], top + e.pregrasp_z), None, e.vertical_speed)
        return None

    def carry(self, out: StepOutcome, step: PlanStep, grasp: Grasp) -> Process:
        """Carry the held brick above its target, aimed at its perceived supporters (and away from placed neighbours
        by the held brick's uncertainty), look at it once more, and come down to just above the seat.

        Returns (from the generator):
            (the brick's aim (x, y), the hand's (x, y) for it, the hand's height with the brick seated).
        """
        e = self.e
        target_hand_yaw = hand_yaw(step.grasp.axis)
        # the offset turns with the hand on the way
        off = np.array([*rotate_xy(grasp.offset[0], grasp.offset[1], grasp.turn), grasp.offset[2]])
        sx, sy = self._support_shift(step)
        nx, ny = self._neighbour_shift(step.name)
        aim = (step.pos[0] + sx + nx, step.pos[1] + sy + ny)
        hx, hy = aim[0] - off[0], aim[1] - off[1]
        seat_hand_z = step.pos[2] - off[2]
        yield from self._enter(out, "move")
        yield from self.transit((hx, hy), target_hand_yaw)
        yield Move((hx, hy, seat_hand_z + 0.03), target_hand_yaw, e.speed)
        # look at the held brick once more before setting it down: it may have crept in the grip on the way
        yield from self._enter(out, "observe_held")
        off = yield from self._held_offset(step.name, off)
        hx, hy = aim[0] - off[0], aim[1] - off[1]
        seat_hand_z = step.pos[2] - off[2]
        yield Move((hx, hy, seat_hand_z + 0.03), target_hand_yaw, e.vertical_speed)
        yield Move((hx, hy, seat_hand_z + 0.01), target_hand_yaw, e.vertical_speed)
        return aim, (hx, hy), seat_hand_z

    def seat(self, out: StepOutcome, step: PlanStep, aim, hand_xy, seat_hand_z: float) -> Process:
        """Press the held brick home: through the grip when the plan's press location is its centre; otherwise set
        it on its studs (a push bounded by ``engage_force``), let go, and press where the plan certified."""
        e, r = self.e, self.robot
        opening = min(r.max_opening, float(step.grasp.opening))
        hx, hy = hand_xy
        top_z = step.pos[2] + self.prof.layer_height
        through_grip = planar_distance(step.press_location, step.pos) <= e.press_centre_tol
        yield from self._enter(out, "press")
        if through_grip:
            force, seated = yield from self._lower_until_seated((hx, hy), seat_hand_z, e.press_depth)
        else:
            force, seated = yield from self._lower_until_engaged((hx, hy), seat_hand_z)
        if not seated and self._on_stud_tops(seat_hand_z):
            found = yield from self._search_seat(out, step, (hx, hy), seat_hand_z, through_grip)
            if found is not None:
                (hx, hy), force, seated, seat_hand_z = found
                aim = (aim[0] + hx - hand_xy[0], aim[1] + hy - hand_xy[1])
        out.presses.append(press_record("seat" if through_grip else "set_down", (*aim, top_z), True, force, seated))
        yield from self._enter(out, "release")
        yield Open(opening, e.grip_time)
        yield Move((hx, hy, seat_hand_z + 0.02), None, e.vertical_speed)
        if not through_grip:
            yield from self._enter(out, "press")
            force, seated = yield from self.press_at(step.press_location)
            out.presses.append(press_record("seat", step.press_location, False, force, seated))
        if step.name in self._targets:
            self.placed[step.name] = self._targets[step.name]

    def verify(self, out: StepOutcome, step: PlanStep, before: dict[str, Observed]) -> Process:
        """Look at the structure: press the brick again if it sits high (``repress``), press placed bricks found
        tilted back down where they rest (``straighten``), and judge the step as observed."""
        e = self.e
        yield from self._enter(out, "observe")
        yield from self.observe()
        errors = self._errors(step)
        if errors[1] > e.seated_tol:
            yield from self._enter(out, "repress")
            out.repressed = True
            force, seated = yield from self.press_at(step.press_location)
            out.presses.append(press_record("repress", step.press_location, False, force, seated))
            yield from self._enter(out, "observe")
            yield from self.observe()
            errors = self._errors(step)
        for _ in range(e.straighten_rounds):
            tilted = self._tilted()
            if not tilted:
                break
            # seating a brick on a cantilever can tip the cantilever: press it back down where it rests
            out.states.append("straighten")
            out.straightened += [n for n in tilted if n not in out.straightened]
            for name in tilted:
                yield Phase("straighten", name)  # the brick this press handles: the watcher expects touching it
                loc = self._support_point(name)
                force, seated = yield from self.press_at(loc)
                out.presses.append(press_record("straighten", loc, False, force, seated))
            yield from self._enter(out, "observe")
            yield from self.observe()
            errors = self._errors(step)
        out.error_xy, out.error_z, out.error_yaw, out.tilt = errors
        self._judge(out, *errors)
        self._record_moves(out, before)

    def _held_offset(self, name: str, prior: np.ndarray) -> Process:
        """Where the held brick sits below the measured hand (m), from new observations and the grasp's estimate.

        A brick creeps in the grip while it is carried (measured on the Panda: 0.4-0.6 mm along the fingers over a
        0.6 m transit), and a brick 0.2 mm off towards a neighbour lands on its edge: the body gap. :meth:`_looks`
        observations, ``held_look_dt`` apart with the hand still (a camera's frames), are averaged; that and the
        estimate made at the grasp (``prior``, turned with the hand) are weighted by their variances: the
        perception's noise over the looks, and ``held_creep`` for the estimate (exact perception: the
        observation alone).
        """
        looks = self._looks(name)
        got = []
        for k in range(looks):
            if k:
                yield Wait(self.e.held_look_dt)
            seen = (yield Observe([name])).get(name)
            if seen is not None:  # a camera may not see it (hidden by the fingers): that look adds nothing
                got.append(np.asarray(seen.pos, float) - self.robot.hand_pos)
        if not got:
            return np.asarray(prior, float)
        measured = np.mean(got, axis=0)
        w = geo.look_weight(self.noise, self.e.held_creep, len(got))
        off = (1.0 - w) * np.asarray(prior, float) + w * measured
        # the errors assumed are planar: how deep the brick sits in the grip is what the look says
        off[2] = measured[2]
        return off

    def _centre(self, out: StepOutcome, step: PlanStep, local: str, above, pick_yaw: float) -> Process:
        """Squeeze the brick across the grasp axis and let go: it slides to the hand's centre line, square to it.

        The grasp that follows centres it along the other axis, so the brick ends centred in the hand whatever
        the perception's planar and yaw errors (within ``pick_margin``): the hand knows where it is.
        """
        e, prof = self.e, self.prof
        other = prof.brick_types[step.type].studs[{"x": 1, "y": 0}[local]] * prof.stud_pitch - prof.body_gap
        across = pick_yaw + 90.0
        yield from self._enter(out, "centre")
        yield Move(above, across, e.speed)
        yield Open(self.pick_opening(self.robot.max_opening, other), e.grip_time)
        grip_z = above[2] - e.pregrasp_z - prof.gripper.grip_depth  # the grasp's depth below the top
        yield Move((above[0], above[1], grip_z), across, e.vertical_speed)
        # a light squeeze: sliding a brick on the plate takes a few tens of mN, and a full grip's elastic
        # energy kicks the brick aside as the pads let go
        yield Grip(other, e.centre_force, e.grip_time)
        # let go without a kick: relax to just clear of the faces, rise out, then open (pads opened in
        # contact let go one after the other, and the second drags the brick 1-2 mm back off centre)
        yield Open(other + 0.001, e.grip_time)
        # then clear of both faces before rising: an arm's hand drifts a fraction of a millimetre sideways as it
        # rises, and a pad still touching drags the brick along (measured on the Panda: 0.8 mm, tier1/task_006)
        yield Open(self.pick_opening(self.robot.max_opening, other), e.grip_time)
        yield Move(above, across, e.vertical_speed)
        yield Move(above, pick_yaw, e.speed)
