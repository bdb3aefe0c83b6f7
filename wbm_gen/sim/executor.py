"""Plan executor: the paper's per-step state machine on the mocap gripper, with per-step outcome records.

States per plan step: ``pregrasp`` (move above the brick) -> ``open`` ->
``descend`` -> ``grasp`` -> ``lift`` (a failed grasp is retried) ->
``move`` (to above the target, aimed at where the bricks it rests on actually
are) -> ``press`` (descend, pressing only until the brick is seated) -> ``release``; if the brick is left above its seat, a
``repress`` with closed fingers at the plan's press location follows, and any
placed brick found tilted (a cantilever tipped by the press) gets a
``straighten`` press over the studs it rests on. Pick poses come from the
simulator's ground truth (oracle perception).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any, Callable

import numpy as np

from ..model.geometry import cell_center, cells, footprint, quarter_turns
from ..model.graph import assembly_graph
from ..model.plan import Plan, PlanStep
from ..model.rotation import rotate_xy, tilt_of_quat, yaw_of_quat
from ..model.task import Brick
from .gripper import GripperControl
from .scene import Scene

PERCEPTION = "oracle: pick poses read from the simulator's ground-truth brick poses"


def _wrap(a: float, period: float = 360.0) -> float:
    """``a`` wrapped into (-period/2, period/2]."""
    a = (a + period / 2) % period - period / 2
    return a if a != -period / 2 else period / 2


@dataclass
class StepOutcome:
    """What happened to one plan step.

    Attributes:
        step: 1-based plan step.
        name: Brick name.
        status: ``placed`` | ``not_seated`` | ``misplaced`` | ``grasp_failed`` | ``missing``.
        attempts: Grasp attempts made.
        states: The states run, in order.
        error_xy: Planar distance of the brick from its target after the step (m), if placed.
        error_z: Height of the brick above its target (m), if placed.
        error_yaw: Yaw error (deg, modulo the brick's symmetry), if placed.
        repressed: Whether a press with closed fingers at the press location was needed.
        straightened: Placed bricks found tilted after the step and pressed back down where they rest.
        sim_time: Simulated time at the end of the step (s).
        detail: One line on what went wrong, if anything.
    """

    step: int
    name: str
    status: str
    attempts: int = 0
    states: list[str] = field(default_factory=list)
    error_xy: float | None = None
    error_z: float | None = None
    error_yaw: float | None = None
    repressed: bool = False
    straightened: list[str] = field(default_factory=list)
    sim_time: float = 0.0
    detail: str = ""

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        for k in ("error_xy", "error_z", "error_yaw", "sim_time"):
            if d[k] is not None:
                d[k] = round(d[k], 6)
        return d


class Executor:
    """Runs plan steps on a scene whose bricks start on the pick plates.

    Args:
        scene: A scene built with ``spawn='initial'``.
        on_step: Called after every physics step.
    """

    def __init__(self, scene: Scene, on_step: Callable[[], None] | None = None):
        self.scene = scene
        self.gripper = GripperControl(scene, on_step)
        self.e = scene.params.executor
        self.prof = scene.profile
        self.sym = {name: (90.0 if bt.studs[0] == bt.studs[1] else 180.0)
                    for name, bt in self.prof.brick_types.items()}
        self._targets = {b.name: b for b in scene.task.blocks}
        self._graph = assembly_graph(scene.task, self.prof)  # edge u -> v: v rests on u
        #: Target bricks of the steps run so far, by name (what the executor believes is placed).
        self.placed: dict[str, Brick] = {}

    # ----------------------------------------------------------------- helpers
    def _top_of_world(self) -> float:
        """Highest brick top face now (m)."""
        return max(float(self.scene.data.xpos[b][2]) for b in self.scene.bricks.values()) + self.prof.layer_height

    def _transport_z(self) -> float:
        """Hand height for moves: everything clears by ``clearance_z`` under the carried brick."""
        return self._top_of_world() + float(self.e["clearance_z"]) + self.prof.layer_height

    def errors(self, step: PlanStep) -> tuple[float, float, float]:
        """(planar m, height m, yaw deg modulo symmetry) of the step's brick against its target."""
        pos, q = self.scene.brick_pose(step.name)
        exy = float(math.hypot(pos[0] - step.pos[0], pos[1] - step.pos[1]))
        ez = float(pos[2] - step.pos[2])
        eyaw = abs(_wrap(yaw_of_quat(q) - step.rotation[2], self.sym.get(step.type, 360.0)))
        return exy, ez, eyaw

    # -------------------------------------------------------------------- step
    def run_step(self, step: PlanStep) -> StepOutcome:
        """Pick the step's brick, place and press it at its target; record what happened."""
        sc, g, e, prof = self.scene, self.gripper, self.e, self.prof
        out = StepOutcome(step.step, step.name, "grasp_failed")
        if step.name not in sc.bricks:
            out.status, out.detail = "missing", f"no brick named {step.name!r} in the pick area"
            return out
        H = prof.layer_height
        grip_depth = prof.gripper.grip_depth
        opening = min(g.max_opening, float(step.grasp.opening))
        target_hand_yaw = 0.0 if step.grasp.axis == "x" else 90.0
        # the brick-local axis the fingers close on is the one that lies along the grasp axis at the target
        local = ("x" if step.grasp.axis == "x" else "y") if quarter_turns(step.rotation[2]) % 2 == 0 else \
            ("y" if step.grasp.axis == "x" else "x")
        width_local = {"x": 0, "y": 1}[local]
        held_offset = None
        for attempt in range(1, int(e["retries"]) + 2):
            out.attempts = attempt
            pos, q = sc.brick_pose(step.name)  # oracle perception
            yaw_i = yaw_of_quat(q)
            pick_yaw = yaw_i + (0.0 if local == "x" else 90.0)
            # the hand is symmetric under a half turn: take the pick yaw that turns least on the way
            turn = _wrap(target_hand_yaw - pick_yaw, 180.0)
            pick_yaw = target_hand_yaw - turn
            top = float(pos[2]) + H
            zt = self._transport_z()
            out.states.append("pregrasp")
            g.move_to((pos[0], pos[1], max(zt, top + float(e["pregrasp_z"]))), pick_yaw, float(e["speed"]))
            g.move_to((pos[0], pos[1], top + float(e["pregrasp_z"])), pick_yaw, float(e["vertical_speed"]))
            out.states.append("open")
            g.open(opening, float(e["grip_time"]))
            out.states.append("descend")
            g.move_to((pos[0], pos[1], top - grip_depth), pick_yaw, float(e["vertical_speed"]))
            out.states.append("grasp")
            nominal = prof.brick_types[step.type].studs[width_local] * prof.stud_pitch - prof.body_gap
            width = g.grip(nominal, seconds=float(e["grip_time"]))
            out.states.append("lift")
            hz0 = g.hand_pos[2]
            bz0 = sc.brick_pose(step.name)[0][2]
            g.move_to((pos[0], pos[1], top - grip_depth + float(e["grasp_check_lift"])), None,
                      float(e["vertical_speed"]))
            rose = (sc.brick_pose(step.name)[0][2] - bz0) - (g.hand_pos[2] - hz0)
            if abs(width - nominal) < 0.003 and abs(rose) < float(e["grasp_check_tol"]):
                held_offset = sc.brick_pose(step.name)[0] - g.hand_pos
                break
            out.detail = (f"grasp attempt {attempt} failed: fingers at {width * 1000:.1f} mm for a "
                          f"{nominal * 1000:.1f} mm brick, brick lagged {abs(rose) * 1000:.1f} mm")
            g.open(opening, float(e["grip_time"]))
            g.move_to((pos[0], pos[1], top + float(e["pregrasp_z"])), None, float(e["vertical_speed"]))
        if held_offset is None:
            out.sim_time = sc.time
            return out
        out.detail = ""
        zt = self._transport_z()
        g.move_to((*g.target[:2], zt), None, float(e["speed"]))
        # the grasp offset measured at pick time (oracle) turns with the hand
        off = np.array([*rotate_xy(held_offset[0], held_offset[1], turn), held_offset[2]])
        sx, sy = self._support_shift(step)
        hx, hy = step.pos[0] + sx - off[0], step.pos[1] + sy - off[1]
        seat_hand_z = step.pos[2] - off[2]
        out.states.append("move")
        g.move_to((hx, hy, zt), target_hand_yaw, float(e["speed"]))
        g.move_to((hx, hy, seat_hand_z + 0.03), target_hand_yaw, float(e["speed"]))
        g.move_to((hx, hy, seat_hand_z + 0.01), target_hand_yaw, float(e["vertical_speed"]))
        out.states.append("press")
        g.move_to((hx, hy, seat_hand_z + 0.002), None, float(e["vertical_speed"]) / 4, max_settle=0.0)
        self._press_until_seated(step, (hx, hy), seat_hand_z)
        out.states.append("release")
        g.open(opening, float(e["grip_time"]))
        g.move_to((hx, hy, seat_hand_z + 0.02), None, float(e["vertical_speed"]))
        exy, ez, eyaw = self.errors(step)
        if ez > float(e["seated_tol"]):
            out.states.append("repress")
            out.repressed = True
            self.press_at(step.press_location)
            exy, ez, eyaw = self.errors(step)
        if step.name in self._targets:
            self.placed[step.name] = self._targets[step.name]
        for _ in range(int(e["straighten_rounds"])):
            tilted = self._tilted()
            if not tilted:
                break
            # seating a brick on a cantilever can tip the cantilever: press it back down where it rests
            out.states.append("straighten")
            out.straightened += [n for n in tilted if n not in out.straightened]
            for name in tilted:
                self.press_at(self._support_point(name))
            exy, ez, eyaw = self.errors(step)
        out.error_xy, out.error_z, out.error_yaw = exy, ez, eyaw
        tol = prof.stud_pitch / 4
        if exy > tol or eyaw > 8.0:
            out.status, out.detail = "misplaced", f"{exy * 1000:.1f} mm / {eyaw:.1f} deg off its target"
        elif abs(ez) > float(e["seated_tol"]) * 2:
            out.status = "not_seated"
            out.detail = (f"{ez * 1000:+.1f} mm from its seat (resting on stud tops or on nothing: "
                          f"is what it rests on placed?)")
        else:
            out.status = "placed"
        out.sim_time = sc.time
        return out

    def _support_shift(self, step: PlanStep) -> tuple[float, float]:
        """Mean planar offset (m) of the placed bricks the step's brick will rest on, from their targets.

        The brick is aimed at its supporters' studs as they are (oracle perception of the
        supporters), not at their nominal places: a sagging cantilever sits a fraction of a
        millimetre off, and a brick aimed at the nominal pose then lands on the stud tops.
        """
        shifts = [self.scene.brick_pose(n)[0][:2] - np.asarray(self.placed[n].pos[:2])
                  for n in self._placed_supporters(step.name)]
        if not shifts:
            return 0.0, 0.0
        sx, sy = np.mean(shifts, axis=0)
        cap = float(self.e["support_shift_max"])
        return float(np.clip(sx, -cap, cap)), float(np.clip(sy, -cap, cap))

    def _placed_supporters(self, name: str) -> list[str]:
        """Placed bricks that brick ``name`` rests on in the target (none for a layer-0 or unknown brick)."""
        if name not in self._graph:
            return []
        return [u for u in self._graph.predecessors(name) if u in self.placed]

    def _press_until_seated(self, step: PlanStep, xy, seat_hand_z: float) -> None:
        """Lower the held brick at a quarter of the vertical speed until it is seated, at most ``press_depth`` deep.

        Stopping at the seat keeps the press force at what seating needs: a press held
        deeper pushes on the structure below, and a cantilever under it tilts.
        """
        g, e, sc = self.gripper, self.e, self.scene
        dt = sc.model.opt.timestep
        tol = float(e["seat_check_tol"])
        z = float(g.target[2])
        z_min = seat_hand_z - float(e["press_depth"])
        dz = float(e["vertical_speed"]) / 4 * dt * 5
        while z > z_min:
            z = max(z_min, z - dz)
            g.set_target((xy[0], xy[1], z))
            g.wait(5 * dt)
            if sc.brick_pose(step.name)[0][2] - step.pos[2] < tol:
                break
        g.wait(float(e["press_time"]))

    def tilt(self, name: str) -> float:
        """Tilt of a brick's up axis from vertical (deg)."""
        return tilt_of_quat(self.scene.brick_pose(name)[1])

    def _tilted(self) -> list[str]:
        """Placed bricks tilted more than ``straighten_tilt``, lowest first."""
        lim = float(self.e["straighten_tilt"])
        out = [n for n in self.placed if self.tilt(n) > lim]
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

    def press_at(self, location) -> None:
        """Press down with closed fingers on the stud tops at ``location`` (x, y, top-face z), then lift."""
        g, e = self.gripper, self.e
        x, y, z = location
        stud_top = z + self.prof.stud_height
        g.close(float(e["grip_time"]))
        g.move_to((x, y, self._transport_z()), None, float(e["speed"]))
        g.move_to((x, y, stud_top + 0.005), None, float(e["vertical_speed"]))
        g.move_to((x, y, stud_top - float(e["press_depth"])), None, float(e["vertical_speed"]) / 4, max_settle=0.0)
        g.wait(float(e["press_time"]))
        g.move_to((x, y, self._transport_z()), None, float(e["speed"]))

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
        """Open, lift clear of everything, move to the home pose, and simulate ``settle_time``."""
        g, e = self.gripper, self.e
        g.open(None, float(e["grip_time"]))
        p = g.target
        g.move_to((p[0], p[1], self._transport_z()), None, float(e["speed"]))
        ap = self.prof.assembly_plate
        g.move_to(((ap.xmin + ap.xmax) / 2 + 0.25, (ap.ymin + ap.ymax) / 2 - 0.2, self._transport_z() + 0.1), 0.0,
                  float(e["speed"]))
        g.wait(float(e["settle_time"]))
