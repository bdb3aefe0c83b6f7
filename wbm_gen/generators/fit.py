"""Measure the generator parameters on a task set (the release).

The ``generator: measured:`` section of each tier in
``wbm_gen/data/tiers/released.yaml`` is this output: run
``python -m wbm_gen.generators.fit $WBM_DATASET`` to print it per tier; a
test (``tests/generators/test_fidelity.py``) holds the shipped profile equal
to what it measures, so no number in it is tuned by hand.
``--calibrate TIER DATASET [ROUNDS]`` derives a tier's ``calibration`` weights.
"""

from __future__ import annotations

import sys
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

from ..model.geometry import GridLayout, stud_rect
from ..model.profile import WorkspaceProfile, load_profile
from ..model.task import load_task
from .params import brick_key, ratio_label as _ratio  # one spelling of ratios in keys

#: Layer groups the distributions are measured per: the ground, layer 1, and everything above.
GROUPS = (0, 1, 2)


def _group(layer: int) -> int:
    return min(layer, 2)




def brick_keys(task, profile: WorkspaceProfile) -> list[str]:
    """Per brick of a task's target, its calibration key: ``"<group> <type>"`` on the ground,
    ``"<group> <type> <support ratio> <supporters>"`` above (the measured ``support`` keys)."""
    lay = GridLayout.of(task.blocks, profile)
    return [brick_key(_group(lay.layers[i]), b.type, lay.supported_fraction(i), len(lay.supporters(i)))
            for i, b in enumerate(task.blocks)]


def calibrate(tier: int, dataset: str | Path, n: int = 400, seed: int = 0, rounds: int = 1,
              profile: WorkspaceProfile | None = None) -> dict[str, Any]:
    """Derive calibration weights for a tier: generate ``n`` tasks with the current weights,
    compare per-brick key frequencies with the release, and scale each weight by
    release / generated (add-one smoothed, clipped to [0.25, 4]). Returns the
    ``calibration`` weights to paste into the tier's ``generator`` section, and
    ``tvd_before_last_update``, the total-variation distance of the generated key
    frequencies from the release's under the weights in force before the last update.
    """
    from dataclasses import replace

    from .params import load_generator_params
    from .task import generate_task

    profile = profile or load_profile()
    params = load_generator_params()
    release = Counter(k for f in sorted((Path(dataset) / "benchmark_tasks" / f"tier{tier}").glob("*.yaml"))
                      for k in brick_keys(load_task(f), profile))
    spec = params.tiers[tier]
    weights = dict(spec.calibration)
    for _ in range(rounds):
        p = replace(params, tiers={**params.tiers, tier: replace(spec, calibration=dict(weights))})
        tasks = [generate_task(tier, seed, i, profile, params=p).task for i in range(1, n + 1)]
        gen = Counter(k for t in tasks for k in brick_keys(t, profile))
        keys = set(gen) | set(release)
        nr, ng = sum(release.values()), sum(gen.values())
        for k in keys:
            ratio = ((release[k] + 1) / (nr + len(keys))) / ((gen[k] + 1) / (ng + len(keys)))
            weights[k] = round(min(4.0, max(0.25, weights.get(k, 1.0) * ratio)), 3)
        tvd = 0.5 * sum(abs(release[k] / nr - gen[k] / ng) for k in keys)
    return {"calibration": dict(sorted(weights.items())), "tvd_before_last_update": round(tvd, 4)}


def measure_tier(files: list[Path], profile: WorkspaceProfile) -> dict[str, Any]:
    """Distributions of one tier's tasks (their meaning: :class:`wbm_gen.generators.params.TierSpec`)."""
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

    from ..model.dataset import default_dataset

    args = sys.argv[1:] if argv is None else argv
    if args and args[0] == "--calibrate":
        tier, dataset = int(args[1]), args[2]
        print(json.dumps(calibrate(tier, dataset, rounds=int(args[3]) if len(args) > 3 else 1), indent=1))
        return 0
    print(json.dumps(measure(args[0] if args else default_dataset()), indent=1))
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
