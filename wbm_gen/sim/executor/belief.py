"""What the executor believes about the structure, and the decisions it makes from that belief (no commands)."""

from __future__ import annotations

import math

import numpy as np

from ...model.graph import assembly_graph
from ...model.grasp import closing_axis_local, hand_yaw
from ...model.plan import PlanStep
from ...model.profile import WorkspaceProfile
from ...model.task import Brick, Task
from ...scoring.tolerances import load_tolerances
from ..sensors.perception import AssumedNoise, Observed
from ..world.params import ExecutorParams, SimParams
from . import geometry as geo
from .outcome import StepOutcome


class Belief:
    """The placed bricks (by plan), the latest observations, and placed bricks' tracked positions.

    Args:
        task: The task (its target).
        profile: Workspace profile.
        params: Simulation parameters (the ``executor`` section).
        noise: The perception errors assumed (:class:`AssumedNoise`; zero: exact looks): a setting
            (``executor.assumed_pose_bias`` / ``assumed_pose_jitter``), never the perception's true ones.
    """

    def __init__(self, task: Task, profile: WorkspaceProfile, params: SimParams,
                 noise: AssumedNoise = AssumedNoise()):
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
        self.noise = AssumedNoise(*noise)

    def take(self, seen: dict[str, Observed]) -> None:
        """A new observation of every brick in view (kept as :attr:`seen`; placed bricks also in :attr:`tracked`)."""
        self.seen = seen
        lim = geo.moved_limit(self.noise, self.e.moved_tol)
        for n in self.placed:
            o = seen.get(n)
            if o is not None:
                self.tracked[n] = geo.tracked_update(self.tracked, n, np.asarray(o.pos[:2], float), lim)

    def transport_z(self) -> float:
        """Hand height for horizontal moves: the tallest perceived structure, plus a held brick, plus ``clearance_z``."""
        return geo.top_of_structure(self.seen.values(), self.prof) + self.e.clearance_z + self.prof.layer_height

    def _closing(self, step: PlanStep) -> tuple[str, float, float]:
        """(the brick-local axis the fingers close on, the brick's width across it m, the hand's yaw at the place)."""
        prof = self.prof
        # the brick-local axis the fingers close on is the one that lies along the grasp axis at the target
        local = closing_axis_local(step.grasp.axis, step.rotation[2])
        nominal = prof.brick_types[step.type].studs[{"x": 0, "y": 1}[local]] * prof.stud_pitch - prof.body_gap
        return local, nominal, hand_yaw(step.grasp.axis)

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
        c = min(self.e.neighbour_clearance, 2.0 * geo.held_sigma(self.noise, self.e.held_creep, self._looks(name)))
        return tuple(c * float(np.clip(v, -1.0, 1.0)) for v in push)

    def _looks(self, name: str) -> int:
        """Looks at the held brick above its target: as many as still shrink the error (:func:`.geometry.useful_looks`:
        one with exact looks or when the assumed bias dominates), at most ``held_looks``, or ``held_looks_between``
        for a brick that goes between placed neighbours (no side to aim away from: the body gap alone, 0.1 mm each
        side)."""
        target = self._targets.get(name)
        between = (not self.noise.exact and target is not None
                   and geo.neighbours(target, self.placed.values(), self.prof)[1])
        return geo.useful_looks(self.noise, self.e.held_looks_between if between else self.e.held_looks)

    def _errors(self, step: PlanStep) -> tuple[float, float, float, float]:
        """The step's brick's (planar, height, yaw, tilt) errors as observed; a brick the perception did not see
        (hidden) is taken as where the plan put it (nothing to correct from)."""
        o = self.seen.get(step.name)
        if o is None:
            return 0.0, 0.0, 0.0, 0.0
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
        lim = geo.moved_limit(self.noise, self.e.moved_tol)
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
        three standard errors that happened once in 40 tasks at 1 mm noise, tier3/task_002). A bias does not
        average away: with the assumed 1 mm bias no shift is ever significant, and the seat search finds the studs.
        """
        names = [n for n in self._placed_supporters(step.name) if n in self.seen]
        if not names:
            return 0.0, 0.0
        if not self.noise.exact:
            shifts = [self.tracked[n][0] - np.asarray(self.placed[n].pos[:2]) for n in names]
            # the mean of k tracked means, each of n_i looks sharing a bias: sqrt(sum(b^2 + j^2 / n_i)) / k
            b, j = self.noise
            se = math.sqrt(sum(b * b + j * j / self.tracked[n][1] for n in names)) / len(names)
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

    def pick_opening(self, max_opening: float, width: float) -> float:
        """Finger opening at a pick for a brick ``width`` across: room for the clearance and the perception error."""
        return min(max_opening, width + 2 * (self.prof.gripper.clearance + self.e.pick_margin))
