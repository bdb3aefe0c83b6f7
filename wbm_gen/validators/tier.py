"""Check ``tier``: a task obeys its tier's rules from a tier profile (``released``, ``paper`` or a file)."""

from __future__ import annotations

from ..model.geometry import GridLayout
from ..model.profile import Limits, TierRules, WorkspaceProfile
from ..model.task import Task
from ..model.taskset import tier_from_path  # noqa: F401  (re-exported: the one tier-from-path rule)
from .base import Finding, error, where

CHECK = "tier"
def check_tier(task: Task, profile: WorkspaceProfile, limits: Limits | None = None, *,
               rules: TierRules, profile_name: str = "", layout: GridLayout | None = None) -> list[Finding]:
    """Check the brick count, layer count and shape rules of ``rules`` (see ``wbm_gen/data/tiers``)."""
    bricks = task.blocks
    layout = layout or GridLayout.of(bricks, profile)
    t = rules.tier
    tag = f"tier {t} ({profile_name} profile)" if profile_name else f"tier {t}"
    out: list[Finding] = []
    n = len(bricks)
    if rules.bricks and not (rules.bricks[0] <= n <= rules.bricks[1]):
        out.append(error(CHECK, f"{n} bricks; {tag} allows {rules.bricks[0]}-{rules.bricks[1]}", value=n,
                         limit=rules.bricks[0] if n < rules.bricks[0] else rules.bricks[1], location="$.blocks"))
    nl = len(set(layout.layers))
    if rules.layers and not (rules.layers[0] <= nl <= rules.layers[1]):
        out.append(error(CHECK, f"{nl} layers; {tag} allows {rules.layers[0]}-{rules.layers[1]}", value=nl,
                         limit=rules.layers[0] if nl < rules.layers[0] else rules.layers[1], location="$.blocks"))
    if rules.centered_at:
        cx, cy = rules.centered_at
        for i, b in enumerate(bricks):
            d = max(abs(b.pos[0] - cx), abs(b.pos[1] - cy))
            if d > profile.tolerances.lattice:
                out.append(error(CHECK, f"{b.name}: centre ({b.pos[0]:g}, {b.pos[1]:g}) is not at ({cx:g}, {cy:g}) "
                                        f"as {tag} requires", bricks=[b.name], value=d, limit=0.0,
                                 location=where(task, i, key="pos")))
    if rules.centered_on and rules.max_center_offset is not None:
        cx, cy = rules.centered_on
        for i, b in enumerate(bricks):
            d = max(abs(b.pos[0] - cx), abs(b.pos[1] - cy))
            if d > rules.max_center_offset + profile.tolerances.lattice:
                out.append(error(CHECK, f"{b.name}: centre is {d * 1000:.1f} mm from ({cx:g}, {cy:g}); {tag} allows "
                                        f"{rules.max_center_offset * 1000:.1f} mm", bricks=[b.name], value=d,
                                 limit=rules.max_center_offset, location=where(task, i, key="pos")))
    if rules.same_type and len({b.type for b in bricks}) > 1:
        out.append(error(CHECK, f"mixes brick types {sorted({b.type for b in bricks})}; {tag} uses one type",
                         bricks=[b.name for b in bricks], location="$.blocks"))
    if rules.same_yaw and len({b.yaw % 360 for b in bricks}) > 1:
        out.append(error(CHECK, f"mixes yaws {sorted({b.yaw % 360 for b in bricks})}; {tag} uses one yaw",
                         bricks=[b.name for b in bricks], location="$.blocks"))
    if rules.single_column:
        per_layer: dict[int, list[int]] = {}
        for i, k in enumerate(layout.layers):
            per_layer.setdefault(k, []).append(i)
        for k, idx in sorted(per_layer.items()):
            if len(idx) > 1:
                out.append(error(CHECK, f"layer {k} holds {len(idx)} bricks; {tag} is a single column "
                                        "(one brick per layer)", bricks=[bricks[i].name for i in idx],
                                 value=len(idx), limit=1, location=where(task, idx[1])))
        for i in range(n):
            s = layout.supporters(i)
            if layout.layers[i] > 0 and len(s) > 1:
                out.append(error(CHECK, f"{bricks[i].name}: rests on {len(s)} bricks; in {tag} each brick rests on "
                                        "exactly one", bricks=[bricks[i].name], value=len(s), limit=1,
                                 location=where(task, i)))
    ground = [i for i in range(n) if layout.layers[i] == 0]
    if rules.base_type is not None and ground:
        base = ground[0]
        if len(ground) != 1 or bricks[base].type != rules.base_type:
            out.append(error(CHECK, f"stands on {', '.join(bricks[i].type for i in ground)}; {tag} stands on one "
                                    f"{rules.base_type}", bricks=[bricks[i].name for i in ground],
                             location=where(task, base)))
        elif rules.centered_on is not None:
            cx, cy = rules.centered_on
            d = max(abs(bricks[base].pos[0] - cx), abs(bricks[base].pos[1] - cy))
            if d > profile.tolerances.lattice:
                out.append(error(CHECK, f"{bricks[base].name}: the base is {d * 1000:.1f} mm off ({cx:g}, {cy:g}); "
                                        f"{tag} centres it there", bricks=[bricks[base].name], value=d, limit=0.0,
                                 location=where(task, base, key="pos")))
    if rules.within_base and len(ground) == 1:
        base_cells = set(layout.cells[ground[0]])
        for i in range(n):
            if layout.layers[i] > 0 and not set(layout.cells[i]) <= base_cells:
                out.append(error(CHECK, f"{bricks[i].name}: reaches outside the base's footprint "
                                        f"({bricks[ground[0]].name}); in {tag} every brick stays above it",
                                 bricks=[bricks[i].name], location=where(task, i, key="pos")))
    if rules.min_overhanging_bricks is not None:
        over = sum(1 for i in range(n) if layout.layers[i] > 0 and layout.supported_fraction(i) < 1.0)
        if over < rules.min_overhanging_bricks:
            out.append(error(CHECK, f"{over} bricks overhang (are < 100 % supported); {tag} needs at least "
                                    f"{rules.min_overhanging_bricks}", value=over,
                             limit=rules.min_overhanging_bricks, location="$.blocks"))
    return out
