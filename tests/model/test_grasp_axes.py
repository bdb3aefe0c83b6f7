"""Which way the hand faces and which brick axis its fingers close on (shared by the executor and the reach check)."""

from __future__ import annotations

import pytest

from wbm_gen.model.grasp import closing_axis_local, hand_yaw


@pytest.mark.parametrize("axis, brick_yaw, local", [
    ("x", 0, "x"), ("y", 0, "y"),        # brick square to the world: the same axis
    ("x", 90, "y"), ("y", 90, "x"),      # a quarter turn swaps them
    ("x", 180, "x"), ("y", -90, "x"), ("x", 270, "y"),
])
def test_a_quarter_turn_swaps_the_closing_axis(axis, brick_yaw, local):
    assert closing_axis_local(axis, brick_yaw) == local


def test_hand_yaw_faces_the_fingers_along_the_axis():
    assert (hand_yaw("x"), hand_yaw("y")) == (0.0, 90.0)
