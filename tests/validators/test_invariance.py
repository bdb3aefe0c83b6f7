"""Invariants of the validators over released tasks."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from wbm_gen.model import load_task, make_task
from wbm_gen.validators import validate_task


@settings(max_examples=40, deadline=None)
@given(st.integers(-3, 3), st.integers(-3, 3), st.sampled_from(["tier2/task_001.yaml", "tier3/task_079.yaml",
                                                                 "tier4/task_051.yaml", "tier4/task_100.yaml"]))
def test_findings_are_invariant_under_lattice_translation(dataset, profile, dx, dy, name):
    """Shifting a whole target by whole studs changes no finding of the translation-invariant checks."""
    task = load_task(dataset / "benchmark_tasks" / name)
    moved = make_task([b.moved(dx * 0.016, dy * 0.016) for b in task.blocks])
    keep = {"connectivity", "overlap", "support", "gripper_access"}

    def sig(t):
        return sorted((f.check, f.bricks, f.value) for f in validate_task(t, profile) if f.check in keep)

    assert sig(moved) == sig(make_task(task.blocks))


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(["tier1/task_003.yaml", "tier3/task_079.yaml", "tier4/task_051.yaml", "tier4/task_042.yaml"]),
       st.randoms(use_true_random=False))
def test_findings_do_not_depend_on_brick_order(dataset, profile, name, rnd):
    task = load_task(dataset / "ground_truth" / name)
    blocks = list(task.blocks)
    rnd.shuffle(blocks)
    shuffled = make_task(blocks, task.initial_blocks)

    def sig(t):
        return sorted((f.check, tuple(sorted(f.bricks)), f.value) for f in validate_task(t, profile)
                      if f.check != "scene_goal")

    assert sig(shuffled) == sig(make_task(task.blocks, task.initial_blocks))
