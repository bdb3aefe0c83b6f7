"""The plan executor: the paper's per-step state machine as a decision process that yields motion commands.

The executor sees the plan (and the task's target), the robot's proprioception (a
:class:`~wbm_gen.sim.control.driver.RobotState`: the hand's commanded and measured pose, the finger width,
the wrist force, the clock) and what it asks the perception for (an ``Observe`` command). It holds no
robot, no perception and no simulator: :meth:`Executor.run_plan` is a generator of
:mod:`~wbm_gen.sim.control.commands` that a :class:`~wbm_gen.sim.control.driver.MotionDriver` carries out,
in the runner and in the environment's scripted policy alike.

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
from dataclasses import dataclass
from typing import Any, Generator

import numpy as np

from ...model.graph import assembly_graph
from ...model.grasp import closing_axis_local, hand_yaw
from ...model.plan import Plan, PlanStep
from ...model.profile import WorkspaceProfile
from ...model.rotation import rotate_xy
from ...model.task import Brick, Task
from ...scoring.pose import planar_distance, wrap
from ...scoring.tolerances import load_tolerances
from ..control.commands import Close, Grip, Move, Observe, Open, Phase, Report, SetTarget, Wait
from ..control.driver import RobotState
from ..sensors.perception import Observed
from ..world.params import ExecutorParams, SimParams
from . import geometry as geo
from .outcome import StepOutcome

#: A generator of motion commands returning ``T`` (what the executor's phases are).
Process = Generator[Any, Any, Any]


@dataclass
class _Grasp:
    """A held brick: where it sits below the hand (m, at the pick's heading) and the turn to the place heading."""

    offset: np.ndarray
    turn: float


class Executor:
    """Runs plan steps as commands, deciding from proprioception and perception alone.

    Args:
        robot: The robot's state as the driver updates it (proprioception at the last tick).
        task: The task (its target; the plan's steps name its bricks).
        profile: Workspace profile.
        params: Simulation parameters (the ``executor`` section).
        pose_sigma: The perception's planar noise (m per axis) the executor assumes: it sets how many looks at a
            held brick are taken and how they are weighed (0: exact).

    Whenever it enters a state it yields ``Phase(state, brick)``, and after each plan step ``Report(outcome)``:
    whoever drives it may watch (the runner's event monitor, progress); the executor holds no callback.
    """

    def __init__(self, robot: RobotState, task: Task, profile: WorkspaceProfile, params: SimParams,
                 pose_sigma: float = 0.0):
        self.robot = robot
        self.e: ExecutorParams = params.executor_params
        self.prof = profile
        self.tol = load_tolerances()
        self._targets = {b.name: b for b in task.blocks}
        self._graph = assembly_graph(task, profile)  # edge u -> v: v rests on u
        #: Target bricks of the steps run so far, by name (what the executor believes is placed).
        self.placed: dict[str, Brick] = {}
        #: The latest observation of every brick in view.
        self.seen: dict[str, Observed] = {}
        #: Placed bricks' planar position averaged over the observations since they last moved (mean, count):
        #: a still brick seen again and again is known better than any one noisy look at it.
        self.tracked: dict[str, tuple[np.ndarray, int]] = {}
        self._sigma = float(pose_sigma)
        self._brick = ""

    # ----------------------------------------------------------------- helpers
    def _enter(self, out: StepOutcome | None, state: str) -> Process:
        if out is not None:
            out.states.append(state)
        yield Phase(state, self._brick)

    def observe(self) -> Process:
        """A new observation of every brick in view (kept as :attr:`seen`; placed bricks also in :attr:`tracked`)."""
        self.seen = yield Observe()
        lim = geo.moved_limit(self._sigma, self.e.moved_tol)
        for n in self.placed:
            o = self.seen.get(n)
            if o is not None:
                self.tracked[n] = geo.tracked_update(self.tracked, n, np.asarray(o.pos[:2], float), lim)
        return self.seen

    def transport_z(self) -> float:
        """Hand height for horizontal moves: the tallest perceived structure, plus a held brick, plus ``clearance_z``."""
        return geo.top_of_structure(self.seen.values(), self.prof) + self.e.clearance_z + self.prof.layer_height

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

    def _press_force(self, tare: float) -> float:
        """Upward push on the hand (N) since ``tare`` (the wrist's z force before contact)."""
        return tare - float(self.robot.force[2])

    def _lower_until_seated(self, xy, seat_z: float, depth: float) -> Process:
        """Lower the hand at a quarter of the vertical speed until the wrist force says the studs are home.

        Seated means the push from below reached ``seat_force`` while the hand is within ``seat_check_tol`` of
        ``seat_z`` (its height with the brick seated): the brick bottomed out on its studs. A push at a higher
        hand (a brick on stud tops) is not a seat: the press goes on, at most ``depth`` below ``seat_z``, and
        never past ``press_force_max`` (a brick that will not go in is not forced: pushed harder it slips in the
        grip or flies off). Stopping at the seat keeps the force at what seating needs: a press held deeper
        pushes on the structure below, and a cantilever under it tilts. The force is read once per control tick.

        Returns (from the generator):
            (peak press force N, seated).
        """
        r, e = self.robot, self.e
        tare = float(r.force[2])
        z = float(r.target[2])
        z_min = seat_z - depth
        dz = e.vertical_speed / 4 * r.dt
        peak, seated = 0.0, False
        while z > z_min:
            z = max(z_min, z - dz)
            yield SetTarget((xy[0], xy[1], z))
            yield Wait(r.dt)
            f = self._press_force(tare)
            peak = max(peak, f)
            if f >= e.seat_force and r.hand_pos[2] - seat_z < e.seat_check_tol:
                seated = True
                break
            if f >= e.press_force_max:
                break
        yield Wait(e.press_time)
        return max(peak, self._press_force(tare)), seated

    def _lower_until_engaged(self, xy, seat_z: float) -> Process:
        """Lower a held brick onto its studs until the wrist feels ``engage_force`` or the hand is at the seat.

        Returns (from the generator):
            (peak push N, whether the hand reached the seat height).
        """
        r, e = self.robot, self.e
        tare = float(r.force[2])
        z = float(r.target[2])
        dz = e.vertical_speed / 4 * r.dt
        peak = 0.0
        while z > seat_z:
            z = max(seat_z, z - dz)
            yield SetTarget((xy[0], xy[1], z))
            yield Wait(r.dt)
            peak = max(peak, self._press_force(tare))
            if peak >= e.engage_force:
                break
        return peak, bool(r.hand_pos[2] - seat_z < e.seat_check_tol)

    def press_at(self, location) -> Process:
        """Press down with closed fingers on the top face at ``location`` (x, y, top-face z), then lift.

        The fingertips come down (between the studs: the pads touch a brick's body, not its studs) until the
        wrist force says the top face is at ``z`` (see :meth:`_lower_until_seated`), at most ``press_depth``
        below it.

        Returns (from the generator):
            (peak press force N, seated).
        """
        e = self.e
        x, y, z = (float(v) for v in location)
        yield Close(e.grip_time)
        yield from self.transit((x, y), None)
        yield Move((x, y, z + self.prof.stud_height + 0.005), None, e.vertical_speed)
        force, seated = yield from self._lower_until_seated((x, y), z, e.press_depth)
        yield from self.transit((x, y), None)
        return force, seated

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
    def _closing(self, step: PlanStep) -> tuple[str, float, float]:
        """(the brick-local axis the fingers close on, the brick's width across it m, the hand's yaw at the place)."""
        prof = self.prof
        # the brick-local axis the fingers close on is the one that lies along the grasp axis at the target
        local = closing_axis_local(step.grasp.axis, step.rotation[2])
        nominal = prof.brick_types[step.type].studs[{"x": 0, "y": 1}[local]] * prof.stud_pitch - prof.body_gap
        return local, nominal, hand_yaw(step.grasp.axis)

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
            o = self.seen[step.name]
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
            yield Open(self._pick_opening(nominal), e.grip_time)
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
                return _Grasp(rel, turn)
            out.detail = (f"grasp attempt {attempt} failed: fingers at {width * 1000:.1f} mm, "
                          f"{lifted * 1000:.1f} mm after the lift, for a {nominal * 1000:.1f} mm brick")
            yield Open(opening, e.grip_time)
            yield Move((*r.target[:2], top + e.pregrasp_z), None, e.vertical_speed)
        return None

    def carry(self, out: StepOutcome, step: PlanStep, grasp: _Grasp) -> Process:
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
            out.presses.append(_press_record("seat", (*aim, top_z), True, force, seated))
        else:
            force, home = yield from self._lower_until_engaged((hx, hy), seat_hand_z)
            out.presses.append(_press_record("set_down", (*aim, top_z), True, force, home))
        yield from self._enter(out, "release")
        yield Open(opening, e.grip_time)
        yield Move((hx, hy, seat_hand_z + 0.02), None, e.vertical_speed)
        if not through_grip:
            yield from self._enter(out, "press")
            force, seated = yield from self.press_at(step.press_location)
            out.presses.append(_press_record("seat", step.press_location, False, force, seated))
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
            out.presses.append(_press_record("repress", step.press_location, False, force, seated))
            yield from self._enter(out, "observe")
            yield from self.observe()
            errors = self._errors(step)
        for _ in range(e.straighten_rounds):
            tilted = self._tilted()
            if not tilted:
                break
            # seating a brick on a cantilever can tip the cantilever: press it back down where it rests
            yield from self._enter(out, "straighten")
            out.straightened += [n for n in tilted if n not in out.straightened]
            for name in tilted:
                loc = self._support_point(name)
                force, seated = yield from self.press_at(loc)
                out.presses.append(_press_record("straighten", loc, False, force, seated))
            yield from self._enter(out, "observe")
            yield from self.observe()
            errors = self._errors(step)
        out.error_xy, out.error_z, out.error_yaw, out.tilt = errors
        self._judge(out, *errors)
        self._record_moves(out, before)

    # ------------------------------------------------------------- decisions
    def _neighbour_shift(self, name: str) -> tuple[float, float]:
        """A shift (m) of the set-down aim away from placed bricks beside the target on its layer.

        Side by side, Duplo bodies are one body gap (0.2 mm) apart: a brick set down a fraction of a millimetre
        towards a neighbour lands on the neighbour's top edge and tips (measured on the Panda with 1 mm perception
        noise: 20 of 60 tasks). Aimed away from each neighbour closer than a millimetre by two standard deviations
        of the held brick's estimated place (at most ``neighbour_clearance``; nothing with exact perception), the
        brick comes down clear of it and the stud chamfers pull it home as it seats (they centre up to about
        1 mm). Neighbours on both sides of an axis cancel.
        """
        target = self._targets.get(name)
        if target is None:
            return 0.0, 0.0
        push, _ = geo.neighbours(target, self.placed.values(), self.prof)
        c = min(self.e.neighbour_clearance, 2.0 * geo.held_sigma(self._sigma, self.e.held_creep, self._looks(name)))
        return tuple(c * float(np.clip(v, -1.0, 1.0)) for v in push)

    def _looks(self, name: str) -> int:
        """Looks at the held brick above its target: ``held_looks``, or ``held_looks_between`` for a brick that
        goes between placed neighbours (no side to aim away from: the body gap alone, 0.1 mm each side)."""
        target = self._targets.get(name)
        between = (self._sigma > 0 and target is not None
                   and geo.neighbours(target, self.placed.values(), self.prof)[1])
        return max(1, self.e.held_looks_between if between else self.e.held_looks)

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
        measured = np.zeros(3)
        for k in range(looks):
            if k:
                yield Wait(self.e.held_look_dt)
            seen = (yield Observe([name]))[name]
            measured += (np.asarray(seen.pos, float) - self.robot.hand_pos) / looks
        w = geo.look_weight(self._sigma, self.e.held_creep, looks)
        return (1.0 - w) * np.asarray(prior, float) + w * measured

    def _pick_opening(self, width: float) -> float:
        """Finger opening at a pick for a brick ``width`` across: room for the clearance and the perception error."""
        return min(self.robot.max_opening, width + 2 * (self.prof.gripper.clearance + self.e.pick_margin))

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
        yield Open(self._pick_opening(other), e.grip_time)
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
        yield Open(self._pick_opening(other), e.grip_time)
        yield Move(above, across, e.vertical_speed)
        yield Move(above, pick_yaw, e.speed)

    def _errors(self, step: PlanStep) -> tuple[float, float, float, float]:
        o = self.seen[step.name]
        return geo.pose_errors(step, o.pos, o.yaw, o.tilt, self.prof)

    def _judge(self, out: StepOutcome, exy: float, ez: float, eyaw: float, tilt: float) -> None:
        """``placed`` iff the brick is within the scoring tolerances as observed; else say how it is off."""
        t = self.tol
        if geo.within((exy, ez, eyaw, tilt), t):
            out.status = "placed"
        elif tilt > t.tilt:
            out.status, out.detail = "tilted", f"tilted {tilt:.1f} deg as observed"
        elif exy > t.planar or eyaw > t.yaw:
            out.status, out.detail = "misplaced", f"{exy * 1000:.1f} mm / {eyaw:.1f} deg off its target as observed"
        else:
            out.status = "not_seated"
            out.detail = (f"{ez * 1000:+.1f} mm from its seat as observed (resting on stud tops or on nothing: "
                          f"is what it rests on placed?)")

    def _record_moves(self, out: StepOutcome, before: dict[str, Observed]) -> None:
        """Which bricks placed before this step moved during it (observed), and which left their tolerances."""
        lim = geo.moved_limit(self._sigma, self.e.moved_tol)
        for n, b in before.items():
            a = self.seen.get(n)
            if a is None:
                continue
            d = float(np.linalg.norm(a.pos - b.pos))
            if d > lim or a.tilt - b.tilt > self.e.straighten_tilt:
                out.moved[n] = {"mm": round(d * 1000, 3), "tilt_deg": round(a.tilt, 3)}
        for n in before:
            a = self.seen.get(n)
            if a is None or not geo.within(geo.pose_errors(self.placed[n], a.pos, a.yaw, a.tilt, self.prof), self.tol):
                out.disturbed.append(n)
        if out.disturbed and out.status == "placed":
            out.detail = f"placed, but {', '.join(out.disturbed)} left its target as observed"

    def _support_shift(self, step: PlanStep) -> tuple[float, float]:
        """Mean planar offset (m) of the placed bricks the step's brick will rest on, as perceived, from their targets.

        The brick is aimed at its supporters' studs as they are perceived, not at their nominal places: a sagging
        cantilever sits a fraction of a millimetre off, and a brick aimed at the nominal pose then lands on the
        stud tops. Capped at ``support_shift_max``. With a noisy perception the supporters' averaged positions
        (:attr:`tracked`) are used, and a component within four standard errors of zero is taken as zero: the
        noise, not a sag (a sag is a fraction of a millimetre, and an aim 1.4 mm off lands on the stud tops: at
        three standard errors that happened once in 40 tasks at 1 mm noise, tier3/task_002).
        """
        names = [n for n in self._placed_supporters(step.name) if n in self.seen]
        if not names:
            return 0.0, 0.0
        if self._sigma > 0:
            shifts = [self.tracked[n][0] - np.asarray(self.placed[n].pos[:2]) for n in names]
            # the mean of k tracked means, each of n_i looks: sigma / k * sqrt(sum 1 / n_i)
            se = self._sigma / len(names) * math.sqrt(sum(1.0 / self.tracked[n][1] for n in names))
        else:
            shifts = [self.seen[n].pos[:2] - np.asarray(self.placed[n].pos[:2]) for n in names]
            se = 0.0
        sx, sy = (float(v) if abs(v) > 4 * se else 0.0 for v in np.mean(shifts, axis=0))
        cap = self.e.support_shift_max
        return float(np.clip(sx, -cap, cap)), float(np.clip(sy, -cap, cap))

    def _placed_supporters(self, name: str) -> list[str]:
        """Placed bricks that brick ``name`` rests on in the target (none for a layer-0 or unknown brick)."""
        if name not in self._graph:
            return []
        return [u for u in self._graph.predecessors(name) if u in self.placed]

    def _tilted(self) -> list[str]:
        """Placed bricks perceived tilted more than ``straighten_tilt``, lowest first."""
        lim = self.e.straighten_tilt
        out = [n for n in self.placed if n in self.seen and self.seen[n].tilt > lim]
        return sorted(out, key=lambda n: self.placed[n].pos[2])

    def _support_point(self, name: str) -> tuple[float, float, float]:
        """Where to press a tilted placed brick down (:func:`.geometry.support_point`)."""
        supporters = [self.placed[u] for u in self._placed_supporters(name)]
        return geo.support_point(self.placed[name], supporters, self.placed.values(),
                                 self._graph.nodes[name]["layer"] == 0, self.prof)


def _press_record(why: str, at, through_grip: bool, force: float, seated: bool) -> dict[str, Any]:
    return {"why": why, "at": [round(float(v), 6) for v in at], "through_grip": through_grip,
            "force_n": round(float(force), 3), "seated": bool(seated)}
