"""Sub-assemblies: parts of a state that can be taken apart independently of the rest.

Definition used here. Two bricks *interact* when one's checks can depend on
the other's presence: they are stud-connected (one rests on the other), one
lies in a stud column above the other, or one's body is in a finger volume of
one of the other's grasps. A *sub-assembly* of a state ``S`` is a non-empty
``A`` ⊆ ``S`` with no interaction between ``A`` and ``S \\ A``; the minimal ones
are the connected components of the interaction graph restricted to ``S``.

Why it is exact. For ``p`` in ``A`` every check of :mod:`wbm_gen.planner.checks`
reads only bricks that interact with ``p`` (top-down: bricks above; reachable:
finger blockers; press stability: the stud-connected structure ``p`` joins), so
it gives the same answer in any state whose intersection with ``A`` is the same.
Hence ``S`` can be disassembled iff every sub-assembly can, a plan is the
concatenation of the sub-assemblies' plans, and the number of removal orders
of ``S`` is the multinomial interleaving count times the product of theirs.
This is the paper's ``IsSubassembly``/``BuildSubassembly`` step made precise:
a sub-assembly is processed as a group, and the rest is solved separately.
"""

from __future__ import annotations

from .voxel import Structure, bits, flood


def interaction_masks(structure: Structure) -> tuple[int, ...]:
    """Per brick, the mask of the bricks it interacts with (symmetric, see the module docstring)."""
    s = structure
    n = s.n
    rel = [s.linked[p] | s.above[p] for p in range(n)]
    for p in range(n):
        for _, m in s.grasp_masks[p]:
            rel[p] |= m
    sym = list(rel)
    for p in range(n):
        for q in bits(rel[p]):
            sym[q] |= 1 << p
    return tuple(m & ~(1 << p) for p, m in enumerate(sym))


def subassemblies(state: int, interactions: tuple[int, ...]) -> list[int]:
    """The minimal sub-assemblies of ``state`` as masks, ordered by their lowest brick index."""
    out = []
    rest = state
    while rest:
        comp = flood(rest & -rest, rest, interactions)
        out.append(comp)
        rest &= ~comp
    return out
