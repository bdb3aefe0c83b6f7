"""Time `validate` over the 800 released files: median of runs, and the per-file median.

Usage: python benchmarks/validate_release.py [--runs 5] [DATASET]
DATASET defaults to $WBM_DATASET, else ../shared/workbenchmark-dataset.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

from wbm_gen.model.dataset import default_dataset
from wbm_gen.model import load_profile, load_tier_profile
from wbm_gen.validators import expand_paths, validate, validate_file


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dataset", nargs="?", default=str(default_dataset()))
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    files = expand_paths([args.dataset])
    if not files:
        print(f"no task files under {args.dataset}", file=sys.stderr)
        return 2
    profile = load_profile()
    tiers = load_tier_profile("released")
    validate(files[:5], profile, tier_profile=tiers)  # warm caches (schema compile, imports)
    totals = []
    for _ in range(args.runs):
        t0 = time.perf_counter()
        report = validate(files, profile, tier_profile=tiers)
        totals.append(time.perf_counter() - t0)
    per_file = []
    for f in files:
        t0 = time.perf_counter()
        validate_file(f, profile, tier_profile=tiers)
        per_file.append(time.perf_counter() - t0)
    s = report.summary()
    print(f"files: {len(files)}  errors: {s['errors']}  by check: {s['by_check']}")
    print(f"validate all: median {statistics.median(totals):.3f} s over {args.runs} runs "
          f"(min {min(totals):.3f}, max {max(totals):.3f})")
    print(f"per file: median {statistics.median(per_file) * 1000:.2f} ms "
          f"(p90 {sorted(per_file)[int(0.9 * len(per_file))] * 1000:.2f} ms)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
