"""Seating a brick: lowering until the wrist says the studs are home, pressing with closed fingers, and the seat
search for a brick stalled on the stud tops (the :class:`~.process.Executor`'s pressing, as a mixin)."""

from __future__ import annotations

from typing import Any, Generator

from ...model.plan import PlanStep
from ..control.commands import Close, Move, Observe, SetTarget, Wait
from . import geometry as geo
from .outcome import StepOutcome

#: A search try's press has stalled when, pushing, the hand went down less than this (m) over this many control
#: ticks: a brick entering its studs goes down as the push grows, one on the stud tops stays.
STALL_DROP, STALL_TICKS = 0.0002, 3
Process = Generator[Any, Any, Any]


class Seating:
    """The executor's presses (mixed into :class:`~.process.Executor`, whose robot state, parameters, profile,
    targets and placed bricks they use)."""

    def _lower_until_seated(self, xy, seat_z: float, depth: float, stall_force: float | None = None) -> Process:
        """Lower the hand at a quarter of the vertical speed until the wrist force says the studs are home.

        Seated means the push from below reached ``seat_force`` while the hand is within ``seat_check_tol`` of
        ``seat_z`` (its height with the brick seated): the brick bottomed out on its studs. A push at a higher
        hand (a brick on stud tops) is not a seat: the press goes on, at most ``depth`` below ``seat_z``, and
        never past ``press_force_max`` (a brick that will not go in is not forced: pushed harder it slips in the
        grip or flies off). Stopping at the seat keeps the force at what seating needs: a press held deeper
        pushes on the structure below, and a cantilever under it tilts. The force is read once per control tick.
        With ``stall_force`` (a search's try), a push of that much with the brick not yet among the studs (the
        hand more than a stud height less ``search_high`` above the seat) and not going down (:data:`STALL_DROP`
        over :data:`STALL_TICKS` ticks) ends the press: the next try moves aside instead of pushing on.

        Returns (from the generator):
            (peak press force N, seated).
        """
        r, e = self.robot, self.e
        tare = float(r.force[2])
        z = float(r.target[2])
        z_min = seat_z - depth
        dz = e.vertical_speed / 4 * r.dt
        peak, seated = 0.0, False
        heights: list[float] = []
        while z > z_min:
            z = max(z_min, z - dz)
            yield SetTarget((xy[0], xy[1], z))
            yield Wait(r.dt)
            f = self.robot.push_since(tare)
            peak = max(peak, f)
            heights.append(float(r.hand_pos[2]))
            if f >= e.seat_force and r.hand_pos[2] - seat_z < e.seat_check_tol:
                seated = True
                break
            if f >= e.press_force_max:
                break
            # stalled: pushing, still on the stud tops, and not going down (a brick entering its studs does)
            if (stall_force is not None and f >= stall_force and self._on_stud_tops(seat_z)
                    and len(heights) > STALL_TICKS and heights[-1 - STALL_TICKS] - heights[-1] < STALL_DROP):
                return peak, False
        yield Wait(e.press_time)
        return max(peak, self.robot.push_since(tare)), seated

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
            peak = max(peak, self.robot.push_since(tare))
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

    def _on_stud_tops(self, seat_z: float) -> bool:
        """Whether the held brick has not gone in among the studs: the hand is higher above its seat height
        ``seat_z`` than a stud's height less ``search_high`` (a brick pressed in is lower, even if not home)."""
        return float(self.robot.hand_pos[2]) - seat_z > self.prof.stud_height - self.e.search_high

    def _search_seat(self, out: StepOutcome, step: PlanStep, xy, seat_z: float, through_grip: bool) -> Process:
        """A held brick stalled on the stud tops: lift it clear, look how deep it sits in the grip, shift it
        ``search_step`` along each grid axis, then diagonally, and set it down again, until it drops onto its
        studs (a peg-in-hole search).

        A perception bias does not average away, so the aim can be a millimetre or two off; the stud chamfers
        centre a brick that comes down within about a millimetre of its seat. A press on the stud tops can push
        the brick up the grip (3-4 mm at 30 N), so the hand's height at the seat is taken again from a look at
        the brick (its height, not its planar place, is what the look adds). Each try is a light press that stops
        at ``engage_force`` while the brick is still on the stud tops.

        Returns (from the generator):
            ((hand x, y), peak force N, seated, the hand's seat height) of the try that seated, or None when none
            did (the brick set back on the stud tops at the first aim, for the press after the release).
        """
        e, r = self.e, self.robot
        clear_z = seat_z + self.prof.stud_height + 0.002
        yield from self._enter(out, "search")
        yield Move((float(r.target[0]), float(r.target[1]), clear_z + 0.004), None, e.vertical_speed)
        seen = (yield Observe([step.name])).get(step.name)
        if seen is not None:
            seat_z = float(step.pos[2]) - (float(seen.pos[2]) - float(r.hand_pos[2]))
            clear_z = seat_z + self.prof.stud_height + 0.002
        target = self._targets.get(step.name)
        placed = list(self.placed.values())
        push, _ = geo.neighbours(target, placed, self.prof) if target else ([0.0, 0.0], False)
        between = geo.between_axes(target, placed, self.prof) if target else (False, False)
        tries = geo.search_tries(push, between, e.search_step, e.search_fine, e.search_tries)
        for dx, dy in tries:
            here = (xy[0] + dx, xy[1] + dy)
            yield Move((float(r.target[0]), float(r.target[1]), clear_z), None, e.vertical_speed)
            yield Move((*here, clear_z), None, e.vertical_speed)
            # lowered from just clear of the stud tops by the press loop itself, which stops at the first push
            if through_grip:
                force, seated = yield from self._lower_until_seated(here, seat_z, e.press_depth, e.engage_force)
            else:
                force, seated = yield from self._lower_until_engaged(here, seat_z)
            out.searches += 1
            # among its studs: the search is done (a press that stopped short of home is finished by the re-press)
            if seated or not self._on_stud_tops(seat_z):
                return here, force, seated, seat_z
        yield Move((float(r.target[0]), float(r.target[1]), clear_z), None, e.vertical_speed)
        yield Move((*xy, clear_z), None, e.vertical_speed)
        yield from self._lower_until_engaged(xy, seat_z)
        return None
