"""One task's run record: what ran, how each step went, the score, the events; and the run statuses."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..executor.outcome import StepOutcome
from ..robots import DEFAULT
from ..sensors.perception import ORACLE

RAN, INFEASIBLE, ERROR = "ran", "infeasible", "error"
#: The robot a run drives unless told.
ROBOT = DEFAULT


@dataclass
class RunRecord:
    """One task's run.

    Attributes:
        task: Task key (``tierN/task_NNN``).
        tier: Tier number, or None.
        path: Task file.
        status: ``ran`` | ``infeasible`` (certified infeasible: reported, not run) | ``error``.
        plan_source: ``solved`` or the plan file used.
        steps: Per-step outcomes.
        sim_s: Simulated time (s).
        wall_s: Wall time of the whole task (s).
        planning_s: Planning time (s): the solve, or the plan file's ``planning_ms``; None when the
            plan file records none (``wbm-gen generate`` leaves it out so its files are reproducible).
        final_state: Final-state file written, if any.
        score: The scorer's ``TaskScore`` as a dict, when scored.
        images: Pictures written.
        error: What went wrong, for ``error`` / ``infeasible``.
        robot: The robot that ran it (``hand``: the mocap-driven idealised hand; ``panda``: the Franka Panda arm).
        perception: Where the executor's brick poses came from: ``name`` (``oracle`` | ``noisy``),
            ``pose_noise_mm``, ``yaw_noise_deg``, ``seed`` and a ``note``.
        physics_warnings: MuJoCo warnings raised during the run (name -> count), e.g. ``bad_qacc``
            when the physics diverged and MuJoCo reset the state.
        events: What the runner's monitor saw (see :mod:`.events`): fast bricks, bricks off the table, robot
            contacts with a brick the executor's state does not handle, the arm controller's missed goals,
            joint-limit hits and cut-back steps, MuJoCo warnings; the limits report's ``limit_exceeded`` crossings.
        presses: The robot's true push on the brick each pressing state pressed (:class:`.events.Press` as
            dicts: ``state``, ``brick``, ``t0``, ``t1``, peak ``force_n``, ``t_peak``, ``checks``), in order.
        limits: The limits report of an arm with joints (:meth:`.limits.LimitsMonitor.report`: per joint the peak
            velocity, acceleration, jerk, motor torque with gravity, torque rate and their ratios to a real Franka's
            limits, the Cartesian ones, the grasp force), or None (the idealised hand).

    ``to_dict()`` adds ``triage``: for a run that did not succeed, ``{"class": planner|physics|control|executor,
    "why": ...}`` (:func:`.triage.triage`), else None.
    """

    task: str
    tier: int | None
    path: str
    status: str
    plan_source: str = ""
    steps: list[StepOutcome] = field(default_factory=list)
    sim_s: float = 0.0
    wall_s: float = 0.0
    planning_s: float | None = 0.0
    final_state: str | None = None
    score: dict[str, Any] | None = None
    images: list[str] = field(default_factory=list)
    error: str | None = None
    robot: str = ROBOT
    perception: dict[str, Any] = field(default_factory=lambda: {"name": ORACLE})
    physics_warnings: dict[str, int] = field(default_factory=dict)
    events: list[dict[str, Any]] = field(default_factory=list)
    presses: list[dict[str, Any]] = field(default_factory=list)
    limits: dict[str, Any] | None = None

    def first_failed_step(self) -> StepOutcome | None:
        """The first step whose brick was not placed, or that knocked a placed brick out of tolerance."""
        return next((s for s in self.steps if not s.ok), None)

    def to_dict(self) -> dict[str, Any]:
        from .triage import triage

        d = self._fields()
        t = triage(d)
        d["triage"] = None if t is None else {"class": t[0], "why": t[1]}
        return d

    def _fields(self) -> dict[str, Any]:
        return {"task": self.task, "tier": self.tier, "path": self.path, "status": self.status,
                "plan_source": self.plan_source, "robot": self.robot, "perception": self.perception,
                "sim_s": round(self.sim_s, 3), "wall_s": round(self.wall_s, 3),
                "planning_s": None if self.planning_s is None else round(self.planning_s, 6), "real_time_factor":
                    round(self.sim_s / self.wall_s, 2) if self.wall_s else None,
                "steps": [s.to_dict() for s in self.steps], "final_state": self.final_state,
                "score": self.score, "images": self.images, "error": self.error,
                "physics_warnings": self.physics_warnings, "events": self.events,
                "presses": self.presses, "limits": self.limits}
