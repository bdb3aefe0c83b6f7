"""Scene builder: catalog-generated hollow bricks, plates, cameras, parameters with sources, pictures."""

from __future__ import annotations

import os
import re
from importlib import resources

import numpy as np
import pytest

from wbm_gen.model import Brick, SimError, TaskError, load_task, make_task
from wbm_gen.sim import build_scene, load_sim_params
from wbm_gen.sim.world.scene import TARGET, import_mujoco


def test_scene_compiles_for_a_released_task_with_bricks_in_their_poses(gt, profile):
    task = load_task(gt(4, "task_001"))
    scene = build_scene(task, profile, spawn=TARGET)
    m = scene.model
    assert len(scene.bricks) == len(task.blocks) == 12
    for b in task.blocks:
        obs = scene.brick_observed(b.name)
        assert np.allclose(obs.pos, b.pos, atol=1e-6)
        assert abs((obs.rotation[2] - b.rotation[2] + 180) % 360 - 180) < 1e-3
    for cam in ("external", "wrist", "top"):
        assert m.camera(cam).id >= 0
    assert m.body("hand_target").mocapid[0] >= 0 and m.nu == 2
    # proprioception: a force and a torque sensor at the wrist (3 numbers each), a floor under the table
    assert [m.sensor(k).name for k in range(m.nsensor)] == ["wrist_force", "wrist_torque"] and m.nsensordata == 6
    assert m.geom("floor").type == 0  # mjGEOM_PLANE


def test_bricks_are_hollow_with_studs_walls_and_tubes_from_the_catalog(profile):
    task = make_task([Brick("a", "brick_2x2", "red", (0.008, 0.156, 0.0), (0, 0, 0)),
                      Brick("b", "brick_4x2", "blue", (0.1, 0.156, 0.0), (0, 0, 90))])
    scene = build_scene(task, profile, spawn=TARGET)
    m = scene.model
    names = [m.geom(g).name for g in range(m.ngeom)]
    for brick, studs, tubes in (("a", 4, 1), ("b", 8, 3)):
        own = [n for n in names if n.startswith(brick + ":")]
        assert sum(":stud" in n for n in own) == studs
        assert sum(":tube" in n for n in own) == tubes
        assert sum(":box" in n for n in own) == 5  # top slab + 4 walls: hollow underneath
    # ABS over the solid-walled collision volume: 24 g for a 4x2 (sim.yaml), the 2x2 about half;
    # the finger hulls and visual geoms add no mass
    mass = {k: m.body_mass[v] for k, v in scene.bricks.items()}
    assert 0.020 < mass["b"] < 0.028 and 0.4 < mass["a"] / mass["b"] < 0.7


def test_plate_studs_have_collision_only_under_the_target(profile):
    task = make_task([Brick("a", "brick_2x2", "red", (0.008, 0.156, 0.0), (0, 0, 0))])
    m = build_scene(task, profile, spawn=TARGET).model
    plate = m.body("assembly_plate").id
    studs = [g for g in range(m.ngeom) if m.geom_bodyid[g] == plate and m.geom_type[g] == import_mujoco().mjtGeom.mjGEOM_MESH]
    live = [g for g in studs if m.geom_contype[g] or m.geom_conaffinity[g]]
    assert len(live) == 16 and len(studs) == 24 * 24  # 2x2 cells plus a one-stud margin


def test_spawn_initial_needs_initial_blocks(profile):
    with pytest.raises(TaskError, match="initial_blocks"):
        build_scene(make_task([Brick("a", "brick_2x2", "red", (0.008, 0.156, 0.0), (0, 0, 0))]), profile)


# The sources sim.yaml may cite: its header defines "notes" (the design notes, measured here) and "tuned"
# (chosen with benchmarks/brick_physics.py); the rest name an outside source by name, state that the
# value is an assumption, or that it has no physical effect.
SOURCE_TAGS = ("notes", "tuned", "datasheet", "dm_control", "MuJoCo", "Franka", "ABS", "standard gravity",
               "assumed", "visual only", "chosen", "robosuite", "libfranka", "Gaz et al.")

# Per parameter, the source its comment must keep citing (what the file says today, reviewed by hand).
SOURCES = {
    "arm.max_joint_velocity": "libfranka", "arm.max_joint_acceleration": "libfranka", "arm.max_joint_jerk": "libfranka",
    "arm.max_joint_torque": "libfranka", "arm.max_torque_rate": "libfranka", "arm.max_translation": "libfranka",
    "arm.max_rotation": "libfranka", "arm.joint_stiffness": "libfranka", "arm.friction_p1": "Gaz et al. 2019",
    "arm.friction_p2": "Gaz et al. 2019", "arm.friction_p3": "Gaz et al. 2019", "arm.armature": "Franka",
    "solver.timestep": "notes", "solver.cone": "notes", "solver.impratio": "notes",
    "solver.iterations": "MuJoCo", "solver.ls_iterations": "MuJoCo", "solver.sleep": "tuned",
    "solver.sleep_tolerance": "MuJoCo", "solver.gravity": "standard gravity",
    "contact.condim": "notes", "contact.solref": "notes", "contact.solimp": "notes",
    "contact.friction": "dm_control",
    "brick.density": "ABS", "brick.top_thickness": "assumed", "brick.wall_interference": "tuned",
    "brick.tube_interference": "tuned", "brick.stud_chamfer": "notes",
    "plate.thickness": "assumed", "plate.color": "visual only", "pick_plate.color": "visual only",
    "table.color": "visual only",
    "gripper.hand_mass": "datasheet", "gripper.finger_mass": "Franka", "gripper.finger_length": "Franka",
    "gripper.grip_force": "tuned", "gripper.finger_kp": "tuned", "gripper.finger_damping": "tuned",
    "gripper.finger_armature": "tuned", "gripper.close_speed": "chosen", "gripper.pad_friction": "Franka", "gripper.pad_solimp": "tuned",
    "gripper.pad_solref": "notes", "gripper.weld_solref": "tuned", "gripper.palm_height": "Franka",
    "executor.speed": "tuned", "executor.press_time": "tuned",
    "render.width": "notes", "render.fovy": "MuJoCo",
    # design choices, each with its reason in the comment
    "brick.stud_segments": "chosen",
    "brick.tube_lift": "chosen",
    "executor.clearance_z": "chosen",
    "executor.grasp_check_lift": "chosen",
    "executor.grasp_check_tol": "chosen",
    "executor.grip_time": "chosen",
    "executor.pregrasp_z": "chosen",
    "executor.press_depth": "chosen",
    "executor.retries": "chosen",
    "executor.seated_tol": "chosen",
    "executor.settle_time": "chosen",
    "executor.straighten_rounds": "chosen",
    "executor.straighten_tilt": "chosen",
    "executor.support_shift_max": "chosen",
    "executor.vertical_speed": "chosen",
    "plate.collision_margin_studs": "chosen",
    "render.camera_pos": "chosen",
    "render.camera_target": "chosen",
    "render.height": "chosen",
    "table.size": "chosen",
    "executor.seat_check_tol": "tuned",
    "executor.seat_force": "chosen",
    "executor.engage_force": "tuned", "executor.centre_force": "tuned", "executor.press_force_max": "chosen",
    "executor.grasp_width_tol": "chosen",
    "executor.press_centre_tol": "chosen",
    "executor.moved_tol": "chosen",
    "events.max_speed": "chosen",
    "events.check_every": "chosen",
    "events.merge_gap": "chosen",
    "gripper.flange_mass": "chosen",
    "table.floor_depth": "chosen",
    "table.floor_color": "visual only",
}


def parameter_docs(text: str) -> dict[str, str]:
    """Dotted key of every value line -> the comment documenting it: the inline comment with its
    continuation lines (comment-only lines at the same column), and the comment block right above
    the key at the key's own indentation."""
    lines = text.splitlines()
    out: dict[str, str] = {}
    section = ""
    for k, line in enumerate(lines):
        top = re.match(r"^(\w+):\s*(#.*)?$", line)
        if top:
            section = top.group(1)
            continue
        m = re.match(r"^(\s+)(\w+):\s*([^#\s][^#]*)(#.*)?$", line)
        if not m:
            continue
        parts = []
        if m.group(4):
            col = line.index("#", m.start(4))
            parts.append(line[col + 1:])
            j = k + 1
            while j < len(lines) and lines[j].lstrip().startswith("#") and lines[j].index("#") == col:
                parts.append(lines[j][col + 1:])
                j += 1
        j, above = k - 1, []
        while j >= 0 and lines[j].lstrip().startswith("#") and lines[j].index("#") == len(m.group(1)):
            above.insert(0, lines[j].split("#", 1)[1])
            j -= 1
        out[f"{section}.{m.group(2)}"] = " ".join(above + parts)
    return out


def test_parameter_docs_reads_inline_continued_and_block_comments():
    text = ("a:\n  x: 1   # tuned: why\n         # and more\n  # notes: above y\n  y: 2\n  z: 3\n"
            "  # a block above the section's next key does not document z\n  w: [1, 2]  # dm_control\n")
    assert parameter_docs(text) == {"a.x": " tuned: why  and more", "a.y": " notes: above y", "a.z": "",
                                    "a.w": " a block above the section's next key does not document z  dm_control"}


def test_simulation_parameters_keep_their_specific_sources():
    docs = parameter_docs(resources.files("wbm_gen.data").joinpath("sim.yaml").read_text())
    params = load_sim_params()
    assert set(SOURCES) <= set(docs)
    for key, source in SOURCES.items():
        assert source in docs[key], (key, source, docs[key])
        section, name = key.split(".")
        assert name in getattr(params, section), key  # a documented key the loader actually reads
    assert params.solver["cone"] == "elliptic" and params.contact["condim"] == 4


def test_every_simulation_parameter_names_a_source():
    docs = parameter_docs(resources.files("wbm_gen.data").joinpath("sim.yaml").read_text())
    unsourced = sorted(k for k, d in docs.items() if not any(t in d for t in SOURCE_TAGS))
    assert unsourced == []


def test_rendered_image_is_not_blank(gt, profile):
    from wbm_gen.sim.world.render import png_bytes, render_image

    scene = build_scene(load_task(gt(1, "task_001")), profile, spawn=TARGET)
    try:
        img = render_image(scene, "top", width=320, height=240)
    except SimError as exc:  # only when no GL backend can be created at all; CI has EGL
        if os.environ.get("CI"):
            raise
        pytest.skip(str(exc))
    assert img.shape == (240, 320, 3) and img.dtype == np.uint8
    assert img.std() > 10  # not one flat colour
    # the tier-1 target's top brick is yellow: from above, a patch of yellow pixels is in view
    r, g, b = (img[..., k].astype(int) for k in range(3))
    assert ((np.minimum(r, g) - b) > 60).sum() > 100
    assert png_bytes(img).startswith(b"\x89PNG")


def test_overrides_copy_the_parameters_and_reach_the_compiled_model(profile):
    from wbm_gen.model.errors import ProfileError
    from wbm_gen.sim import with_overrides

    base = load_sim_params()
    awake = with_overrides(base, {"solver": {"sleep": False}})
    assert base.solver["sleep"] is True and awake.solver["sleep"] is False
    task = make_task([Brick("a", "brick_2x2", "red", (0.008, 0.156, 0.0), (0, 0, 0))])
    sleep = int(import_mujoco().mjtEnableBit.mjENBL_SLEEP)
    assert build_scene(task, profile, base, spawn="target").model.opt.enableflags & sleep
    assert not build_scene(task, profile, awake, spawn="target").model.opt.enableflags & sleep
    with pytest.raises(ProfileError, match="unknown section 'solvr'"):
        with_overrides(base, {"solvr": {"sleep": False}})


def test_typed_sections_are_the_files_keys_with_their_values():
    """Each typed section has exactly the shipped file's keys, read independently with yaml, with the same values."""
    import dataclasses
    from importlib import resources

    import yaml

    shipped = yaml.safe_load(resources.files("wbm_gen.data").joinpath("sim.yaml").read_text())
    prm = load_sim_params()
    for section, typed in (("executor", prm.executor_params), ("controller", prm.controller_params),
                           ("gripper", prm.gripper_params), ("events", prm.events_params),
                           ("env", prm.env_params)):
        got = dataclasses.asdict(typed)
        assert set(got) == set(shipped[section]), section
        for k, v in shipped[section].items():
            assert got[k] == (tuple(v) if isinstance(v, list) else v), (section, k)
            assert type(got[k]) is (tuple if isinstance(v, list) else float if type(v) is int and
                                    not isinstance(v, bool) and k not in ("retries", "straighten_rounds",
                                                                          "held_looks", "held_looks_between",
                                                                          "check_every", "ik_iterations",
                                                                          "search_tries")
                                    else type(v)), (section, k)
