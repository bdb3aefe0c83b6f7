"""The feasibility checks on states."""

from __future__ import annotations

from planner_helpers import PROFILE, grid_brick
from wbm_gen.model import make_task
from wbm_gen.planner.checks import Checker, failures, press_stable, reachable, top_down_candidates
from wbm_gen.planner.voxel import Structure, VoxelState


def _cantilever():
    # ground 2x2 (cells x0-1), 4x2 half on it (x0-3, layer 1), 2x2 on the far end (x3-4, layer 2)
    return make_task([grid_brick(1, "brick_2x2", 0, 0, 0), grid_brick(2, "brick_4x2", 0, 0, 1),
                      grid_brick(3, "brick_2x2", 3, 0, 2)])


def test_top_down_candidates():
    st = VoxelState.of(_cantilever(), PROFILE)
    assert top_down_candidates(st) == [2]
    assert top_down_candidates(st.without(2)) == [1]


def test_reachable_returns_the_free_grasp():
    task = make_task([grid_brick(1, "brick_2x2", 0, 0, 0), grid_brick(2, "brick_2x2", 2, 0, 0)])
    st = VoxelState.of(task, PROFILE)
    g = reachable(0, st)
    assert g is not None and g.axis == "y"  # x is blocked by the neighbour
    packed = make_task([grid_brick(1, "brick_2x2", 0, 0, 0), grid_brick(2, "brick_2x2", 2, 0, 0),
                        grid_brick(3, "brick_2x2", 0, 2, 0)])
    assert reachable(0, VoxelState.of(packed, PROFILE)) is None
    assert reachable(0, VoxelState.of(packed, PROFILE).without(2)).axis == "y"


def test_taller_neighbour_blocks_fingers_lower_one_does_not():
    # a brick on layer 1 beside a layer-0 brick's column blocks it (fingers come from above) ...
    hi = make_task([grid_brick(1, "brick_2x2", 0, 0, 0), grid_brick(2, "brick_4x2", 2, 0, 0),
                    grid_brick(3, "brick_2x2", 2, 0, 1)])
    s = Structure.of(hi, PROFILE)
    assert {g.axis: m for g, m in s.grasp_masks[0]}["x"] == 0b110
    # ... but a brick one layer down beside a layer-1 brick does not
    lo = make_task([grid_brick(1, "brick_4x2", 0, 0, 0), grid_brick(2, "brick_2x2", 0, 0, 1),
                    grid_brick(3, "brick_2x2", 4, 0, 0)])
    s = Structure.of(lo, PROFILE)
    assert {g.axis: m for g, m in s.grasp_masks[1]}["x"] == 0


def test_press_models_on_a_cantilever():
    st = VoxelState.of(_cantilever(), PROFILE)
    assert not press_stable(2, st, "center")
    assert not press_stable(2, st, "supported")
    assert press_stable(2, st, "none")
    # the 4x2 is half on the ground brick: its centre is on the polygon's edge, which counts as inside
    assert press_stable(1, st.without(2), "center")


def test_supported_accepts_what_center_rejects():
    # 4x2 on layer 1 resting on a 2x2 under its left half and another ground brick's column under x3:
    # centre x=2 is over the gap only when the hull is the left brick alone
    task = make_task([grid_brick(1, "brick_2x2", 0, 0, 0), grid_brick(2, "brick_4x2", 0, 0, 1),
                      grid_brick(3, "brick_2x2", 2, 0, 2)])
    st = VoxelState.of(task, PROFILE)
    # brick 3 (cells x2-3) rests on the 4x2's right half, beyond the ground brick: centre x=3 outside,
    # engaged studs x2-3 touch the polygon edge at x=2
    assert not press_stable(2, st, "center")
    assert press_stable(2, st, "supported")


def test_layer0_is_always_stable_and_floating_structure_never():
    ch = Checker(Structure.of(_cantilever(), PROFILE), "center")
    assert ch.press_stable(0, 0)
    # the 4x2 pressed onto nothing: the structure it joins does not touch the plate
    assert not ch.press_stable(1, 0)


def test_failures_explain_each_check():
    st = VoxelState.of(_cantilever(), PROFILE)
    (f,) = failures(st, "center")
    assert f.brick == "2x2_brick_3" and f.fails == ("press_stable",) and "2x2_brick_1" in f.detail


def test_press_point_under_supported_moves_onto_the_polygon():
    task = make_task([grid_brick(1, "brick_2x2", 0, 0, 0), grid_brick(2, "brick_4x2", 0, 0, 1),
                      grid_brick(3, "brick_2x2", 2, 0, 2)])
    ch = Checker(Structure.of(task, PROFILE), "supported")
    u, v = ch.press_point(2, 0b011)
    assert (u, v) == (2.0, 1.0)  # nearest stable point to the centre (3, 1): the polygon edge x=2
    assert Checker(ch.structure, "center").press_point(2, 0b011) == (3.0, 1.0)
