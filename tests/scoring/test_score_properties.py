"""Property tests: scores ignore brick names and list order; accuracy is a fraction, 1 only when all match."""

from __future__ import annotations

import functools
import random
from dataclasses import replace
from pathlib import Path

import pytest
import yaml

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


#: Studs along a brick's own x and y, the stud pitch and the layer height (m): Duplo's, as the profile states them.
STUDS = {"brick_4x2": (4, 2), "brick_2x2": (2, 2)}
PITCH, LAYER = 0.016, 0.0191


@functools.cache
def _connections(path) -> int:
    """The target connections of a ground-truth file by brute force over its brick pairs, read with yaml alone:
    each brick on the plate (layer 0) is one, and each pair where one brick is a layer above the other and
    their footprints (yaw a multiple of 90 deg) overlap is one."""
    rects = []
    for b in yaml.safe_load(Path(path).read_text())["blocks"]:
        sx, sy = STUDS[b["type"]]
        if round(b["rotation"][2] / 90) % 2:
            sx, sy = sy, sx
        x, y, z = b["pos"]
        rects.append((x - sx * PITCH / 2, x + sx * PITCH / 2, y - sy * PITCH / 2, y + sy * PITCH / 2, round(z / LAYER)))
    n = sum(1 for r in rects if r[4] == 0)
    for u in rects:
        for v in rects:
            if v[4] == u[4] + 1 and min(u[1], v[1]) - max(u[0], v[0]) > 1e-6 and min(u[3], v[3]) - max(u[2], v[2]) > 1e-6:
                n += 1
    return n


def _moved(b, dx=0.0, dy=0.0, dz=0.0):
    return replace(b, pos=(b.pos[0] + dx, b.pos[1] + dy, b.pos[2] + dz))


def test_accuracy_of_hand_derived_cases(gt, score):
    # tier2/task_001 is a tower: a 4x2 on the plate, a 2x2 on it, a 2x2 on that one (one stud row shared), so
    # three connections: plate -> 1, 1 -> 2, 2 -> 3
    t = gt("tier2/task_001")
    b1, b2, b3 = t.blocks
    cases = [
        ([b1, b2, b3], 3),                                    # as built: all three
        ([b1, b2], 2),                                        # top brick missing: 2 -> 3 fails
        ([b1, b3], 1),                                        # middle missing: 1 -> 2 and 2 -> 3 fail
        ([b1, b2, _moved(b3, 0.016)], 2),                     # top a stud off: its relative pose is wrong
        ([b1, b2, _moved(b3, dz=0.0045)], 2),                 # top resting on the stud tops: not pressed in
        ([_moved(b1, 0.4, -0.4), b2, b3], 1),                 # bottom far away: plate and 1 -> 2 fail, 2 -> 3 holds
        ([_moved(b, 0.016) for b in (b1, b2, b3)], 2),        # the whole tower a stud off: only the plate one fails
        ([], 0),
    ]
    for bricks, ok in cases:
        s = score(t, bricks)
        assert (s.connections, s.connections_ok) == (3, ok)
        assert s.accuracy == pytest.approx(ok / 3, abs=1e-12)
    # tier1/task_001: two stacked 4x2 bricks, two connections; without the top brick half of them
    t = gt("tier1/task_001")
    assert score(t, t.blocks[:1]).accuracy == 0.5


def test_connection_counts_of_the_sampled_tasks(gt, score, dataset):
    # the brute-force count, checked by hand for two tasks: tier1/task_001 is two stacked bricks (plate -> 1, 1 -> 2);
    # tier2/task_007 a 4x2 on the plate, a 2x2 a stud off its centre on it and a 2x2 on that one sharing one stud
    # column (plate -> 1, 1 -> 2, 2 -> 3)
    counts = {k: _connections(dataset / "ground_truth" / f"{k}.yaml") for k in KEYS}
    assert counts["tier1/task_001"] == 2 and counts["tier2/task_007"] == 3
    for k, n in counts.items():
        assert score(gt(k), gt(k).blocks).connections == n, k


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
def test_accuracy_is_a_fraction_and_1_only_when_every_connection_matches(dataset, gt, score, case):
    key, deltas, drops, _ = case
    task = gt(key)
    bricks = build(task, deltas, drops)
    s = score(task, bricks)
    assert 0.0 <= s.accuracy <= 1.0 and 0.0 <= s.stability_violation_rate <= 1.0
    # a fraction of the task's connections, counted from the file's geometry alone (see _connections)
    total = _connections(dataset / "ground_truth" / f"{key}.yaml")
    assert s.connections == total and abs(s.accuracy * total - round(s.accuracy * total)) < 1e-9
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
