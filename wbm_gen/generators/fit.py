"""Measure the generator parameters on a task set (the release): ``generators.yaml`` is this output.

Run ``python -m wbm_gen.generators.fit $WBM_DATASET`` to print the ``tiers``
section; a test holds the shipped file equal to what it measures, so no
number in it is tuned by hand.
"""

from __future__ import annotations

import sys
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

from ..model.geometry import GridLayout, stud_rect
from ..model.profile import WorkspaceProfile, load_profile
from ..model.task import load_task

#: Layer groups the distributions are measured per: the ground, layer 1, and everything above.
GROUPS = (0, 1, 2)


def _group(layer: int) -> int:
    return min(layer, 2)


def _ratio(r: float) -> str:
    return f"{r:.3f}".rstrip("0").rstrip(".") if r < 1 else "1.0"


def measure_tier(files: list[Path], profile: WorkspaceProfile) -> dict[str, Any]:
    """Distributions of one tier's tasks (see ``generators.yaml`` for their meaning)."""
    shapes: Counter = Counter()
    spans: Counter = Counter()
    yaws: Counter = Counter()
    types: dict[int, Counter] = defaultdict(Counter)
    support: dict[int, Counter] = defaultdict(Counter)
    for f in files:
        task = load_task(f)
        lay = GridLayout.of(task.blocks, profile)
        shapes[" ".join(str(lay.layers.count(k)) for k in range(max(lay.layers) + 1))] += 1
        rects = [stud_rect(b, profile) for b in task.blocks]
        span = max(max(r.xmax for r in rects) - min(r.xmin for r in rects),
                   max(r.ymax for r in rects) - min(r.ymin for r in rects))
        spans[round(span / profile.stud_pitch)] += 1
        for i, b in enumerate(task.blocks):
            g = _group(lay.layers[i])
            yaws[int(b.yaw) % 180] += 1
            types[g][b.type] += 1
            if g > 0:
                support[g][f"{b.type} {_ratio(lay.supported_fraction(i))} {len(lay.supporters(i))}"] += 1
    return {"shapes": dict(sorted(shapes.items())), "span_studs": dict(sorted(spans.items())),
            "yaw_weights": dict(sorted(yaws.items())),
            "types": {g: dict(sorted(types[g].items())) for g in GROUPS if types[g]},
            "support": {g: dict(sorted(support[g].items())) for g in GROUPS if support[g]}}


def measure(dataset: str | Path, profile: WorkspaceProfile | None = None) -> dict[int, dict[str, Any]]:
    """Per-tier distributions of ``dataset/benchmark_tasks/tierN``."""
    profile = profile or load_profile()
    root = Path(dataset) / "benchmark_tasks"
    out = {}
    for tier_dir in sorted(root.glob("tier*")):
        out[int(tier_dir.name[4:])] = measure_tier(sorted(tier_dir.glob("*.yaml")), profile)
    return out


def main(argv: list[str] | None = None) -> int:  # pragma: no cover - a maintenance tool
    import json

    args = sys.argv[1:] if argv is None else argv
    print(json.dumps(measure(args[0] if args else "../shared/workbenchmark-dataset"), indent=1))
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
