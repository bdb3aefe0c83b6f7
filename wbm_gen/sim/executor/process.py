"""Plan executor: the paper's per-step state machine, deciding from what a robot has and nothing else.

The executor sees the plan (and the task's target), poses from a perception module
(:mod:`.perception`), and the robot's proprioception through :class:`~.gripper.Robot`: the
hand's commanded and measured pose, the finger width, the wrist force. It never reads the
simulator (a test runs it on a scene whose brick poses raise).

States per plan step: ``observe`` -> ``pregrasp`` (rise, move above the perceived brick) ->
``open`` -> ``descend`` -> ``grasp`` (the fingers' symmetric closing centres the brick along the
closing axis) -> ``lift`` (held iff the finger width still matches the brick; else re-observe and
retry) -> ``move`` (rise above the tallest perceived structure plus the held brick plus a margin,
then across, aimed at where the bricks it rests on are perceived) -> ``observe_held`` (look at the held
brick again above its target: it may have crept in the grip) -> ``press`` (lower until the
wrist force and the hand's height say the studs engaged) -> ``release``. The seat press is the
plan's certified press: through the grip when the press location is the brick's centre;
otherwise the brick is set on its studs, released, and pressed with closed fingers at the press
location (the set-down push is bounded by ``engage_force`` and recorded). After the step the structure is observed again: the brick is pressed again at the
press location if it sits high (``repress``), placed bricks found tilted are pressed down where
they rest (``straighten``), and the record says which placed bricks moved and whether the
step's brick is within the scoring tolerances as observed.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any, Callable

import numpy as np

from ...model.geometry import cell_center, cells, footprint
from ...model.graph import assembly_graph
from ...model.grasp import closing_axis_local, hand_yaw
from ...model.plan import Plan, PlanStep
from ...model.profile import WorkspaceProfile
from ...model.rotation import rotate_xy
from ...model.task import Brick, Task
from ...scoring.pose import planar_distance, symmetry, wrap, yaw_residual
from ...scoring.tolerances import load_tolerances
from ..robots.mocap_hand import Robot
from ..world.params import SimParams
from ..sensors.perception import Observed, Perception


@dataclass
class StepOutcome:
    """What happened to one plan step, as the robot perceived it.

    Attributes:
        step: 1-based plan step.
        name: Brick name.
        status: ``placed`` (within the scoring tolerances as observed) | ``not_seated`` | ``misplaced``
            | ``tilted`` | ``grasp_failed`` | ``missing``.
        attempts: Grasp attempts made.
        states: The states run, in order.
        error_xy: Observed planar distance of the brick from its target after the step (m), if placed.
        error_z: Observed height of the brick above its target (m), if placed.
        error_yaw: Observed yaw error (deg, modulo the brick's symmetry), if placed.
        tilt: Observed tilt of the brick (deg), if placed.
        repressed: Whether a press with closed fingers at the press location was needed.
        straightened: Placed bricks found tilted after the step and pressed back down where they rest.
        presses: Every push applied: ``{"why": set_down|seat|repress|straighten, "at": [x, y, z], "through_grip",
            "force_n": peak wrist force, "seated": stopped by force at the seat height}``; ``seat`` is at the
            plan's press location (``set_down``: the held brick set on its studs with a push of at most
            ``engage_force`` before a press elsewhere).
        moved: Bricks placed in earlier steps that moved during this one, as observed:
            name -> ``{"mm": displacement, "tilt_deg": tilt now}``.
        disturbed: Bricks placed in earlier steps now outside the scoring tolerances of their targets (observed).
        sim_time: Robot clock at the end of the step (s).
        detail: One line on what went wrong, if anything.
        truth: Diagnostics from the simulator's true state, filled in by the runner, never read here.
    """

    step: int
    name: str
    status: str
    attempts: int = 0
    states: list[str] = field(default_factory=list)
    error_xy: float | None = None
    error_z: float | None = None
    error_yaw: float | None = None
    tilt: float | None = None
    repressed: bool = False
    straightened: list[str] = field(default_factory=list)
    presses: list[dict[str, Any]] = field(default_factory=list)
    moved: dict[str, dict[str, float]] = field(default_factory=dict)
    disturbed: list[str] = field(default_factory=list)
    sim_time: float = 0.0
    detail: str = ""
    truth: dict[str, Any] | None = None

    @property
    def ok(self) -> bool:
        """Placed, and nothing placed before was knocked out of tolerance."""
        return self.status == "placed" and not self.disturbed

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        for k in ("error_xy", "error_z", "error_yaw", "tilt", "sim_time"):
            if d[k] is not None:
                d[k] = round(d[k], 6)
        return d


def pose_errors(target: Brick | PlanStep, pos, yaw: float, tilt: float,
                profile: WorkspaceProfile) -> tuple[float, float, float, float]:
    """(planar m, height m, |yaw| deg modulo symmetry, tilt deg) of a brick at ``pos``/``yaw`` against ``target``
    (a target brick or a plan step: both have ``pos``, ``rotation`` and ``type``)."""
    eyaw = abs(yaw_residual(yaw, target.rotation[2], symmetry(target.type, profile)))
    return planar_distance(pos, target.pos), float(pos[2] - target.pos[2]), eyaw, float(tilt)


class Executor:
    """Runs plan steps with a robot and a perception; decides from them alone.

    Args:
        robot: The robot (see :class:`~.gripper.Robot`).
        perception: Where brick poses come from.
        task: The task (its target; the plan's steps name its bricks).
        profile: Workspace profile.
        params: Simulation parameters (the ``executor`` section).
        on_phase: Called with (state, brick) whenever the executor enters a state (the runner's
            event monitor uses it to tell expected contacts from collisions).
    """

    def __init__(self, robot: Robot, perception: Perception, task: Task, profile: WorkspaceProfile,
                 params: SimParams, on_phase: Callable[[str, str], None] | None = None):
        self.robot = robot
        self.perception = perception
        self.e = params.executor
        self.prof = profile
        self.tol = load_tolerances()
        self.on_phase = on_phase
        self._targets = {b.name: b for b in task.blocks}
        self._graph = assembly_graph(task, profile)  # edge u -> v: v rests on u
        #: Target bricks of the steps run so far, by name (what the executor believes is placed).
        self.placed: dict[str, Brick] = {}
        #: The latest observation of every brick in view.
        self.seen: dict[str, Observed] = {}
        #: Placed bricks' planar position averaged over the observations since they last moved (mean, count):
        #: a still brick seen again and again is known better than any one noisy look at it.
        self.tracked: dict[str, tuple[np.ndarray, int]] = {}
        self._sigma = float(getattr(perception, "pose_sigma", 0.0))
        big = max(bt.studs[0] * bt.studs[1] for bt in profile.brick_types.values())
        bt = next(bt for bt in profile.brick_types.values() if bt.studs[0] * bt.studs[1] == big)
        # the farthest a brick's corner reaches from its centre: a tilted brick's top rises by this * sin(tilt)
        self._half_diag = math.hypot(*bt.studs) * profile.stud_pitch / 2
        self._brick = ""

    # ----------------------------------------------------------------- helpers
    def _enter(self, out: StepOutcome | None, state: str) -> None:
        if out is not None:
            out.states.append(state)
        if self.on_phase is not None:
            self.on_phase(state, self._brick)

    def observe(self) -> dict[str, Observed]:
        """A new observation of every brick in view (kept as :attr:`seen`; placed bricks also in :attr:`tracked`)."""
        self.seen = self.perception.observe()
        lim = self._moved_limit()
        for n in self.placed:
            o = self.seen.get(n)
            if o is None:
                continue
            mean, k = self.tracked.get(n, (None, 0))
            if mean is not None and float(np.linalg.norm(o.pos[:2] - mean)) <= lim:
                self.tracked[n] = ((mean * k + o.pos[:2]) / (k + 1), k + 1)
            else:  # first seen placed, or it moved: start again
                self.tracked[n] = (np.array(o.pos[:2], float), 1)
        return self.seen

    def _moved_limit(self) -> float:
        """How far a placed brick may seem to move between two observations and still be still (m).

        Two observations of a still brick differ by noise of sigma * sqrt(2) per axis: 3 of those, at least ``moved_tol``.
        """
        return max(float(self.e["moved_tol"]), 3 * math.sqrt(2) * self._sigma)

    def _top_of_structure(self) -> float:
        """Highest perceived brick top (m), a tilted brick's raised corner included."""
        H = self.prof.layer_height
        return max((float(o.pos[2]) + H * math.cos(math.radians(min(o.tilt, 90.0)))
                    + self._half_diag * math.sin(math.radians(min(o.tilt, 90.0))) for o in self.seen.values()),
                   default=self.prof.assembly_z + H)

    def transport_z(self) -> float:
        """Hand height for horizontal moves: the tallest perceived structure, plus a held brick, plus ``clearance_z``."""
        return self._top_of_structure() + float(self.e["clearance_z"]) + self.prof.layer_height

    def transit(self, xy, yaw: float | None, z: float | None = None) -> None:
        """Rise straight up to at least ``z`` (default :meth:`transport_z`), then move across to ``xy`` at that height.

        Never a diagonal move near the structure: a finger sweeping down across placed bricks knocks them over.
        """
        r = self.robot
        z = max(self.transport_z() if z is None else z, float(r.target[2]))
        here = r.target
        if z > here[2] + 1e-6:
            r.move_to((here[0], here[1], z), None, float(self.e["vertical_speed"]) * 2)
        r.move_to((xy[0], xy[1], z), yaw, float(self.e["speed"]))

    def _press_force(self, tare: float) -> float:
        """Upward push on the hand (N) since ``tare`` (the wrist's z force before contact)."""
        return tare - float(self.robot.wrench()[0][2])

    def _lower_until_seated(self, xy, seat_z: float, depth: float) -> tuple[float, bool]:
        """Lower the hand at a quarter of the vertical speed until the wrist force says the studs are home.

        Seated means the push from below reached ``seat_force`` while the hand is within
        ``seat_check_tol`` of ``seat_z`` (its height with the brick seated): the brick bottomed
        out on its studs. A push at a higher hand (a brick on stud tops) is not a seat: the press
        goes on, at most ``depth`` below ``seat_z``, and never past ``press_force_max`` (a brick
        that will not go in is not forced: pushed harder it slips in the grip or flies off).
        Stopping at the seat keeps the force at what seating needs: a press held deeper pushes on
        the structure below, and a cantilever under it tilts.

        Returns:
            (peak press force N, seated).
        """
        r, e = self.robot, self.e
        dt = float(e["control_dt"])
        tare = float(r.wrench()[0][2])
        z = float(r.target[2])
        z_min = seat_z - depth
        dz = float(e["vertical_speed"]) / 4 * dt
        need, tol = float(e["seat_force"]), float(e["seat_check_tol"])
        peak, seated = 0.0, False
        while z > z_min:
            z = max(z_min, z - dz)
            r.set_target((xy[0], xy[1], z))
            r.wait(dt)
            f = self._press_force(tare)
            peak = max(peak, f)
            if f >= need and r.hand_pos[2] - seat_z < tol:
                seated = True
                break
            if f >= float(e["press_force_max"]):
                break
        r.wait(float(e["press_time"]))
        return max(peak, self._press_force(tare)), seated

    # -------------------------------------------------------------------- step
    def run_step(self, step: PlanStep) -> StepOutcome:
        """Pick the step's brick, place it and press it where the plan certified; record what was observed."""
        r, e, prof = self.robot, self.e, self.prof
        out = StepOutcome(step.step, step.name, "grasp_failed")
        self._brick = step.name
        self._enter(out, "observe")
        self.observe()
        before = {n: self.seen[n] for n in self.placed if n in self.seen}
        if step.name not in self.seen:
            out.status, out.detail = "missing", f"no brick named {step.name!r} in view"
            return out
        H = prof.layer_height
        grip_depth = prof.gripper.grip_depth
        opening = min(r.max_opening, float(step.grasp.opening))
        target_hand_yaw = hand_yaw(step.grasp.axis)
        # the brick-local axis the fingers close on is the one that lies along the grasp axis at the target
        local = closing_axis_local(step.grasp.axis, step.rotation[2])
        nominal = prof.brick_types[step.type].studs[{"x": 0, "y": 1}[local]] * prof.stud_pitch - prof.body_gap
        # a grip on nothing closes 2 * grip_force / finger_kp (20 mm) inside the brick: half of that tells them apart
        width_tol = float(e["grasp_width_tol"])
        held_offset = turn = None
        for attempt in range(1, int(e["retries"]) + 2):
            out.attempts = attempt
            if attempt > 1:
                self._enter(out, "observe")
                self.observe()
            o = self.seen[step.name]
            pick_yaw = o.yaw + (0.0 if local == "x" else 90.0)
            # the hand is symmetric under a half turn: take the pick yaw that turns least on the way
            turn = wrap(target_hand_yaw - pick_yaw, 180.0)
            pick_yaw = target_hand_yaw - turn
            top = float(o.pos[2]) + H
            above = (o.pos[0], o.pos[1], top + float(e["pregrasp_z"]))
            self._enter(out, "pregrasp")
            self.transit(o.pos[:2], pick_yaw, max(self.transport_z(), above[2]))
            r.move_to(above, pick_yaw, float(e["vertical_speed"]))
            squeezed = bool(e["centre_squeeze"])
            if squeezed:
                self._centre(out, step, local, above, pick_yaw)
            self._enter(out, "open")
            r.open(self._pick_opening(nominal), float(e["grip_time"]))
            self._enter(out, "descend")
            r.move_to((o.pos[0], o.pos[1], top - grip_depth), pick_yaw, float(e["vertical_speed"]))
            self._enter(out, "grasp")
            width = r.grip(nominal, seconds=float(e["grip_time"]))
            # where the brick sits in the hand: its bottom as perceived below the measured hand; centred in
            # plane by the two squeezes (without the centring squeeze: centred along the closing axis by the
            # fingers, as perceived along the other)
            hand = r.hand_pos
            rel = np.asarray(o.pos, float) - hand
            if squeezed:
                rel[:2] = 0.0
            else:
                close_dir = np.array([math.cos(math.radians(pick_yaw)), math.sin(math.radians(pick_yaw)), 0.0])
                rel[:2] -= close_dir[:2] * float(rel[:2] @ close_dir[:2])
            self._enter(out, "lift")
            r.move_to((o.pos[0], o.pos[1], top - grip_depth + float(e["grasp_check_lift"])), None,
                      float(e["vertical_speed"]))
            lifted = r.opening
            if abs(width - nominal) < width_tol and abs(lifted - nominal) < width_tol:
                held_offset = rel
                break
            out.detail = (f"grasp attempt {attempt} failed: fingers at {width * 1000:.1f} mm, "
                          f"{lifted * 1000:.1f} mm after the lift, for a {nominal * 1000:.1f} mm brick")
            r.open(opening, float(e["grip_time"]))
            r.move_to((*r.target[:2], top + float(e["pregrasp_z"])), None, float(e["vertical_speed"]))
        if held_offset is None:
            out.sim_time = r.time
            return out
        out.detail = ""
        # the offset turns with the hand on the way
        off = np.array([*rotate_xy(held_offset[0], held_offset[1], turn), held_offset[2]])
        sx, sy = self._support_shift(step)
        nx, ny = self._neighbour_shift(step.name)
        aim = (step.pos[0] + sx + nx, step.pos[1] + sy + ny)
        hx, hy = aim[0] - off[0], aim[1] - off[1]
        seat_hand_z = step.pos[2] - off[2]
        self._enter(out, "move")
        self.transit((hx, hy), target_hand_yaw)
        r.move_to((hx, hy, seat_hand_z + 0.03), target_hand_yaw, float(e["speed"]))
        # look at the held brick once more before setting it down: it may have crept in the grip on the way
        self._enter(out, "observe_held")
        off = self._held_offset(step.name, off)
        hx, hy = aim[0] - off[0], aim[1] - off[1]
        seat_hand_z = step.pos[2] - off[2]
        r.move_to((hx, hy, seat_hand_z + 0.03), target_hand_yaw, float(e["vertical_speed"]))
        r.move_to((hx, hy, seat_hand_z + 0.01), target_hand_yaw, float(e["vertical_speed"]))
        through_grip = planar_distance(step.press_location, step.pos) <= float(e["press_centre_tol"])
        self._enter(out, "press")
        top_z = step.pos[2] + H
        if through_grip:
            force, seated = self._lower_until_seated((hx, hy), seat_hand_z, float(e["press_depth"]))
            out.presses.append(self._press_record("seat", (*aim, top_z), True, force, seated))
            self._enter(out, "release")
            r.open(opening, float(e["grip_time"]))
            r.move_to((hx, hy, seat_hand_z + 0.02), None, float(e["vertical_speed"]))
        else:
            # set it on its studs (a push bounded by engage_force), let go, press where the plan certified
            force, home = self._lower_until_engaged((hx, hy), seat_hand_z)
            out.presses.append(self._press_record("set_down", (*aim, top_z), True, force, home))
            self._enter(out, "release")
            r.open(opening, float(e["grip_time"]))
            r.move_to((hx, hy, seat_hand_z + 0.02), None, float(e["vertical_speed"]))
            self._enter(out, "press")
            force, seated = self.press_at(step.press_location)
            out.presses.append(self._press_record("seat", step.press_location, False, force, seated))
        if step.name in self._targets:
            self.placed[step.name] = self._targets[step.name]
        self._enter(out, "observe")
        self.observe()
        exy, ez, eyaw, tilt = self._errors(step)
        if ez > float(e["seated_tol"]):
            self._enter(out, "repress")
            out.repressed = True
            force, seated = self.press_at(step.press_location)
            out.presses.append(self._press_record("repress", step.press_location, False, force, seated))
            self._enter(out, "observe")
            self.observe()
            exy, ez, eyaw, tilt = self._errors(step)
        for _ in range(int(e["straighten_rounds"])):
            tilted = self._tilted()
            if not tilted:
                break
            # seating a brick on a cantilever can tip the cantilever: press it back down where it rests
            self._enter(out, "straighten")
            out.straightened += [n for n in tilted if n not in out.straightened]
            for name in tilted:
                loc = self._support_point(name)
                force, seated = self.press_at(loc)
                out.presses.append(self._press_record("straighten", loc, False, force, seated))
            self._enter(out, "observe")
            self.observe()
            exy, ez, eyaw, tilt = self._errors(step)
        out.error_xy, out.error_z, out.error_yaw, out.tilt = exy, ez, eyaw, tilt
        self._judge(out, exy, ez, eyaw, tilt)
        self._record_moves(out, step.name, before)
        # leave upwards: the next move starts with a rise, never across the structure
        self.transit(r.target[:2], None)
        out.sim_time = r.time
        return out

    def _neighbour_shift(self, name: str) -> tuple[float, float]:
        """A shift (m) of the set-down aim away from placed bricks beside the target on its layer.

        Side by side, Duplo bodies are one body gap (0.2 mm) apart: a brick set down a fraction of a
        millimetre towards a neighbour lands on the neighbour's top edge and tips (measured on the Panda
        with 1 mm perception noise: 20 of 60 tasks). Aimed away from each neighbour closer than a millimetre
        by two standard deviations of the held brick's estimated place (at most ``neighbour_clearance``;
        nothing with exact perception), the brick comes down clear of it and the stud chamfers pull it home
        as it seats (they centre up to about 1 mm). Neighbours on both sides of an axis cancel.
        """
        push, _ = self._neighbours(name)
        # as far as the held brick's estimated place is uncertain (two standard deviations), at most the clearance:
        # with exact perception the look at the held brick leaves nothing to clear
        c = min(float(self.e["neighbour_clearance"]), 2.0 * self._held_sigma(self._looks(name)))
        return tuple(c * float(np.clip(v, -1.0, 1.0)) for v in push)

    def _neighbours(self, name: str) -> tuple[list[float], bool]:
        """Placed bricks beside target ``name`` on its layer (closer than 1 mm): the push away from them per axis
        (+1 for each on the low side, -1 on the high side), and whether some axis has them on both sides."""
        target = self._targets.get(name)
        if target is None:
            return [0.0, 0.0], False
        prof, H = self.prof, self.prof.layer_height
        me = footprint(target, prof)
        push, sides = [0.0, 0.0], [set(), set()]
        for other in self.placed.values():
            if abs(other.pos[2] - target.pos[2]) > H / 2:
                continue
            r = footprint(other, prof)
            overlap_x = min(me.xmax, r.xmax) - max(me.xmin, r.xmin)
            overlap_y = min(me.ymax, r.ymax) - max(me.ymin, r.ymin)
            for axis, overlap, gap, low in ((0, overlap_y, max(r.xmin - me.xmax, me.xmin - r.xmax), r.xmax <= me.xmin + 0.001),
                                            (1, overlap_x, max(r.ymin - me.ymax, me.ymin - r.ymax), r.ymax <= me.ymin + 0.001)):
                if overlap > 0 and -0.001 < gap < 0.001:
                    push[axis] += 1.0 if low else -1.0
                    sides[axis].add(low)
        return push, any(len(sd) == 2 for sd in sides)

    def _looks(self, name: str) -> int:
        """Looks at the held brick above its target: ``held_looks``, or ``held_looks_between`` for a brick that
        goes between placed neighbours (no side to aim away from: the body gap alone, 0.1 mm each side)."""
        between = self._sigma > 0 and self._neighbours(name)[1]
        return max(1, int(self.e["held_looks_between" if between else "held_looks"]))

    def _held_sigma(self, looks: int) -> float:
        """Standard deviation (m, per axis) of the held brick's place after :meth:`_held_offset` with ``looks``: the
        averaged looks' noise combined with the grasp's estimate (``held_creep``)."""
        creep, sigma = float(self.e["held_creep"]), self._sigma / math.sqrt(looks)
        if sigma == 0.0 or creep == 0.0:
            return min(sigma, creep) if creep > 0 else sigma
        return creep * sigma / math.hypot(creep, sigma)

    def _held_offset(self, name: str, prior: np.ndarray) -> np.ndarray:
        """Where the held brick sits below the measured hand (m), from one new observation and the grasp's estimate.

        A brick creeps in the grip while it is carried (measured on the Panda: 0.4-0.6 mm along the fingers
        over a 0.6 m transit), and a brick 0.2 mm off towards a neighbour lands on its edge: the body gap.
        :meth:`_looks` observations, ``held_look_dt`` apart with the hand still (a camera's frames), are
        averaged; that and the estimate made at the grasp (``prior``, turned with the hand) are weighted
        by their variances: the perception's noise over the looks, and ``held_creep`` for the estimate
        (exact perception: the observation alone).
        """
        looks = self._looks(name)
        measured = np.zeros(3)
        for k in range(looks):
            if k:
                self.robot.wait(float(self.e["held_look_dt"]))
            seen = self.perception.observe([name])[name]
            measured += (np.asarray(seen.pos, float) - self.robot.hand_pos) / looks
        creep, sigma = float(self.e["held_creep"]), self._sigma / math.sqrt(looks)
        w = creep ** 2 / (creep ** 2 + sigma ** 2) if creep > 0 else 0.0
        return (1.0 - w) * np.asarray(prior, float) + w * measured

    def _pick_opening(self, width: float) -> float:
        """Finger opening at a pick for a brick ``width`` across: room for the clearance and the perception error."""
        return min(self.robot.max_opening, width + 2 * (self.prof.gripper.clearance + float(self.e["pick_margin"])))

    def _centre(self, out: StepOutcome, step: PlanStep, local: str, above, pick_yaw: float) -> None:
        """Squeeze the brick across the grasp axis and let go: it slides to the hand's centre line, square to it.

        The grasp that follows centres it along the other axis, so the brick ends centred in the hand
        whatever the perception's planar and yaw errors (within ``pick_margin``): the hand knows where it is.
        """
        r, e, prof = self.robot, self.e, self.prof
        other = prof.brick_types[step.type].studs[{"x": 1, "y": 0}[local]] * prof.stud_pitch - prof.body_gap
        across = pick_yaw + 90.0
        self._enter(out, "centre")
        r.move_to(above, across, float(e["speed"]))
        r.open(self._pick_opening(other), float(e["grip_time"]))
        grip_z = above[2] - float(e["pregrasp_z"]) - prof.gripper.grip_depth  # the grasp's depth below the top
        r.move_to((above[0], above[1], grip_z), across, float(e["vertical_speed"]))
        # a light squeeze: sliding a brick on the plate takes a few tens of mN, and a full grip's elastic
        # energy kicks the brick aside as the pads let go
        r.grip(other, force=float(e["centre_force"]), seconds=float(e["grip_time"]))
        # let go without a kick: relax to just clear of the faces, rise out, then open (pads opened in
        # contact let go one after the other, and the second drags the brick 1-2 mm back off centre)
        r.open(other + 0.001, float(e["grip_time"]))
        # then clear of both faces before rising: an arm's hand drifts a fraction of a millimetre sideways as it
        # rises, and a pad still touching drags the brick along (measured on the Panda: 0.8 mm, tier1/task_006)
        r.open(self._pick_opening(other), float(e["grip_time"]))
        r.move_to(above, across, float(e["vertical_speed"]))
        r.move_to(above, pick_yaw, float(e["speed"]))

    @staticmethod
    def _press_record(why: str, at, through_grip: bool, force: float, seated: bool) -> dict[str, Any]:
        return {"why": why, "at": [round(float(v), 6) for v in at], "through_grip": through_grip,
                "force_n": round(float(force), 3), "seated": bool(seated)}

    def _lower_until_engaged(self, xy, seat_z: float) -> tuple[float, bool]:
        """Lower a held brick onto its studs until the wrist feels ``engage_force`` or the hand is at the seat.

        Returns:
            (peak push N, whether the hand reached the seat height).
        """
        r, e = self.robot, self.e
        dt = float(e["control_dt"])
        tare = float(r.wrench()[0][2])
        z = float(r.target[2])
        dz = float(e["vertical_speed"]) / 4 * dt
        peak = 0.0
        while z > seat_z:
            z = max(seat_z, z - dz)
            r.set_target((xy[0], xy[1], z))
            r.wait(dt)
            peak = max(peak, self._press_force(tare))
            if peak >= float(e["engage_force"]):
                break
        return peak, bool(r.hand_pos[2] - seat_z < float(e["seat_check_tol"]))

    def _errors(self, step: PlanStep) -> tuple[float, float, float, float]:
        o = self.seen[step.name]
        return pose_errors(step, o.pos, o.yaw, o.tilt, self.prof)

    def _within(self, exy: float, ez: float, eyaw: float, tilt: float) -> bool:
        t = self.tol
        return exy <= t.planar and abs(ez) <= t.seat_z and eyaw <= t.yaw and tilt <= t.tilt

    def _judge(self, out: StepOutcome, exy: float, ez: float, eyaw: float, tilt: float) -> None:
        """``placed`` iff the brick is within the scoring tolerances as observed; else say how it is off."""
        t = self.tol
        if self._within(exy, ez, eyaw, tilt):
            out.status = "placed"
        elif tilt > t.tilt:
            out.status, out.detail = "tilted", f"tilted {tilt:.1f} deg as observed"
        elif exy > t.planar or eyaw > t.yaw:
            out.status, out.detail = "misplaced", f"{exy * 1000:.1f} mm / {eyaw:.1f} deg off its target as observed"
        else:
            out.status = "not_seated"
            out.detail = (f"{ez * 1000:+.1f} mm from its seat as observed (resting on stud tops or on nothing: "
                          f"is what it rests on placed?)")

    def _record_moves(self, out: StepOutcome, name: str, before: dict[str, Observed]) -> None:
        """Which bricks placed before this step moved during it (observed), and which left their tolerances."""
        lim = self._moved_limit()
        for n, b in before.items():
            a = self.seen.get(n)
            if a is None:
                continue
            d = float(np.linalg.norm(a.pos - b.pos))
            if d > lim or a.tilt - b.tilt > float(self.e["straighten_tilt"]):
                out.moved[n] = {"mm": round(d * 1000, 3), "tilt_deg": round(a.tilt, 3)}
        for n in before:
            a = self.seen.get(n)
            if a is None or not self._within(*pose_errors(self.placed[n], a.pos, a.yaw, a.tilt, self.prof)):
                out.disturbed.append(n)
        if out.disturbed and out.status == "placed":
            out.detail = f"placed, but {', '.join(out.disturbed)} left its target as observed"

    def _support_shift(self, step: PlanStep) -> tuple[float, float]:
        """Mean planar offset (m) of the placed bricks the step's brick will rest on, as perceived, from their targets.

        The brick is aimed at its supporters' studs as they are perceived, not at their nominal
        places: a sagging cantilever sits a fraction of a millimetre off, and a brick aimed at the
        nominal pose then lands on the stud tops. Capped at ``support_shift_max``. With a noisy
        perception the supporters' averaged positions (:attr:`tracked`) are used, and a component
        within four standard errors of zero is taken as zero: the noise, not a sag (a sag is a
        fraction of a millimetre, and an aim 1.4 mm off lands on the stud tops: at three standard
        errors that happened once in 40 tasks at 1 mm noise, tier3/task_002).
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
        cap = float(self.e["support_shift_max"])
        return float(np.clip(sx, -cap, cap)), float(np.clip(sy, -cap, cap))

    def _placed_supporters(self, name: str) -> list[str]:
        """Placed bricks that brick ``name`` rests on in the target (none for a layer-0 or unknown brick)."""
        if name not in self._graph:
            return []
        return [u for u in self._graph.predecessors(name) if u in self.placed]

    def _tilted(self) -> list[str]:
        """Placed bricks perceived tilted more than ``straighten_tilt``, lowest first."""
        lim = float(self.e["straighten_tilt"])
        out = [n for n in self.placed if n in self.seen and self.seen[n].tilt > lim]
        return sorted(out, key=lambda n: self.placed[n].pos[2])

    def _support_point(self, name: str) -> tuple[float, float, float]:
        """Where to press a tilted brick down: over the studs of its rested part farthest from its centre
        (its centre when it rests fully), at the top face of the highest placed brick over that point."""
        prof, st = self.prof, self.placed[name]
        mine = set(cells(st, prof))
        if self._graph.nodes[name]["layer"] == 0:
            below = mine  # on the plate
        else:
            below = {c for u in self._placed_supporters(name) for c in cells(self.placed[u], prof)} & mine
        pts = np.array([cell_center(c, prof) for c in sorted(below or mine)])
        if len(below) < len(mine):
            # the rested part's studs farthest from the overhang: the longest lever against the tip
            d = np.round(np.linalg.norm(pts - np.asarray(st.pos[:2]), axis=1), 6)
            pts = pts[d == d.max()]
        x, y = (float(v) for v in pts.mean(axis=0))
        top = st.pos[2] + prof.layer_height
        for o in self.placed.values():
            r = footprint(o, prof)
            if o.pos[2] > st.pos[2] and r.xmin <= x <= r.xmax and r.ymin <= y <= r.ymax:
                top = max(top, o.pos[2] + prof.layer_height)
        return x, y, top

    def press_at(self, location) -> tuple[float, bool]:
        """Press down with closed fingers on the top face at ``location`` (x, y, top-face z), then lift.

        The fingertips come down (between the studs: the pads touch a brick's body, not its
        studs) until the wrist force says the top face is at ``z`` (see :meth:`_lower_until_seated`),
        at most ``press_depth`` below it.

        Returns:
            (peak press force N, seated).
        """
        r, e = self.robot, self.e
        x, y, z = (float(v) for v in location)
        r.close(float(e["grip_time"]))
        self.transit((x, y), None)
        r.move_to((x, y, z + self.prof.stud_height + 0.005), None, float(e["vertical_speed"]))
        force, seated = self._lower_until_seated((x, y), z, float(e["press_depth"]))
        self.transit((x, y), None)
        return force, seated

    def run_plan(self, plan: Plan, progress: Callable[[StepOutcome], None] | None = None) -> list[StepOutcome]:
        """Run every step of ``plan`` in order; then park the hand and let the scene settle."""
        outcomes = []
        for step in plan.steps:
            o = self.run_step(step)
            outcomes.append(o)
            if progress is not None:
                progress(o)
        self.park()
        return outcomes

    def park(self) -> None:
        """Open, rise clear of everything, move to the home pose, and wait ``settle_time``."""
        r, e = self.robot, self.e
        self._brick = ""
        self._enter(None, "park")
        r.open(None, float(e["grip_time"]))
        ap = self.prof.assembly_plate
        home = ((ap.xmin + ap.xmax) / 2 + 0.25, (ap.ymin + ap.ymax) / 2 - 0.2)
        self.transit(home, 0.0, self.transport_z() + 0.1)
        r.wait(float(e["settle_time"]))
