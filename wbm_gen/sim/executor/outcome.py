"""What happened to one plan step, as the robot perceived it."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np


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
        searches: Tries of the seat search (the held brick stalled on the stud tops and set down again aside).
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
    searches: int = 0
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


@dataclass
class Grasp:
    """A held brick: where it sits below the hand (m, at the pick's heading) and the turn to the place heading."""

    offset: np.ndarray
    turn: float


def press_record(why: str, at, through_grip: bool, force: float, seated: bool) -> dict[str, Any]:
    """One push applied, as :attr:`StepOutcome.presses` records it."""
    return {"why": why, "at": [round(float(v), 6) for v in at], "through_grip": through_grip,
            "force_n": round(float(force), 3), "seated": bool(seated)}
