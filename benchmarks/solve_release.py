"""Benchmark: certifying the released set against loading + schema-validating it, and growth with size.

Run: ``python benchmarks/solve_release.py [--dataset DIR] [--repeat N] [--press-model M]``.

Prints, for the 400 released tasks, the time to load and schema-validate them
(``wbm_gen.model.load_task`` + ``jsonschema`` against ``schema/task.schema.json``
when that schema exists, else loading alone), the time to certify them with
``wbm_gen.planner.solve`` (no order counting), their ratio (target <= 2), and
the per-tier median planning time (Tier-4 target <= 5 ms). Then it certifies
generated 12-, 24- and 48-brick structures (random stacking on the stud grid
with >= 50 % support, seeded ``numpy.random.Generator``) and prints time
against brick count (48-brick target < 1 s). Each figure is the median of
``--repeat`` runs; the machine this was written on has 2 noisy cores.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from wbm_gen.model.dataset import default_dataset
from wbm_gen.model import Brick, load_profile, load_task, make_task
from wbm_gen.planner import solve

ROOT = Path(__file__).resolve().parents[1]


def schema_validator():
    """A jsonschema validator for task files, or None if the schema is not there."""
    path = ROOT / "schema" / "task.schema.json"
    if not path.is_file():
        return None
    import jsonschema

    schema = json.loads(path.read_text(encoding="utf-8"))
    return jsonschema.validators.validator_for(schema)(schema)


def load_and_validate(files, validator) -> tuple[float, list]:
    t0 = time.perf_counter()
    tasks = []
    for f in files:
        t = load_task(f)
        if validator is not None:
            for _ in validator.iter_errors(t.document.data):
                pass
        tasks.append(t)
    return time.perf_counter() - t0, tasks


def certify(tasks, profile, model) -> tuple[float, list]:
    t0 = time.perf_counter()
    plans = [solve(t, profile, model) for t in tasks]
    return time.perf_counter() - t0, plans


def random_structure(n: int, rng: np.random.Generator, profile, side: int) -> list[Brick]:
    """``n`` bricks dropped at random cells of a ``side`` x ``side`` patch; each lands on what is under it
    and is kept only with >= 50 % of its studs supported."""
    kinds = sorted(profile.brick_types)
    colors = profile.colors
    height: dict[tuple[int, int], int] = {}
    bricks: list[Brick] = []
    p = profile.stud_pitch
    ox, oy = profile.lattice_origin
    tries = 0
    while len(bricks) < n:
        tries += 1
        if tries > 100 * n:
            raise RuntimeError("could not place the bricks; enlarge the patch")
        kind = kinds[int(rng.integers(len(kinds)))]
        yaw = int(rng.choice([0, 90]))
        sx, sy = profile.brick_types[kind].studs
        if yaw:
            sx, sy = sy, sx
        i, j = int(rng.integers(0, side - sx + 1)), int(rng.integers(0, side - sy + 1))
        cells = [(i + a, j + b) for a in range(sx) for b in range(sy)]
        k = max(height.get(c, 0) for c in cells)
        if k and sum(height.get(c, 0) == k for c in cells) * 2 < len(cells):
            continue
        idx = len(bricks) + 1
        x = round(ox + (i + sx / 2) * p, 6)
        y = round(oy + (j + sy / 2) * p, 6)
        bricks.append(Brick(f"{profile.brick_types[kind].dims}_brick_{idx}", kind, colors[idx % len(colors)],
                            (x, y, round(k * profile.layer_height, 6)), (0, 0, yaw)))
        for c in cells:
            height[c] = k + 1
    return bricks


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataset", type=Path, default=default_dataset())
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--press-model", default="supported")
    ap.add_argument("--seed", type=int, default=2024)
    ap.add_argument("--structures", type=int, default=10, help="generated structures per size")
    args = ap.parse_args(argv)
    files = sorted((args.dataset / "benchmark_tasks").glob("tier*/task_*.yaml"))
    if len(files) != 400:
        print(f"expected 400 released tasks under {args.dataset}/benchmark_tasks, found {len(files)}", file=sys.stderr)
        return 2
    profile = load_profile()
    validator = schema_validator()
    what = "load + schema-validate" if validator is not None else "load (no task schema found)"
    loads, certs, plans = [], [], None
    for _ in range(args.repeat):
        lt, tasks = load_and_validate(files, validator)
        ct, plans = certify(tasks, profile, args.press_model)
        loads.append(lt)
        certs.append(ct)
    lt, ct = statistics.median(loads), statistics.median(certs)
    print(f"released set: {len(files)} tasks, press model {args.press_model}, median of {args.repeat} runs")
    print(f"  {what:<26} {lt * 1000:8.1f} ms")
    print(f"  {'certify (solve)':<26} {ct * 1000:8.1f} ms")
    print(f"  ratio certify / load       {ct / lt:8.2f}   (target <= 2)")
    by_tier: dict[str, list] = {}
    for f, pl in zip(files, plans):
        by_tier.setdefault(f.parent.name, []).append(pl)
    for tier, pls in sorted(by_tier.items()):
        ms = statistics.median(p.planning_ms for p in pls)
        cert = sum(p.certified for p in pls)
        note = "   (target <= 5 ms)" if tier == "tier4" else ""
        print(f"  {tier}: {cert}/{len(pls)} certified, median planning {ms:.2f} ms{note}")
    print(f"growth: random stacks (>= 50 % support), seed {args.seed}, {args.structures} per size")
    print(f"  {'bricks':>6} {'patch':>7} {'certified':>9} {'median ms':>10} {'max ms':>9} {'median states':>13}")
    rows = [(n, 8 + n // 4) for n in (12, 24, 48)]
    # dense patches: many boxed-in or cantilevered (infeasible) structures, so the time includes the
    # infeasibility witness, which explores every reachable state (up to its budget)
    rows += [(n, 6 + n // 8) for n in (12, 24, 48)]
    for n, side in rows:
        times, states, cert = [], [], 0
        for s in range(args.structures):
            rng = np.random.default_rng(np.random.SeedSequence([args.seed, n, s]))
            task = make_task(random_structure(n, rng, profile, side))
            runs = []
            for _ in range(args.repeat):
                pl = solve(task, profile, args.press_model)
                runs.append(pl.planning_ms)
            times.append(statistics.median(runs))
            states.append(pl.stats.states_explored)
            cert += pl.certified
        print(f"  {n:>6} {f'{side}x{side}':>7} {cert:>6}/{args.structures:<2} {statistics.median(times):>10.1f} "
              f"{max(times):>9.1f} {statistics.median(states):>13g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
