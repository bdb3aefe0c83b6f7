"""The shipped workspace and tier profiles, and how they are overridden."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from wbm_gen.model import LoadError, ProfileError, load_profile, load_task, load_tier_profile, stud_rect
from wbm_gen.model.geometry import footprint
from wbm_gen.validators.schema import load_schema

DATA_VALID = Path(__file__).resolve().parents[1] / "data" / "valid" / "target_only.yaml"


def test_default_profile_values(profile):
    assert profile.stud_pitch == 0.016 and profile.layer_height == 0.0191
    p = profile.assembly_plate
    assert (p.xmin, p.xmax) == pytest.approx((-0.192, 0.192)) and (p.ymin, p.ymax) == pytest.approx((-0.044, 0.340))
    fx = footprint(load_task_brick(), profile)
    assert fx.xmax - fx.xmin == pytest.approx(0.0638)
    g = profile.gripper
    assert 0.0002 < g.clearance + g.finger_thickness < profile.stud_pitch  # the adjacent-column rule holds


def load_task_brick():
    from wbm_gen.model import Brick

    return Brick("4x2_brick_1", "brick_4x2", "red", (0.0, 0.148, 0.0))


def test_plates_contain_the_whole_release(dataset, profile):
    plate = profile.assembly_plate
    pick = profile.pick_plates
    for path in sorted(dataset.glob("ground_truth/tier*/*.yaml")):
        task = load_task(path)
        assert all(plate.contains(stud_rect(b, profile), 1e-9) for b in task.blocks), path
        for b in task.initial_blocks:
            f = footprint(b, profile)
            assert any(r.contains(f) for r in pick) or (pick[0].xmin <= f.xmin and f.xmax <= pick[-1].xmax
                                                         and pick[0].ymin <= f.ymin and f.ymax <= pick[0].ymax)
    # the pick area is disjoint from the assembly plate
    for r in pick:
        assert r.ymax <= plate.ymin + 1e-12 or r.xmin >= plate.xmax - 1e-12


def test_schema_vocabulary_is_the_catalog(profile):
    for name in ("task", "ground_truth"):
        brick = load_schema(name)["$defs"]["brick"]["properties"]
        assert brick["type"]["enum"] == list(profile.brick_types)
        assert brick["color"]["enum"] == list(profile.colors)


def test_custom_profile_file(tmp_path, profile):
    import yaml
    from importlib import resources

    data = yaml.safe_load(resources.files("wbm_gen.data").joinpath("workspace.yaml").read_text())
    data["gripper"]["max_opening"] = 0.05
    p = tmp_path / "small.yaml"
    p.write_text(yaml.safe_dump(data))
    small = load_profile(p)
    assert small.gripper.max_opening == 0.05 and small.source == str(p)


def test_bad_profiles_raise_clear_errors(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("grid: {stud_pitch: 0.016}\n")
    with pytest.raises(ProfileError, match="bad.yaml"):
        load_profile(p)
    with pytest.raises(LoadError):
        load_profile(tmp_path / "missing.yaml")


def test_tier_profiles():
    released = load_tier_profile("released")
    assert released.tiers[2].bricks == (2, 4) and released.tiers[1].same_type
    paper = load_tier_profile("paper")
    assert paper.tiers[2].bricks == (3, 5)


def test_tier_profile_file_and_errors(tmp_path):
    p = tmp_path / "t.yaml"
    p.write_text("tiers:\n  5: {bricks: [13, 20]}\n")
    assert load_tier_profile(p).tiers[5].bricks == (13, 20)
    p.write_text("tiers:\n  5: {colour_count: 3}\n")
    with pytest.raises(ProfileError, match="unknown tier rule"):
        load_tier_profile(p)
    p.write_text(json.dumps({"tiers": [1, 2]}))
    with pytest.raises(ProfileError):
        load_tier_profile(p)


@pytest.mark.parametrize("kind, edit, where", [
    ("workspace", lambda d: d["limits"].__setitem__("min_support", float("nan")), "$.limits.min_support"),
    ("workspace", lambda d: d["gripper"].__setitem__("clearance", float("inf")), "$.gripper.clearance"),
    ("tiers", lambda d: d["tiers"][3].__setitem__("max_center_offset", float("-inf")), "$.tiers[3].max_center_offset"),
])
def test_a_non_finite_number_in_a_profile_file_is_refused_where_it_is(tmp_path, capsys, kind, edit, where):
    # a NaN limit would make every comparison false: the check it feeds would pass everything
    import yaml
    from importlib import resources

    from wbm_gen.cli.main import main

    name = "workspace.yaml" if kind == "workspace" else "tiers/released.yaml"
    doc = yaml.safe_load(resources.files("wbm_gen.data").joinpath(name).read_text())
    if kind == "tiers":
        doc["tiers"].setdefault(3, {})
    edit(doc)
    f = tmp_path / "p.yaml"
    f.write_text(yaml.safe_dump(doc, sort_keys=False))
    with pytest.raises(ProfileError) as exc:
        load_profile(f) if kind == "workspace" else load_tier_profile(f)
    assert exc.value.path == where and str(f) in str(exc.value)
    opt = "--profile" if kind == "workspace" else "--tier-profile"
    assert main(["validate", str(DATA_VALID), opt, str(f)]) == 2
    assert where in capsys.readouterr().err

