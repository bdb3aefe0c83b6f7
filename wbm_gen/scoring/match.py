"""Hungarian matching of observed to target bricks inside (type, colour) groups."""

from __future__ import annotations

from collections import defaultdict
from typing import Callable, Sequence

import numpy as np

from ..model.task import Brick


def match_bricks(targets: Sequence[Brick], observed: Sequence[Brick],
                 cost: Callable[[int, int], float]) -> dict[int, int]:
    """Minimum-cost one-to-one matching, only between bricks of the same type and colour.

    Identical bricks (same type and colour) are interchangeable, so two of them
    that swapped places are matched to each other's targets, not reported as
    errors. Counts may differ: surplus targets stay unmatched (missing bricks),
    surplus observations stay unmatched (extra bricks).

    Args:
        targets: Target bricks.
        observed: Observed bricks.
        cost: ``cost(target_index, observed_index)`` (only called within a group).

    Returns:
        Target index -> observed index.
    """
    groups_t: dict[tuple[str, str], list[int]] = defaultdict(list)
    groups_o: dict[tuple[str, str], list[int]] = defaultdict(list)
    for i, b in enumerate(targets):
        groups_t[(b.type, b.color)].append(i)
    for j, b in enumerate(observed):
        groups_o[(b.type, b.color)].append(j)
    out: dict[int, int] = {}
    for key, ti in groups_t.items():
        oj = groups_o.get(key)
        if not oj:
            continue
        m = np.array([[cost(i, j) for j in oj] for i in ti], dtype=float)
        from scipy.optimize import linear_sum_assignment  # scipy is slow to import: only when matching

        rows, cols = linear_sum_assignment(m)
        for r, c in zip(rows, cols):
            out[ti[r]] = oj[c]
    return out
