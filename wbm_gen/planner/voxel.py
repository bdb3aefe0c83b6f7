"""Voxel state on the stud grid and the static relations the ABD search reads from it.

The target is rasterised into a grid ``V[i, j, k]`` (stud cell ``(i, j)`` of
the profile's lattice, layer ``k``) whose cells hold a brick index or -1. The
relations the search needs never change while bricks are removed, because
bricks never move; only *which* bricks are present changes. So every relation
is computed once, as a bitmask over brick indices (bit ``p`` = brick ``p``), and
a search state is just the bitmask of the bricks still in the structure:

* ``supporters[p]``: bricks one layer below sharing a stud cell with ``p`` (``p`` rests on them);
* ``above[p]``: bricks on any higher layer sharing a stud column with ``p``
  (``p`` cannot leave, or be placed, while one of them is there);
* ``linked[p]``: stud-connected neighbours (supporters and the bricks resting on ``p``);
* ``grasp_masks[p]``: per predefined grasp of ``p``, the bricks whose bodies the
  finger volumes penetrate (``wbm_gen.model.grasp.blockers``; the fingers come down
  from above, so the volumes reach from the grip height up without bound);
* ``engaged[p]``: the stud cells of ``p`` that sit on a brick below (its press region).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator, Sequence

import numpy as np

from ..model.errors import TaskError
from ..model.geometry import GridLayout, body_box, grid_error
from ..model.grasp import Grasp, blockers, grasps
from ..model.profile import WorkspaceProfile
from ..model.task import Brick, Task

Cell = tuple[int, int]


def bits(mask: int) -> Iterator[int]:
    """Indices of the set bits of ``mask``, lowest first."""
    while mask:
        low = mask & -mask
        yield low.bit_length() - 1
        mask ^= low


def flood(seed: int, within: int, adjacency: Sequence[int]) -> int:
    """Mask of the bricks of ``within`` reachable from ``seed`` through ``adjacency`` (brick -> neighbour mask)."""
    comp = frontier = seed
    while frontier:
        nb = 0
        f = frontier
        while f:
            low = f & -f
            nb |= adjacency[low.bit_length() - 1]
            f ^= low
        frontier = nb & within & ~comp
        comp |= frontier
    return comp


def names_of(mask: int, names: Sequence[str]) -> tuple[str, ...]:
    """Brick names of the bits of ``mask``, in brick-index order."""
    return tuple(names[i] for i in bits(mask))


@dataclass(frozen=True)
class Structure:
    """A target rasterised on the stud grid, with its static relations as bitmasks.

    Build it with :meth:`of`. All masks are Python ints over brick indices
    (file order of ``blocks``).

    Attributes:
        bricks: The target bricks.
        profile: The workspace profile used.
        layers: Layer per brick.
        cells: Stud cells per brick.
        origin: Grid index of voxel (0, 0, 0) as (i, j).
        voxels: ``V[i, j, k]`` = brick index or -1 (the full target).
        supporters, above, linked: See the module docstring.
        grasp_masks: Per brick, ``(grasp, blocker mask)`` for each grasp that fits the gripper.
        engaged: Per brick, its stud cells that rest on a brick below.
        ground: Mask of the layer-0 bricks.
        overlaps: Pairs of bricks sharing a voxel (a malformed target).
    """

    bricks: tuple[Brick, ...]
    profile: WorkspaceProfile
    layers: tuple[int, ...]
    cells: tuple[tuple[Cell, ...], ...]
    origin: Cell
    voxels: np.ndarray
    supporters: tuple[int, ...]
    above: tuple[int, ...]
    linked: tuple[int, ...]
    grasp_masks: tuple[tuple[tuple[Grasp, int], ...], ...]
    engaged: tuple[tuple[Cell, ...], ...]
    ground: int
    overlaps: tuple[tuple[int, int], ...]

    @property
    def n(self) -> int:
        return len(self.bricks)

    @property
    def full(self) -> int:
        """Mask of every brick (the finished target)."""
        return (1 << len(self.bricks)) - 1

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(b.name for b in self.bricks)

    @classmethod
    def of(cls, task: Task | Sequence[Brick], profile: WorkspaceProfile) -> "Structure":
        """Rasterise a task's ``blocks`` (or a brick list) and derive its relations.

        Raises:
            TaskError: a brick has a type the profile's catalog does not know, or is off the stud
                grid (the search would silently snap it).
        """
        bricks = tuple(task.blocks if isinstance(task, Task) else task)
        for idx, b in enumerate(bricks):
            if b.type not in profile.brick_types:
                raise TaskError(f"brick {b.name!r} has type {b.type!r}, not in the profile's catalog "
                                f"{sorted(profile.brick_types)}", file=getattr(task, "path", None),
                                path=f"$.blocks[{idx}].type")
            why = grid_error(b, profile)
            if why:
                raise TaskError(f"brick {b.name!r} {why}; the solver needs every brick on the stud grid",
                                file=getattr(task, "path", None), path=f"$.blocks[{idx}]",
                                hint="'wbm-gen validate' lists every problem of the file")
        n = len(bricks)
        layout = GridLayout.of(bricks, profile)
        layers, cells = layout.layers, layout.cells
        if n:
            i0 = min(i for cc in cells for i, _ in cc)
            j0 = min(j for cc in cells for _, j in cc)
            i1 = max(i for cc in cells for i, _ in cc)
            j1 = max(j for cc in cells for _, j in cc)
            k0 = min(0, min(layers))
            k1 = max(layers)
        else:
            i0 = j0 = i1 = j1 = k0 = k1 = 0
        # negative layers (below the plate) are kept in the grid so nothing is silently dropped
        voxels = np.full((i1 - i0 + 1, j1 - j0 + 1, k1 - k0 + 1), -1, dtype=np.int32)
        overlaps: set[tuple[int, int]] = set()
        for p, (k, cc) in enumerate(zip(layers, cells)):
            for (i, j) in cc:
                cur = int(voxels[i - i0, j - j0, k - k0])
                if cur >= 0:
                    overlaps.add((min(cur, p), max(cur, p)))
                else:
                    voxels[i - i0, j - j0, k - k0] = p

        # Relations are read off the voxel columns. An overlapping target keeps only the first brick
        # of a shared voxel; the solver rejects such a target before searching (see ``overlaps``).
        vox = voxels.tolist()  # nested lists: element access is ~20x faster than on the array
        supporters, above, engaged = [], [], []
        for p in range(n):
            k = layers[p] - k0
            sup = col = 0
            eng = []
            for (i, j) in cells[p]:
                column = vox[i - i0][j - j0]
                if k >= 1 and column[k - 1] >= 0:
                    sup |= 1 << column[k - 1]
                    eng.append((i, j))
                for q in column[k + 1:]:
                    if q >= 0:
                        col |= 1 << q
            supporters.append(sup)
            engaged.append(tuple(eng))
            above.append(col)
        dependents = [0] * n
        for p in range(n):
            for q in bits(supporters[p]):
                dependents[q] |= 1 << p
        linked = tuple(supporters[p] | dependents[p] for p in range(n))
        boxes = [body_box(b, profile) for b in bricks]
        tol = profile.tolerances.contact
        gmasks = []
        for p, b in enumerate(bricks):
            row = []
            for g in grasps(b, profile):
                # cheap bounds pre-filter, then the model's exact blockers() on the few survivors
                near = []
                for q, bx in enumerate(boxes):
                    if q != p and any(f[0] < bx[3] and bx[0] < f[3] and f[1] < bx[4] and bx[1] < f[4]
                                      and f[2] < bx[5] and bx[2] < f[5] for f in g.fingers):
                        near.append((q, bx))
                m = 0
                for q in blockers(g, near, tol):
                    m |= 1 << q
                row.append((g, m))
            gmasks.append(tuple(row))
        ground = 0
        for p in range(n):
            if layers[p] == 0:
                ground |= 1 << p
        return cls(bricks=bricks, profile=profile, layers=tuple(layers), cells=tuple(cells), origin=(i0, j0),
                   voxels=voxels, supporters=tuple(supporters), above=tuple(above), linked=linked,
                   grasp_masks=tuple(gmasks), engaged=tuple(engaged), ground=ground,
                   overlaps=tuple(sorted(overlaps)))

    def component(self, start: int, within: int) -> int:
        """Mask of the bricks of ``within`` stud-connected to any brick of ``start``."""
        return flood(start & within, within, self.linked)


class VoxelState:
    """A state of the (dis)assembly: the target's voxels minus the bricks removed so far.

    Attributes:
        structure: The static :class:`Structure`.
        mask: Bitmask of the bricks still present.
    """

    __slots__ = ("structure", "mask")

    def __init__(self, structure: Structure, mask: int | None = None):
        self.structure = structure
        self.mask = structure.full if mask is None else mask

    @classmethod
    def of(cls, task: Task, profile: WorkspaceProfile) -> "VoxelState":
        """The finished target of ``task`` as a state."""
        return cls(Structure.of(task, profile))

    def __contains__(self, p: int) -> bool:
        return bool(self.mask >> p & 1)

    def __len__(self) -> int:
        return self.mask.bit_count()

    def present(self) -> list[int]:
        """Indices of the bricks still present."""
        return list(bits(self.mask))

    def without(self, p: int) -> "VoxelState":
        """The state after removing brick ``p``."""
        return VoxelState(self.structure, self.mask & ~(1 << p))

    def grid(self) -> np.ndarray:
        """``V[i, j, k]``: brick index or -1, with removed bricks cleared."""
        v = self.structure.voxels
        keep = np.array([bool(self.mask >> p & 1) for p in range(self.structure.n)] + [False], dtype=bool)
        # index -1 maps to the trailing False entry, so empty cells stay empty
        return np.where(keep[v], v, -1)
