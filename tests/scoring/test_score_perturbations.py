"""Perturbed final states built from released tasks: each error the benchmark must catch, exact values."""

from __future__ import annotations

from dataclasses import replace

import pytest

from wbm_gen.model import Brick, assembly_graph
from wbm_gen.scoring import score_paths

PITCH = 0.016
STUD_HEIGHT = 0.0045


def metrics(s):
    return s.success, s.accuracy, s.stability_violation_rate


def with_brick(task, name, **changes):
    return [replace(b, **changes) if b.name == name else b for b in task.blocks]


def top_brick(task, profile):
    """A brick nothing rests on, with the most supporters (so several connections depend on it)."""
    g = assembly_graph(task, profile)
    tops = [n for n in g.nodes if g.out_degree(n) == 0 and g.nodes[n]["layer"] > 0]
    return max(tops, key=lambda n: (g.in_degree(n), n)), g


def test_exact_final_state_is_perfect(gt, score, profile):
    task = gt("tier4/task_001")
    g = assembly_graph(task, profile)
    s = score(task, task.blocks)
    assert metrics(s) == (True, 1.0, 0.0)
    assert s.connections == s.connections_ok == g.number_of_edges() + sum(
        1 for _, d in g.nodes(data=True) if d["layer"] == 0)


def test_one_stud_shift_fails_its_connection(gt, score):
    task = gt("tier1/task_002")  # two 2x2s stacked; the top one moved one stud still engages 2 studs
    x, y, z = task.blocks[1].pos
    s = score(task, with_brick(task, task.blocks[1].name, pos=(x + PITCH, y, z)))
    assert metrics(s) == (False, 0.5, 0.0)
    assert s.bricks_ok == 1
    assert "16.0 mm off" in " ".join(s.failures)


def test_4x2_rotated_90_fails(gt, score):
    task = gt("tier1/task_001")  # 4x2 on 4x2; the top turned by 90 deg still engages 4 studs
    top = task.blocks[1]
    s = score(task, with_brick(task, top.name, rotation=(0, 0, top.yaw + 90)))
    assert metrics(s) == (False, 0.5, 0.0)
    assert "yaw off by 90.0 deg" in " ".join(s.failures)


def test_4x2_rotated_180_is_the_same_brick(gt, score):
    task = gt("tier1/task_001")
    top = task.blocks[1]
    assert metrics(score(task, with_brick(task, top.name, rotation=(0, 0, top.yaw + 180)))) == (True, 1.0, 0.0)


def test_brick_on_stud_tops_is_not_seated(gt, score):
    task = gt("tier1/task_001")
    top = task.blocks[1]
    x, y, z = top.pos
    s = score(task, with_brick(task, top.name, pos=(x, y, z + STUD_HEIGHT)))
    # it rests on the studs without engaging them: its connection fails and it is detached
    assert metrics(s) == (False, 0.5, 0.5)
    assert "not seated: +4.5 mm" in " ".join(s.failures)


def test_same_type_same_colour_swap_is_a_success(gt, score):
    task = gt("tier3/task_001")  # 4x2_brick_1 and 4x2_brick_2: both red 4x2 on layer 0, different places
    a, b = task.blocks[0], task.blocks[1]
    assert (a.type, a.color) == (b.type, b.color) and a.pos != b.pos
    swapped = [replace(a, pos=b.pos, rotation=b.rotation), replace(b, pos=a.pos, rotation=a.rotation),
               *task.blocks[2:]]
    assert metrics(score(task, swapped)) == (True, 1.0, 0.0)


def test_different_colour_swap_fails(gt, score):
    task = gt("tier1/task_001")  # green bottom, yellow top
    a, b = task.blocks
    assert a.color != b.color
    s = score(task, [replace(a, pos=b.pos), replace(b, pos=a.pos)])
    # the plate connection and the brick-brick connection both fail; the two still form one structure
    assert metrics(s) == (False, 0.0, 0.0)


def test_brick_left_in_pick_area_fails(gt, score):
    task = gt("tier1/task_001")
    top = task.blocks[1]
    initial = next(b for b in task.initial_blocks if b.name == top.name)
    s = score(task, with_brick(task, top.name, pos=initial.pos, rotation=initial.rotation))
    # the pick area is not the assembly area: the one brick on the plate is the main structure
    assert metrics(s) == (False, 0.5, 0.0)
    assert s.bricks_in_area == 1
    assert "not in the assembly area" in " ".join(s.failures)


def test_extra_loose_brick_on_plate_is_a_stability_violation(gt, score):
    task = gt("tier1/task_001")
    # a 2x2 seated on the plate's lattice, far from the product (x edges 0.144/0.176, y edges 0.292/0.324)
    extra = Brick("stray", "brick_2x2", "red", (0.160, 0.308, 0.0), (0, 0, 0))
    s = score(task, [*task.blocks, extra])
    assert metrics(s) == (True, 1.0, pytest.approx(1 / 3))
    assert (s.extra_bricks, s.bricks_in_area, s.bricks_detached) == (1, 3, 1)


def test_extra_brick_attached_to_product_fails(gt, score):
    task = gt("tier1/task_001")
    top = task.blocks[1]
    extra = Brick("cap", "brick_2x2", "red", (top.pos[0], top.pos[1], top.pos[2] + 0.0191), (0, 0, 0))
    s = score(task, [*task.blocks, extra])
    assert metrics(s) == (False, 1.0, 0.0)
    assert "extra brick cap is attached to the product" in s.failures


def test_tilted_10_deg_fails(gt, score):
    task = gt("tier1/task_001")
    top = task.blocks[1]
    s = score(task, with_brick(task, top.name, rotation=(10, 0, top.yaw)))
    assert metrics(s) == (False, 0.5, 0.5)
    assert "tilted 10.0 deg" in " ".join(s.failures)


def test_tilt_by_quaternion_is_the_same(gt, score):
    from wbm_gen.model.final_state import quat_to_rpy
    import math

    task = gt("tier1/task_001")
    top = task.blocks[1]
    h = math.radians(10) / 2
    rpy = quat_to_rpy([math.cos(h), 0.0, math.sin(h), 0.0])  # 10 deg about y
    assert rpy == pytest.approx((0.0, 10.0, 0.0))
    assert metrics(score(task, with_brick(task, top.name, rotation=rpy))) == (False, 0.5, 0.5)


def test_robot_contact_fails_success_only(gt, score):
    task = gt("tier1/task_001")
    assert metrics(score(task, task.blocks, robot_contact=True)) == (False, 1.0, 0.0)
    assert metrics(score(task, task.blocks, robot_contact=False)) == (True, 1.0, 0.0)


def test_missing_brick_fails_its_connections(gt, score):
    task = gt("tier1/task_001")
    s = score(task, task.blocks[:1])
    assert metrics(s) == (False, 0.5, 0.0)
    assert any("missing" in f for f in s.failures)


def test_small_jitter_within_tolerance_passes(gt, score):
    task = gt("tier4/task_001")
    jittered = [replace(b, pos=(b.pos[0] + 0.0015 * (-1) ** i, b.pos[1] - 0.001, b.pos[2] + 0.0008),
                        rotation=(0.5, -0.5, b.yaw + 2.0)) for i, b in enumerate(task.blocks)]
    assert metrics(score(task, jittered)) == (True, 1.0, 0.0)


@pytest.mark.parametrize("key", ["tier2/task_010", "tier3/task_020", "tier4/task_001", "tier4/task_050"])
def test_top_brick_errors_on_larger_tasks(key, gt, score, profile):
    task = gt(key)
    name, g = top_brick(task, profile)
    n = len(task.blocks)
    total = g.number_of_edges() + sum(1 for _, d in g.nodes(data=True) if d["layer"] == 0)
    expected_acc = (total - g.in_degree(name)) / total
    b = next(b for b in task.blocks if b.name == name)
    x, y, z = b.pos
    lifted = score(task, with_brick(task, name, pos=(x, y, z + STUD_HEIGHT)))
    assert metrics(lifted) == (False, pytest.approx(expected_acc), pytest.approx(1 / n))
    tilted = score(task, with_brick(task, name, rotation=(0, 10, b.yaw)))
    assert metrics(tilted) == (False, pytest.approx(expected_acc), pytest.approx(1 / n))
    initial = next(i for i in task.initial_blocks if i.name == name)
    picked = score(task, with_brick(task, name, pos=initial.pos, rotation=initial.rotation))
    assert metrics(picked) == (False, pytest.approx(expected_acc), 0.0)


def test_whole_product_shifted_keeps_brick_connections(gt, score, profile):
    task = gt("tier3/task_001")
    g = assembly_graph(task, profile)
    n0 = sum(1 for _, d in g.nodes(data=True) if d["layer"] == 0)
    s = score(task, [b.moved(dx=PITCH) for b in task.blocks])
    # every relative pose is right; only the plate connections (absolute poses) fail
    assert metrics(s) == (False, pytest.approx(g.number_of_edges() / (g.number_of_edges() + n0)), 0.0)


def test_missing_final_state_file_counts_as_failure(dataset, tmp_path, gt, profile):
    fs = tmp_path / "final_states" / "tier1"
    fs.mkdir(parents=True)
    gt_dir = tmp_path / "ground_truth" / "tier1"
    gt_dir.mkdir(parents=True)
    from wbm_gen.model.final_state import FinalState

    for key in ("task_001", "task_002"):
        task = gt(f"tier1/{key}")
        (gt_dir / f"{key}.yaml").write_text(task.dumps())
    (fs / "task_001.yaml").write_text(FinalState(task="tier1/task_001", blocks=gt("tier1/task_001").blocks).dumps())
    res = score_paths(tmp_path, tmp_path, profile)
    rows = {t.task: t for t in res.tasks}
    assert metrics(rows["tier1/task_001"]) == (True, 1.0, 0.0)
    assert metrics(rows["tier1/task_002"]) == (False, 0.0, 1.0)
    assert rows["tier1/task_002"].status == "missing"
    assert [t.task for t in res.missing] == ["tier1/task_002"]
    tier1 = res.tiers[0]
    assert (tier1.metrics["success"], tier1.metrics["accuracy"], tier1.metrics["stability_violation_rate"]) == (
        0.5, 0.5, 0.5)


def _rotated_about(b, cx, cy, deg):
    import math

    t = math.radians(deg)
    x, y = b.pos[0] - cx, b.pos[1] - cy
    return replace(b, pos=(cx + math.cos(t) * x - math.sin(t) * y, cy + math.sin(t) * x + math.cos(t) * y, b.pos[2]),
                   rotation=(0, 0, b.yaw + deg))


@pytest.mark.parametrize("how", ["on plate stud tops", "turned 30 deg"])
def test_product_built_right_but_misplaced_is_one_structure(how, gt, score, profile):
    task = gt("tier4/task_001")
    g = assembly_graph(task, profile)
    n0 = sum(1 for _, d in g.nodes(data=True) if d["layer"] == 0)
    if how == "on plate stud tops":
        bricks = [b.moved(dz=STUD_HEIGHT) for b in task.blocks]
    else:
        bricks = [_rotated_about(b, 0.0, 0.148, 30) for b in task.blocks]
    s = score(task, bricks)
    # clutched together, so nothing is detached; only the plate connections fail
    assert metrics(s) == (False, pytest.approx(g.number_of_edges() / (g.number_of_edges() + n0)), 0.0)


def test_half_stud_offset_is_neither_at_target_nor_attached(gt, score):
    task = gt("tier1/task_001")
    top = task.blocks[1]
    s = score(task, with_brick(task, top.name, pos=(top.pos[0] + PITCH / 2, top.pos[1], top.pos[2])))
    assert metrics(s) == (False, 0.5, 0.5)


def test_empty_final_state(gt, score):
    s = score(gt("tier2/task_001"), [])
    assert metrics(s) == (False, 0.0, 0.0)
    assert s.bricks_in_area == 0
