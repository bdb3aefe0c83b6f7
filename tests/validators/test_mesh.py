"""Mesh cross-check: trimesh bodies/studs, and the ``overlap`` verdict against python-fcl."""

from __future__ import annotations

import itertools
import math
import subprocess
import sys

import pytest
from hypothesis import HealthCheck, assume, event, given, settings
from hypothesis import strategies as st

from wbm_gen.model import Brick, load_profile
from wbm_gen.model.geometry import body_box, cell_center, cells, footprint, penetration
from wbm_gen.validators.mesh import (DEFAULT_SECTIONS, brick_body_mesh, brick_mesh, brick_stud_meshes,
                                     fcl_overlapping_pairs, fcl_stud_body_conflicts, meshes_collide)
from wbm_gen.validators.overlap import overlapping_pairs

PROFILE = load_profile()
P = PROFILE.stud_pitch
LH = PROFILE.layer_height
TOL = PROFILE.tolerances.contact
TYPES = sorted(PROFILE.brick_types)
YAWS = (0, 90, 180, 270)


def brick(kind: str = "brick_4x2", pos=(0.0, 0.0, 0.0), yaw: float = 0, name: str = "b") -> Brick:
    return Brick(name, kind, "red", tuple(float(v) for v in pos), (0, 0, yaw))


def on_lattice(kind: str, yaw: float, i: int, j: int, layer: int = 0) -> Brick:
    """A brick whose stud rectangle's lower-left corner is on lattice cell (i, j)."""
    b = brick(kind, (0.0, 0.0, 0.0), yaw)
    f = footprint(b, PROFILE)
    hx, hy = (f.xmax - f.xmin + PROFILE.body_gap) / 2, (f.ymax - f.ymin + PROFILE.body_gap) / 2
    ox, oy = PROFILE.lattice_origin
    return brick(kind, (ox + i * P + hx, oy + j * P + hy, layer * LH), yaw)


def box_verdict(bricks) -> set[tuple[int, int]]:
    return {(i, j) for i, j, _ in overlapping_pairs(bricks, PROFILE)}


def fcl_verdict(bricks) -> set[tuple[int, int]]:
    return set(fcl_overlapping_pairs(bricks, PROFILE))


def prism_volume(r: float, h: float, n: int) -> float:
    return n / 2 * r * r * math.sin(2 * math.pi / n) * h


# --- meshes ---------------------------------------------------------------------------------------------

# Stud counts along the brick's own x and y (workspace.yaml's catalog), written out here so the expected
# boxes below come from raw numbers, not from body_box: the body is n * 16 mm minus the 0.2 mm body
# gap per axis (a 4x2 is 63.8 x 31.8 mm) and one 19.1 mm layer tall.
RAW_STUDS = {"brick_4x2": (4, 2), "brick_2x2": (2, 2)}


def raw_body_bounds(kind: str, yaw: float, i: int, j: int, layer: int) -> list[list[float]]:
    """Body box of on_lattice(kind, yaw, i, j, layer) from the raw dimensions."""
    nx, ny = RAW_STUDS[kind]
    if yaw % 180:
        nx, ny = ny, nx
    x0, y0 = 0.0 + i * 0.016, 0.004 + j * 0.016  # lattice origin (0, 0.004), the stud rectangle's corner
    return [[x0 + 0.0001, y0 + 0.0001, layer * 0.0191],
            [x0 + nx * 0.016 - 0.0001, y0 + ny * 0.016 - 0.0001, (layer + 1) * 0.0191]]


@pytest.mark.parametrize("kind", TYPES)
@pytest.mark.parametrize("yaw", YAWS)
def test_body_mesh_has_the_catalog_dimensions(kind, yaw):
    import trimesh

    b = on_lattice(kind, yaw, 2, -1, layer=1)
    m = brick_body_mesh(b, PROFILE)
    lo, hi = raw_body_bounds(kind, yaw, 2, -1, 1)
    assert m.is_watertight
    assert m.bounds.ravel().tolist() == pytest.approx(lo + hi, abs=1e-12)
    # and the same box as a trimesh primitive built from the raw numbers: equal volume and vertices
    ext = [h - l for l, h in zip(lo, hi)]
    ref = trimesh.creation.box(extents=ext, transform=trimesh.transformations.translation_matrix(
        [(l + h) / 2 for l, h in zip(lo, hi)]))
    assert m.volume == pytest.approx(ref.volume, rel=1e-9)
    assert sorted(map(tuple, m.vertices.round(9))) == sorted(map(tuple, ref.vertices.round(9)))
    # the analytic box the overlap validator uses is the mesh's bounds to the last bit
    assert m.bounds.ravel().tolist() == list(body_box(b, PROFILE))


def test_body_mesh_inset_shrinks_every_side():
    b = on_lattice("brick_4x2", 0, 0, 0)
    m = brick_body_mesh(b, PROFILE, inset=1e-4)
    lo, hi = raw_body_bounds("brick_4x2", 0, 0, 0, 0)
    assert m.bounds.ravel().tolist() == pytest.approx([v + 1e-4 for v in lo] + [v - 1e-4 for v in hi], abs=1e-12)


def test_body_mesh_any_yaw_rotates_about_the_centre():
    b = brick("brick_4x2", (0.1, 0.2, 0.0), 30)
    m = brick_body_mesh(b, PROFILE)
    assert m.is_watertight
    assert m.volume == pytest.approx(0.0638 * 0.0318 * 0.0191, rel=1e-9)  # 63.8 x 31.8 x 19.1 mm
    assert m.vertices.mean(axis=0).tolist() == pytest.approx([0.1, 0.2, 0.0191 / 2], abs=1e-12)
    # a rectangle l x w turned by 30 degrees spans l cos 30 + w sin 30 along x
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    assert m.extents[:2].tolist() == pytest.approx([0.0638 * c + 0.0318 * s, 0.0638 * s + 0.0318 * c], abs=1e-12)


@pytest.mark.parametrize("kind", TYPES)
@pytest.mark.parametrize("yaw", YAWS)
def test_stud_meshes(kind, yaw):
    b = on_lattice(kind, yaw, -3, 2, layer=2)
    studs = brick_stud_meshes(b, PROFILE)
    cs = cells(b, PROFILE)
    assert len(studs) == len(cs) == PROFILE.brick_types[kind].n_studs
    r, h = PROFILE.stud_radius, PROFILE.stud_height
    top = b.pos[2] + LH
    centres = sorted(tuple(round(v, 12) for v in s.bounds.mean(axis=0)[:2]) for s in studs)
    want = sorted(cell_center(c, PROFILE) for c in cs)
    assert [v for c in centres for v in c] == pytest.approx([v for c in want for v in c], abs=1e-12)
    for s in studs:
        assert s.is_watertight
        assert s.bounds[0][2] == pytest.approx(top, abs=1e-15)
        assert s.bounds[1][2] == pytest.approx(top + h, abs=1e-15)
        assert s.volume == pytest.approx(prism_volume(r, h, DEFAULT_SECTIONS), rel=1e-9)
        assert s.volume == pytest.approx(math.pi * r * r * h, rel=1e-3)


@pytest.mark.parametrize("kind, yaw", [("brick_4x2", 0), ("brick_4x2", 90), ("brick_2x2", 270), ("brick_4x2", 30)])
def test_brick_mesh_is_watertight_body_plus_studs(kind, yaw):
    b = brick(kind, (0.05, 0.1, LH), yaw)
    m = brick_mesh(b, PROFILE)
    body = brick_body_mesh(b, PROFILE).volume
    studs = sum(s.volume for s in brick_stud_meshes(b, PROFILE))
    assert m.is_watertight and m.is_volume
    assert m.volume == pytest.approx(body + studs, rel=1e-6)
    assert m.bounds[1][2] == pytest.approx(2 * LH + PROFILE.stud_height, abs=1e-12)


def test_heavy_imports_are_lazy():
    code = ("import sys, wbm_gen.validators, wbm_gen.validators.mesh; "
            "print(sorted(m for m in ('trimesh', 'fcl', 'manifold3d') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


# --- fcl verdict: units ---------------------------------------------------------------------------------

@pytest.mark.parametrize("kind", TYPES)
@pytest.mark.parametrize("yaw", YAWS)
def test_identical_bricks_overlap_in_both(kind, yaw):
    a = on_lattice(kind, yaw, 1, 1)
    assert box_verdict([a, a]) == fcl_verdict([a, a]) == {(0, 1)}


def test_adjacent_cells_do_not_overlap():
    a = on_lattice("brick_4x2", 0, 0, 0)
    scene = [a, on_lattice("brick_4x2", 0, 4, 0), on_lattice("brick_2x2", 90, 0, 2), on_lattice("brick_2x2", 0, -2, 0)]
    # a 4x2 at cells 0..3 ends at 4 * 16 - 0.1 mm, its neighbour at cells 4..7 starts at 4 * 16 + 0.1 mm
    gap = brick_body_mesh(scene[1], PROFILE).bounds[0][0] - brick_body_mesh(a, PROFILE).bounds[1][0]
    assert gap == pytest.approx(0.0002, abs=1e-12)
    assert box_verdict(scene) == fcl_verdict(scene) == set()


def test_stacked_one_layer_apart_touch_but_do_not_overlap():
    scene = [on_lattice("brick_4x2", 0, 0, 0, layer=k) for k in range(3)] + [on_lattice("brick_2x2", 90, 1, 0, 1)]
    # the two bricks on layer 1 overlap each other, nothing else does
    assert box_verdict(scene) == fcl_verdict(scene) == {(1, 3)}


@pytest.mark.parametrize("depth, overlaps", [(0.0, False), (-1e-4, False), (0.5 * TOL, False), (2 * TOL, True),
                                             (5e-4, True), (0.5 * P, True)])
@pytest.mark.parametrize("axis", [0, 1, 2])
def test_contact_tolerance_is_applied_alike(depth, overlaps, axis):
    a = on_lattice("brick_2x2", 0, 0, 0, layer=1)
    box = body_box(a, PROFILE)
    size = box[axis + 3] - box[axis]
    d = [0.0, 0.0, 0.0]
    d[axis] = size - depth
    b = a.moved(*d)
    assert penetration(body_box(a, PROFILE), body_box(b, PROFILE)) == pytest.approx(depth, abs=1e-15)
    want = {(0, 1)} if overlaps else set()
    assert box_verdict([a, b]) == fcl_verdict([a, b]) == want


def test_body_inside_another_is_an_overlap():
    # fcl's mesh-mesh query intersects triangles only; a body wholly inside another has none.
    big = brick_body_mesh(on_lattice("brick_4x2", 0, 0, 0), PROFILE)
    small = brick_body_mesh(on_lattice("brick_2x2", 0, 1, 0), PROFILE, inset=1e-3)
    assert meshes_collide(big, small) and meshes_collide(small, big)
    far = brick_body_mesh(on_lattice("brick_2x2", 0, 10, 0), PROFILE)
    assert not meshes_collide(big, far)


# deliberate pairs: B placed at A's face (x, y or z side) plus a gap
SIDES = [(0, 1), (0, -1), (1, 1), (1, -1), (2, 1), (2, -1)]
GAPS = [0.0, 1e-4, -1e-4, -5e-4, 2e-4, -1e-3]


def place_at_face(a: Brick, b_kind: str, b_yaw: float, axis: int, sign: int, gap: float,
                  lateral: tuple[float, float] = (0.0, 0.0), dz: float = 0.0) -> Brick:
    """Brick B with its body's face ``gap`` away from A's body face on side ``sign`` of ``axis``.

    ``lateral`` shifts B's centre along the two other horizontal-plane axes
    (for a z side: x and y; for an x or y side: the other horizontal axis, and z via ``dz``).
    """
    ab = body_box(a, PROFILE)
    b0 = brick(b_kind, (0.0, 0.0, 0.0), b_yaw)
    bb = body_box(b0, PROFILE)
    half = [(bb[k + 3] - bb[k]) / 2 for k in range(2)]
    pos = list(a.pos)
    if axis == 2:
        pos[2] = ab[5] + gap if sign > 0 else ab[2] - LH - gap
        pos[0] += lateral[0]
        pos[1] += lateral[1]
    else:
        pos[axis] = ab[axis + 3] + gap + half[axis] if sign > 0 else ab[axis] - gap - half[axis]
        other = 1 - axis
        pos[other] += lateral[0]
        pos[2] += dz
    return brick(b_kind, pos, b_yaw, name="B")


@pytest.mark.parametrize("axis, sign", SIDES)
@pytest.mark.parametrize("gap", GAPS)
@pytest.mark.parametrize("a_kind, b_kind, yaw", [("brick_4x2", "brick_4x2", 0), ("brick_4x2", "brick_2x2", 90),
                                                ("brick_2x2", "brick_4x2", 270)])
def test_face_placements(axis, sign, gap, a_kind, b_kind, yaw):
    a = on_lattice(a_kind, 0, 3, -2, layer=1)
    b = place_at_face(a, b_kind, yaw, axis, sign, gap, lateral=(P / 2, P / 2))
    pen = penetration(body_box(a, PROFILE), body_box(b, PROFILE))
    assert pen == pytest.approx(-gap, abs=1e-15)  # the lateral shift keeps the other axes overlapping deeper
    want = {(0, 1)} if -gap > TOL else set()
    assert box_verdict([a, b]) == fcl_verdict([a, b]) == want


# --- fcl verdict: property ------------------------------------------------------------------------------

OFFSETS = (0.0, 1e-4, -1e-4, 2e-4, -2e-4, 5e-4, -5e-4, 1e-3, 0.5 * P)  # 2e-4 = body gap: neighbours touch
Z_OFFSETS = (0.0, 1e-4, -1e-4, 5e-4, -5e-4, 0.5 * LH)
FACE_GAPS = (1e-4, 0.0, -5e-4, 1e-4, 0.0, -1e-4, 2e-4, -1e-3)  # 0.1 mm near-miss, touching, overlaps


@st.composite
def scenes(draw):
    """2-6 bricks: on the lattice (plus near-miss/touching/overlap offsets) or deliberately at another's face."""
    n = draw(st.integers(2, 6))
    out: list[Brick] = []
    for idx in range(n):
        kind = draw(st.sampled_from(TYPES))
        yaw = draw(st.sampled_from(YAWS))
        # the second brick is always placed at the first one's face, so every scene has a deliberate pair
        at_face = idx == 1 or (idx > 1 and draw(st.booleans()))
        if at_face:
            a = out[draw(st.integers(0, idx - 1))] if idx > 1 else out[0]
            axis, sign = draw(st.sampled_from(SIDES))
            gap = draw(st.sampled_from(FACE_GAPS))
            lateral = (draw(st.integers(-4, 4)) * P / 2, draw(st.integers(-4, 4)) * P / 2)
            dz = draw(st.sampled_from(Z_OFFSETS))
            b = place_at_face(a, kind, yaw, axis, sign, gap, lateral, dz)
            event(f"face gap {gap * 1e3:+.1f} mm")
        else:
            b = on_lattice(kind, yaw, draw(st.integers(-3, 3)), draw(st.integers(-3, 3)), draw(st.integers(0, 2)))
            b = b.moved(draw(st.sampled_from(OFFSETS)), draw(st.sampled_from(OFFSETS)),
                        draw(st.sampled_from(Z_OFFSETS)))
        out.append(Brick(f"b{idx}", b.type, b.color, b.pos, b.rotation))
    return out


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenes())
def test_overlap_agrees_with_fcl(bricks):
    boxes = [body_box(b, PROFILE) for b in bricks]
    pens = [penetration(boxes[i], boxes[j]) for i, j in itertools.combinations(range(len(bricks)), 2)]
    # a penetration within half the tolerance of the threshold is a floating-point coin toss; touching
    # faces (0) and near-misses (-0.1 mm) are a full tolerance away and stay in
    assume(all(abs(d - TOL) > TOL / 2 for d in pens))
    for d in pens:
        if abs(d) < 1e-12:
            event("touching faces")
        elif -1.5e-4 < d < 0:
            event("near-miss <= 0.1 mm")
        elif d > TOL:
            event("overlap")
    assert box_verdict(bricks) == fcl_verdict(bricks)


# --- studs inside other bodies ---------------------------------------------------------------------------

def test_seated_brick_takes_the_studs():
    a = on_lattice("brick_4x2", 0, 0, 0)
    assert fcl_stud_body_conflicts([a, a.moved(dz=LH)], PROFILE) == []
    assert fcl_stud_body_conflicts([a, on_lattice("brick_2x2", 90, 1, 0, layer=1)], PROFILE) == []


def test_brick_resting_on_stud_tops_only_touches():
    a = on_lattice("brick_4x2", 0, 0, 0)
    assert fcl_stud_body_conflicts([a, a.moved(dz=LH + PROFILE.stud_height)], PROFILE) == []


@pytest.mark.parametrize("dz", [LH / 2, LH + 0.002, LH - 0.001])
def test_unseated_brick_over_studs_conflicts(dz):
    a = on_lattice("brick_4x2", 0, 0, 0)
    assert fcl_stud_body_conflicts([a, a.moved(dz=dz)], PROFILE) == [(0, 1)]


def test_neighbours_and_far_bricks_do_not_conflict():
    scene = [on_lattice("brick_4x2", 0, 0, 0), on_lattice("brick_4x2", 0, 4, 0),
             on_lattice("brick_2x2", 0, 0, 2, layer=0), on_lattice("brick_2x2", 0, 10, 10, layer=1)]
    assert fcl_stud_body_conflicts(scene, PROFILE) == []
