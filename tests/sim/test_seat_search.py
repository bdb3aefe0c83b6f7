"""The seat search: a held brick that stalls on the stud tops is lifted, shifted a search step and set down again,
until it drops onto its studs; a bias in the look at the held brick is what puts it there."""

from __future__ import annotations

import numpy as np

from wbm_gen.sim import load_sim_params, run_task, with_overrides
from wbm_gen.sim.sensors import perception as per

#: The look at a held brick reports it 2 mm further along +x in the hand than it is: an executor that trusts its
#: looks (assumed exact) sets it down 2 mm off, beyond the ~1 mm the stud chamfers centre.
OFFSET_M = 0.002


class HeldBiased(per.Perception):
    """Exact poses, except a held brick's: 2 mm off along x (a wrist camera's bias)."""

    def _estimate(self, names):
        out = super()._estimate(names)
        held = set(self._scene.held_bricks())
        return {n: o._replace(pos=o.pos + np.array([OFFSET_M, 0.0, 0.0])) if n in held else o for n, o in out.items()}


def _run(gt, monkeypatch, tries: int):
    monkeypatch.setattr(per, "make_perception", lambda spec, scene, seed=None: HeldBiased(scene))
    prm = with_overrides(load_sim_params(), {"executor": {"search_tries": tries}})
    return run_task(gt(1, "task_001"), robot="hand", params=prm, assumed=(0.0, 0.0))


def test_without_the_search_a_brick_set_down_2_mm_off_stays_on_the_stud_tops(gt, monkeypatch):
    rec = _run(gt, monkeypatch, tries=0)
    assert not rec.score["success"]
    assert rec.steps[0].status == "not_seated" and all(s.searches == 0 for s in rec.steps)
    assert not any(s.status == "placed" for s in rec.steps)


def test_the_search_finds_the_studs_one_step_aside(gt, monkeypatch):
    rec = _run(gt, monkeypatch, tries=int(load_sim_params().executor["search_tries"]))
    assert rec.score["success"] and all(s.status == "placed" for s in rec.steps)
    step_m = float(load_sim_params().executor["search_step"])
    for s in rec.steps:
        # the first try, +x by one step, took the brick from 2 mm to 0.8 mm off: within the chamfers' reach
        assert s.searches == 1 and "search" in s.states
        assert s.truth["within_tolerance"]
        assert s.truth["error_xy"] < OFFSET_M - step_m + 0.0005
    # the events monitor counts the search as a press of the held brick, not a stray contact
    assert not [e for e in rec.events if e["kind"] == "hand_contact"]
