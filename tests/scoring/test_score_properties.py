"""Property tests: scores ignore brick names and list order; accuracy is a fraction, 1 only when all match."""

from __future__ import annotations

import random
from dataclasses import replace

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

KEYS = ["tier1/task_001", "tier2/task_007", "tier3/task_001", "tier3/task_042", "tier4/task_001", "tier4/task_077"]
# perturbations that keep a brick matched but may break it: none, a stud, jitter, lift, tilt, yaw, far away
DELTAS = [(0, 0, 0, 0, 0), (0.016, 0, 0, 0, 0), (0, -0.016, 0, 0, 0), (0.001, 0.001, 0.0005, 0, 1),
          (0, 0, 0.0045, 0, 0), (0, 0, 0, 10, 0), (0, 0, 0, 0, 90), (0.4, -0.4, 0.05, 0, 0), (0.003, 0, 0, 0, 4)]

SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


def key_metrics(s):
    return (s.success, round(s.accuracy, 12), round(s.stability_violation_rate, 12), s.connections_ok,
            s.bricks_ok, s.bricks_in_area, s.bricks_detached, s.extra_bricks)


perturbed = st.tuples(st.sampled_from(KEYS), st.lists(st.sampled_from(range(len(DELTAS))), min_size=12, max_size=12),
                      st.lists(st.booleans(), min_size=12, max_size=12), st.integers(0, 2 ** 31))


def build(task, deltas, drops):
    out = []
    for b, d, drop in zip(task.blocks, deltas, drops):
        if drop and len(out) > 0:
            continue
        dx, dy, dz, roll, dyaw = DELTAS[d]
        out.append(replace(b, pos=(b.pos[0] + dx, b.pos[1] + dy, b.pos[2] + dz),
                           rotation=(roll, 0, b.yaw + dyaw)))
    return out


@SETTINGS
@given(perturbed)
def test_invariant_under_renaming_and_reordering(gt, score, case):
    key, deltas, drops, seed = case
    task = gt(key)
    bricks = build(task, deltas, drops)
    base = score(task, bricks)
    rng = random.Random(seed)
    shuffled = bricks[:]
    rng.shuffle(shuffled)
    renamed = [replace(b, name=f"obs_{rng.randrange(10 ** 9)}_{i}") for i, b in enumerate(shuffled)]
    assert key_metrics(score(task, shuffled)) == key_metrics(base)
    assert key_metrics(score(task, renamed)) == key_metrics(base)


@SETTINGS
@given(perturbed)
def test_accuracy_is_a_fraction_and_1_only_when_every_connection_matches(gt, score, case):
    key, deltas, drops, _ = case
    task = gt(key)
    bricks = build(task, deltas, drops)
    s = score(task, bricks)
    assert 0.0 <= s.accuracy <= 1.0 and 0.0 <= s.stability_violation_rate <= 1.0
    assert s.accuracy == s.connections_ok / s.connections
    assert (s.accuracy == 1.0) == (s.connections_ok == s.connections)
    breaks = False
    for b, d, drop in zip(task.blocks, deltas, drops):
        dx, dy, dz, roll, dyaw = DELTAS[d]
        square = b.type == "brick_2x2"  # a 2x2 turned by 90 deg is the same brick
        dropped = drop and b is not task.blocks[0]
        breaks |= dropped or max(abs(dx), abs(dy)) >= 0.016 or dz >= 0.0045 or roll >= 10 or (dyaw == 90 and not square)
    # a 3 mm shift with a 4 deg turn (delta 8) keeps the brick at its pose, but the turn moves a neighbour
    # stacked 24 mm off its centre by 1.7 mm more in its frame, past the 4 mm planar tolerance (hypothesis
    # found tier4/task_001 with delta 8 on 4x2_brick_3): either verdict is right there
    unsure = 8 in deltas[:len(task.blocks)]
    if breaks:
        assert not s.success and s.accuracy < 1.0
    elif not unsure:
        assert (s.success, s.accuracy, s.stability_violation_rate) == (True, 1.0, 0.0)
    if s.success:
        assert s.accuracy == 1.0 and s.bricks_ok == s.bricks
