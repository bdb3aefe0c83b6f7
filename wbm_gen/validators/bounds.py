"""Check ``bounds``: targets on the plate, on layers and on the stud lattice; initial bricks in the pick area."""

from __future__ import annotations

from ..model.geometry import (body_corners, footprint, is_quarter_turn, lattice_offsets, layer_of, layer_offset,
                              quarter_turn_offset, stud_rect)
from ..model.profile import Limits, Rect, WorkspaceProfile
from ..model.task import INITIAL, Task
from .base import Finding, error, mm, where

CHECK = "bounds"


def _outside(inner: Rect, outer: Rect) -> float:
    """How far (m) ``inner`` reaches past ``outer`` (<= 0 when contained)."""
    return max(outer.xmin - inner.xmin, inner.xmax - outer.xmax, outer.ymin - inner.ymin, inner.ymax - outer.ymax)


def check_bounds(task: Task, profile: WorkspaceProfile, limits: Limits | None = None) -> list[Finding]:
    """Targets: inside the assembly plate, z on a layer, x/y on the lattice, yaw k*90, roll = pitch = 0.
    Initial bricks: footprint inside the pick area's plates.

    Args:
        task: The task.
        profile: Plates, grid and tolerances.
        limits: Unused (no tunable limit); accepted for a uniform signature.
    """
    tol = profile.tolerances
    out: list[Finding] = []
    plate = profile.assembly_plate
    for i, b in enumerate(task.blocks):
        rot = where(task, i, key="rotation")
        if abs(b.rotation[0]) > tol.angle or abs(b.rotation[1]) > tol.angle:
            out.append(error(CHECK, f"{b.name}: roll/pitch are {b.rotation[0]:g}/{b.rotation[1]:g} deg; target bricks "
                                    "must stand upright (roll = pitch = 0)", bricks=[b.name],
                             value=max(abs(b.rotation[0]), abs(b.rotation[1])), limit=0.0, location=rot))
        off = quarter_turn_offset(b.yaw)
        if off > tol.angle:
            out.append(error(CHECK, f"{b.name}: yaw {b.yaw:g} deg is not a multiple of 90 (off by {off:g} deg)",
                             bricks=[b.name], value=off, limit=tol.angle, location=rot))
        pos = where(task, i, key="pos")
        z = b.pos[2]
        dz = layer_offset(z, profile)
        k = layer_of(z, profile)
        if k < 0:
            out.append(error(CHECK, f"{b.name}: z = {z:g} m is below the assembly plate (z = {profile.assembly_z:g})",
                             bricks=[b.name], value=z, limit=profile.assembly_z, location=pos))
        elif dz > tol.layer:
            out.append(error(CHECK, f"{b.name}: z = {z:g} m is {mm(dz)} off layer {k} "
                                    f"(layers at multiples of {profile.layer_height:g} m)",
                             bricks=[b.name], value=dz, limit=tol.layer, location=pos))
        ex, ey = lattice_offsets(b, profile)
        if max(ex, ey) > tol.lattice:
            out.append(error(CHECK, f"{b.name}: footprint is off the stud lattice by {mm(ex)} in x, {mm(ey)} in y "
                                    f"(edges on x = {profile.lattice_origin[0]:g} + i*{profile.stud_pitch:g}, "
                                    f"y = {profile.lattice_origin[1]:g} + j*{profile.stud_pitch:g})",
                             bricks=[b.name], value=max(ex, ey), limit=tol.lattice, location=pos))
        past = _outside(stud_rect(b, profile), plate)
        if past > tol.lattice:
            out.append(error(CHECK, f"{b.name}: footprint reaches {mm(past)} past the assembly plate "
                                    f"(x {plate.xmin:.3f}..{plate.xmax:.3f}, y {plate.ymin:.3f}..{plate.ymax:.3f})",
                             bricks=[b.name], value=past, limit=0.0, location=pos))
    if task.initial_blocks:
        area = grown = None
        for i, b in enumerate(task.initial_blocks):
            if is_quarter_turn(b.yaw, profile) and any(r.contains(footprint(b, profile), tol.lattice)
                                                           for r in profile.pick_plates):
                continue  # the common case, decided without shapely
            if area is None:
                from shapely.geometry import Point, box
                from shapely.ops import unary_union

                area = unary_union([box(r.xmin, r.ymin, r.xmax, r.ymax) for r in profile.pick_plates])
                grown = area.buffer(tol.lattice)
            poly = _rotated_footprint(b, profile)
            if not grown.covers(poly):
                reach = max(area.distance(Point(c)) for c in poly.exterior.coords)
                out.append(error(CHECK, f"{b.name}: initial brick lies {mm(reach)} outside the pick area "
                                        f"(bounds x {area.bounds[0]:.3f}..{area.bounds[2]:.3f}, "
                                        f"y {area.bounds[1]:.3f}..{area.bounds[3]:.3f})",
                                 bricks=[b.name], value=reach, limit=0.0,
                                 location=where(task, i, INITIAL, "pos")))
    return out


def _rotated_footprint(brick, profile):
    """The body footprint as a shapely polygon at the brick's exact yaw (initial bricks may be at any yaw)."""
    from shapely.geometry import Polygon

    return Polygon(body_corners(brick, profile))
