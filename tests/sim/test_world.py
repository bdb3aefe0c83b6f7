"""The composed task world builds exactly the model the MJCF-text scenes of commit c99f8b8 built."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from model_digest import CASES, build, digest

REFERENCE = json.loads((Path(__file__).resolve().parents[1] / "data" / "world_digests.json").read_text())


def test_the_reference_was_made_with_the_pinned_mujoco():
    import mujoco

    assert REFERENCE["mujoco"] == mujoco.__version__, "regenerate: python tests/sim/model_digest.py --write ..."


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_composed_scene_equals_the_mjcf_scene(dataset, case):
    cid, *rest = case
    want, got = REFERENCE["cases"][cid], digest(build(dataset, *rest))
    assert got["sizes"] == want["sizes"]
    differ = sorted(g for g in want["groups"].keys() | got["groups"].keys()
                    if want["groups"].get(g) != got["groups"].get(g))
    assert differ == []
