"""Mesh cross-check: bricks as trimesh meshes, and python-fcl collision verdicts to check ``overlap`` against.

The ``overlap`` validator decides on analytic boxes (:func:`wbm_gen.model.geometry.body_box`
and :func:`wbm_gen.model.geometry.penetration`). This module builds the same bodies
as triangle meshes and asks python-fcl, a different algorithm on a different
representation, for the same verdict, so that the two can be tested against
each other.

Tolerance convention (shared with :func:`wbm_gen.validators.overlap.overlapping_pairs`):
two bodies share volume iff they interpenetrate by more than
``profile.tolerances.contact`` on every axis. Here every body is shrunk by
half that tolerance on every side before the collision query: a per-axis
overlap ``d`` of the true bodies becomes ``d - contact`` between the shrunk
ones, so fcl reports a collision exactly when ``d > contact`` on every axis.
Touching faces (``d = 0``) and near-misses (``d < 0``) are then a clear gap of
at least ``contact`` apart and never collide.

trimesh, python-fcl and manifold3d are imported inside the functions, so that
``import wbm_gen.validators`` stays light.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Sequence

from ..model.geometry import body_box, body_half_extents, is_quarter_turn, stud_rect, studs_world
from ..model.profile import WorkspaceProfile
from ..model.rotation import rotate_xy, yaw_cos_sin
from ..model.task import Brick

if TYPE_CHECKING:  # pragma: no cover - typing only
    import trimesh

__all__ = ["DEFAULT_SECTIONS", "brick_body_mesh", "brick_mesh", "brick_stud_meshes", "fcl_overlapping_pairs",
           "fcl_stud_body_conflicts", "meshes_collide"]

#: Facets of a tessellated stud cylinder. The inscribed 128-gon's area is
#: within 4.1e-4 (relative) of the circle's.
DEFAULT_SECTIONS = 128


def _yaw_transform(brick: Brick, z_center: float):
    """4x4 homogeneous transform: rotation by the brick's yaw about z, then translation to (x, y, z_center)."""
    import numpy as np

    c, s = yaw_cos_sin(brick.yaw)
    t = np.eye(4)
    t[:2, :2] = [[c, -s], [s, c]]
    t[:3, 3] = (brick.pos[0], brick.pos[1], z_center)
    return t


def brick_body_mesh(brick: Brick, profile: WorkspaceProfile, *, inset: float = 0.0) -> "trimesh.Trimesh":
    """The brick's body (no studs) as a closed box mesh.

    At a yaw that is a multiple of 90 degrees the vertices are exactly the
    corners of :func:`wbm_gen.model.geometry.body_box` (footprint from
    :func:`~wbm_gen.model.geometry.footprint`, height ``layer_height``, bottom
    face at ``pos[2]``), so the mesh and the analytic box agree to the last
    bit. Any other yaw gives the yaw-0 box rotated about its centre (the
    analytic validators round such a yaw to the nearest quarter turn instead).

    Args:
        brick: The brick.
        profile: Workspace profile (pitch, body gap, layer height).
        inset: Shrink the box by this much (m) on every side; 0 for the true body.

    Returns:
        A watertight 12-triangle box.
    """
    import numpy as np
    import trimesh

    lh = profile.layer_height
    if is_quarter_turn(brick.yaw, profile):
        x0, y0, z0, x1, y1, z1 = body_box(brick, profile)
        lo = np.array([x0 + inset, y0 + inset, z0 + inset])
        hi = np.array([x1 - inset, y1 - inset, z1 - inset])
        unit = trimesh.creation.box()  # corners at +-0.5, outward-wound faces
        # the corners themselves, not centre +- half extent, so the bounds are bit-exact
        return trimesh.Trimesh(np.where(unit.vertices > 0, hi, lo), unit.faces, process=False)
    hx, hy = body_half_extents(brick, profile)
    extents = (2 * (hx - inset), 2 * (hy - inset), lh - 2 * inset)
    return trimesh.creation.box(extents=extents, transform=_yaw_transform(brick, brick.pos[2] + lh / 2))


def _stud_centers(brick: Brick, profile: WorkspaceProfile) -> list[tuple[float, float]]:
    """World (x, y) of every stud centre of the brick."""
    p = profile.stud_pitch
    if is_quarter_turn(brick.yaw, profile):
        r = stud_rect(brick, profile)
        nx, ny = studs_world(brick, profile)
        return [(r.xmin + (a + 0.5) * p, r.ymin + (b + 0.5) * p) for a in range(nx) for b in range(ny)]
    nx, ny = profile.brick_types[brick.type].studs
    out = []
    for a in range(nx):
        for b in range(ny):
            du, dv = rotate_xy((a + 0.5 - nx / 2) * p, (b + 0.5 - ny / 2) * p, brick.yaw)
            out.append((brick.pos[0] + du, brick.pos[1] + dv))
    return out


def brick_stud_meshes(brick: Brick, profile: WorkspaceProfile, *, sections: int = DEFAULT_SECTIONS,
                      inset: float = 0.0) -> list["trimesh.Trimesh"]:
    """The brick's studs: one closed cylinder per stud cell, standing on the body's top face.

    Each cylinder has radius ``stud_radius`` and height ``stud_height``, its
    axis through the centre of a stud cell, its base on the top face
    (``pos[2] + layer_height``). The cylinder is the inscribed ``sections``-gon
    prism, so its volume is ``sections/2 * r^2 * sin(2 pi / sections) * h``.

    Args:
        brick: The brick.
        profile: Workspace profile (pitch, layer height, stud radius and height).
        sections: Facets per cylinder.
        inset: Shrink each stud by this much (m): radius, base and top.

    Returns:
        One mesh per stud, in the order of the stud cells (x-major).
    """
    import trimesh

    r = profile.stud_radius - inset
    h = profile.stud_height - 2 * inset
    zc = brick.pos[2] + profile.layer_height + profile.stud_height / 2
    out = []
    for (x, y) in _stud_centers(brick, profile):
        t = _yaw_transform(brick, zc)
        t[:2, 3] = (x, y)
        out.append(trimesh.creation.cylinder(radius=r, height=h, sections=sections, transform=t))
    return out


def brick_mesh(brick: Brick, profile: WorkspaceProfile, *, sections: int = DEFAULT_SECTIONS) -> "trimesh.Trimesh":
    """The whole brick, body plus studs, as one watertight solid (a manifold3d boolean union).

    Its volume is the body's plus every stud's (the studs only touch the body
    along their base). The union runs in double precision (manifold3d's
    ``Mesh64``; ``trimesh.boolean.union`` would round vertices to float32, a
    0.1 um error at these coordinates). The hollow underside of a real Duplo
    brick is not modelled.

    Args:
        brick: The brick.
        profile: Workspace profile.
        sections: Facets per stud cylinder.

    Returns:
        A watertight mesh.
    """
    import manifold3d
    import numpy as np
    import trimesh

    parts = [brick_body_mesh(brick, profile)] + brick_stud_meshes(brick, profile, sections=sections)
    solids = [manifold3d.Manifold(manifold3d.Mesh64(vert_properties=np.asarray(m.vertices, dtype=np.float64),
                                                    tri_verts=np.asarray(m.faces, dtype=np.uint64)))
              for m in parts]
    out = manifold3d.Manifold.batch_boolean(solids, manifold3d.OpType.Add).to_mesh64()
    return trimesh.Trimesh(np.asarray(out.vert_properties)[:, :3], np.asarray(out.tri_verts, dtype=np.int64))


def _bvh(mesh: "trimesh.Trimesh"):
    import fcl
    import numpy as np

    m = fcl.BVHModel()
    m.beginModel(len(mesh.vertices), len(mesh.faces))
    m.addSubModel(np.asarray(mesh.vertices, dtype=float), np.asarray(mesh.faces, dtype=np.int32))
    m.endModel()
    return m


class _FclBody:
    """A convex mesh with its fcl collision object and the data for a containment test."""

    def __init__(self, mesh: "trimesh.Trimesh"):
        import fcl
        import numpy as np

        self.mesh = mesh
        self.obj = fcl.CollisionObject(_bvh(mesh))
        self.center = np.asarray(mesh.vertices, dtype=float).mean(axis=0)
        tri = np.asarray(mesh.triangles, dtype=float)
        self.normals = np.asarray(mesh.face_normals, dtype=float)
        self.offsets = np.einsum("ij,ij->i", self.normals, tri[:, 0, :])

    def strictly_contains(self, point) -> bool:
        """True if ``point`` is strictly inside the (convex) mesh."""
        import numpy as np

        return bool(np.all(self.normals @ point < self.offsets))


def _collide(a: _FclBody, b: _FclBody) -> bool:
    import fcl

    if fcl.collide(a.obj, b.obj, fcl.CollisionRequest(), fcl.CollisionResult()) > 0:
        return True
    # fcl's mesh-mesh test intersects surfaces (triangle pairs) only: a body
    # wholly inside another has no crossing triangles. For convex solids,
    # interiors meet iff the surfaces meet or one contains the other, and
    # containment puts the inner body's centroid strictly inside the outer.
    return a.strictly_contains(b.center) or b.strictly_contains(a.center)


def meshes_collide(a: "trimesh.Trimesh", b: "trimesh.Trimesh") -> bool:
    """python-fcl verdict for two closed convex meshes: do they touch or intersect?

    fcl's BVH-BVH query reports intersecting (or touching) triangles; a
    containment test on the centroids covers one solid wholly inside the other,
    which has no intersecting triangles.

    Args:
        a: A closed convex mesh.
        b: Another.

    Returns:
        True if the solids touch or share volume.
    """
    return _collide(_FclBody(a), _FclBody(b))


def fcl_overlapping_pairs(bricks: Sequence[Brick], profile: WorkspaceProfile) -> list[tuple[int, int]]:
    """Pairs (i, j), i < j, of bricks whose body meshes collide in python-fcl, with the contact tolerance.

    Every body mesh is shrunk by ``tolerances.contact / 2`` on every side
    (see the module docstring), so the verdict is "interpenetrate by more
    than ``tolerances.contact`` on every axis", the same rule as
    :func:`wbm_gen.validators.overlap.overlapping_pairs`, computed
    independently of it.

    Studs are excluded, as in ``overlap``: the studs of a brick on layer k
    sit inside the hollow underside of the brick on layer k+1, so they
    legitimately occupy space inside that brick's body envelope. (See
    :func:`fcl_stud_body_conflicts` for studs inside any other body.)

    Args:
        bricks: The bricks (e.g. ``task.blocks``).
        profile: Workspace profile (dimensions and ``tolerances.contact``).

    Returns:
        Sorted pairs of brick indices.
    """
    inset = profile.tolerances.contact / 2
    bodies = [_FclBody(brick_body_mesh(b, profile, inset=inset)) for b in bricks]
    return [(i, j) for i in range(len(bodies)) for j in range(i + 1, len(bodies)) if _collide(bodies[i], bodies[j])]


def fcl_stud_body_conflicts(bricks: Sequence[Brick], profile: WorkspaceProfile, *,
                            sections: int = 32) -> list[tuple[int, int]]:
    """Pairs (i, j): a stud of brick i is inside the body of brick j, which is not seated on brick i's layer.

    A brick j whose bottom face is within ``tolerances.layer`` of brick i's
    top face is seated one layer up: brick i's studs go into j's hollow
    underside and are no conflict. Any other body that a stud enters by more
    than ``tolerances.contact`` (studs and bodies both shrunk by half of it,
    as in :func:`fcl_overlapping_pairs`) is a conflict, e.g. a brick half a
    layer up, or one sunk into the layer below. A brick resting on the stud
    tops only touches them and is no conflict. The hollow underside is not
    modelled, so a seated brick is never checked (an off-lattice seated brick
    whose inner tubes would hit the studs is not detected here).

    Args:
        bricks: The bricks.
        profile: Workspace profile.
        sections: Facets per stud cylinder (a coarse prism is enough for a verdict).

    Returns:
        Sorted pairs (stud owner, body owner), i != j.
    """
    inset = profile.tolerances.contact / 2
    bodies = [_FclBody(brick_body_mesh(b, profile, inset=inset)) for b in bricks]
    out = []
    for i, bi in enumerate(bricks):
        top = bi.pos[2] + profile.layer_height
        studs = None
        for j, bj in enumerate(bricks):
            if i == j or abs(bj.pos[2] - top) <= profile.tolerances.layer:
                continue
            if studs is None:
                studs = [_FclBody(m) for m in brick_stud_meshes(bi, profile, sections=sections, inset=inset)]
            if any(_collide(s, bodies[j]) for s in studs):
                out.append((i, j))
    return out
