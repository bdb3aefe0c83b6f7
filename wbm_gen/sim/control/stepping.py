"""What every 20 Hz controller shares: one tick is an action applied, then a control period of physics steps."""

from __future__ import annotations

from typing import Sequence

from ...model.errors import UsageError


class Stepping:
    """A controller's ticks; it provides ``apply(action)``, ``substep()``, ``substeps``, ``_phase`` and
    ``_step_physics`` (advances the physics one timestep, or None when it cannot)."""

    def run(self, n: int) -> None:
        """Advance ``n`` physics steps under the current command."""
        if self._step_physics is None:
            raise UsageError("this controller was made without step_physics: it cannot advance the physics")
        for _ in range(n):
            self.substep()
            self._step_physics()

    def step(self, action: Sequence[float]) -> list:
        """One control tick: :meth:`apply` the action, then run the physics for one control period; its events."""
        out = self.apply(action)
        self._phase = 0
        self.run(self.substeps)
        return out
