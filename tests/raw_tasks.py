"""Brute-force facts of task files, read as plain YAML dicts, sharing no code with ``wbm_gen``.

The tests that check ``wbm_gen.generators.fit.measure`` and ``wbm_gen.analysis.stats``
compare them with what this module counts. It re-derives everything from the raw
numbers of the files and the constants written below (each with where it comes
from), on purpose without ``wbm_gen.model.geometry``, so a bug there cannot hide
by appearing on both sides:

- a brick's stud cells: a 4x2 has 4 studs along its own x and 2 along y
  (``brick_4x2``), a 2x2 has 2 x 2; at yaw 90 or 270 the two counts swap.
  The brick's ``pos`` is the centre of its stud rectangle, so its lower-left stud
  edge is ``pos - n * PITCH / 2`` and the cell index is that edge over the pitch
  (y measured from the lattice origin 0.004, where every released target's edges
  lie);
- a brick's layer is ``round(z / LAYER)``;
- a brick above layer 0 is supported on a cell if some brick of the layer right
  below has the same cell; its supporters are the distinct such bricks.
"""

from __future__ import annotations

import math
from collections import Counter, defaultdict
from pathlib import Path

import yaml

PITCH = 0.016  # Duplo stud pitch, 2 x LEGO System's 8 mm
LAYER = 0.0191  # the release's layer height: targets sit at z = k * 0.0191
LATTICE_Y0 = 0.004  # released target edges lie on y = 0.004 + j * PITCH (and x = i * PITCH)
BODY_GAP = 0.0002  # a Duplo body is 0.2 mm shorter than n * PITCH (a 4x2 is 63.8 x 31.8 mm)
STUDS = {"brick_4x2": (4, 2), "brick_2x2": (2, 2)}
# bricks per task in the release (README, "Tier sizes")
TIER_BRICKS = {1: (2, 2), 2: (2, 4), 3: (4, 11), 4: (6, 12)}


def read(path: Path) -> dict:
    """The file as plain data."""
    return yaml.safe_load(path.read_text(encoding="utf-8"))


def yaw(b: dict) -> float:
    return float(b["rotation"][2])


def studs(b: dict) -> tuple[int, int]:
    """Stud counts along world x and y."""
    nx, ny = STUDS[b["type"]]
    return (ny, nx) if round(yaw(b) / 90) % 2 else (nx, ny)


def layer(b: dict) -> int:
    return round(b["pos"][2] / LAYER)


def cells(b: dict) -> set[tuple[int, int]]:
    """The lattice cells (i, j) under the brick's studs."""
    nx, ny = studs(b)
    i0 = round((b["pos"][0] - nx * PITCH / 2) / PITCH)
    j0 = round((b["pos"][1] - LATTICE_Y0 - ny * PITCH / 2) / PITCH)
    return {(i0 + a, j0 + c) for a in range(nx) for c in range(ny)}


def support(blocks: list[dict]) -> list[tuple[int, float, int] | None]:
    """Per brick: None on layer 0, else (layer, supported fraction, number of supporters)."""
    ks = [layer(b) for b in blocks]
    cs = [cells(b) for b in blocks]
    out: list[tuple[int, float, int] | None] = []
    for i, b in enumerate(blocks):
        if ks[i] == 0:
            out.append(None)
            continue
        below = [j for j in range(len(blocks)) if ks[j] == ks[i] - 1]
        covered = {c for c in cs[i] if any(c in cs[j] for j in below)}
        supporters = {j for j in below if cs[i] & cs[j]}
        out.append((ks[i], len(covered) / len(cs[i]), len(supporters)))
    return out


def span_studs(blocks: list[dict]) -> float:
    """The larger side, in studs, of the bounding box of all stud cells."""
    allc = set().union(*(cells(b) for b in blocks))
    return max(max(i for i, _ in allc) - min(i for i, _ in allc), max(j for _, j in allc) - min(j for _, j in allc)) + 1


def body_polygon(b: dict):
    """The brick body's footprint as a shapely polygon (rotated by its yaw about its centre)."""
    from shapely import affinity
    from shapely.geometry import box

    nx, ny = STUDS[b["type"]]
    w, h = nx * PITCH - BODY_GAP, ny * PITCH - BODY_GAP
    p = affinity.rotate(box(-w / 2, -h / 2, w / 2, h / 2), yaw(b), origin=(0, 0))
    return affinity.translate(p, b["pos"][0], b["pos"][1])


def min_pick_gap(initial: list[dict]) -> float:
    """Smallest edge-to-edge distance (m) between two initial bodies, computed by shapely."""
    polys = [body_polygon(b) for b in initial]
    return min(polys[i].distance(polys[j]) for i in range(len(polys)) for j in range(i + 1, len(polys)))


def measure_tier(files: list[Path]) -> dict:
    """What ``fit.measure`` reports for one tier, counted here by brute force."""
    shapes, spans, yaws = Counter(), Counter(), Counter()
    types: dict[int, Counter] = defaultdict(Counter)
    sup: dict[int, Counter] = defaultdict(Counter)
    for f in files:
        blocks = read(f)["blocks"]
        per_layer = Counter(layer(b) for b in blocks)
        shapes[" ".join(str(per_layer[k]) for k in range(max(per_layer) + 1))] += 1
        spans[span_studs(blocks)] += 1
        for b, s in zip(blocks, support(blocks)):
            yaws[int(yaw(b)) % 180] += 1
            group = min(layer(b), 2)  # the ground, layer 1, and everything above
            types[group][b["type"]] += 1
            if s is not None:
                sup[group][f"{b['type']} {s[1]} {s[2]}"] += 1  # str(k/8) is exact: "0.5", "0.625", "1.0"
    return {"shapes": dict(shapes), "span_studs": dict(spans), "yaw_weights": dict(yaws),
            "types": {g: dict(c) for g, c in types.items()}, "support": {g: dict(c) for g, c in sup.items()}}


def task_facts(data: dict) -> dict:
    """The per-task quantities ``wbm-gen stats`` counts, derived by hand."""
    blocks = data["blocks"]
    sup = [s for s in support(blocks) if s is not None]
    initial = data.get("initial_blocks")
    return {"bricks": len(blocks),
            # distinct z over the layer height, not the layer() helper: the brief's definition
            "layers": len({round(b["pos"][2] / LAYER, 6) for b in blocks}),
            "ratios": [s[1] for s in sup], "supporters": [s[2] for s in sup],
            "types": [b["type"] for b in blocks], "colors": [b["color"] for b in blocks],
            "yaws": [yaw(b) % 360 for b in blocks], "span": span_studs(blocks),
            "pick_gap": min_pick_gap(initial) if initial and len(initial) >= 2 else None}


def tier_facts(files: list[Path]) -> dict:
    """Per-tier counters of :func:`task_facts` over the files (one file per task)."""
    facts = [task_facts(read(f)) for f in files]
    return {"tasks": len(facts),
            "bricks_per_task": Counter(t["bricks"] for t in facts),
            "layers_per_task": Counter(t["layers"] for t in facts),
            "support_ratio": Counter(r for t in facts for r in t["ratios"]),
            "supporters_per_brick": Counter(s for t in facts for s in t["supporters"]),
            "type": Counter(x for t in facts for x in t["types"]),
            "color": Counter(x for t in facts for x in t["colors"]),
            "yaw": Counter(x for t in facts for x in t["yaws"]),
            "footprint_span_studs": Counter(t["span"] for t in facts),
            # 1-mm bins; a gap of exactly k mm belongs to bin k (1e-9 mm absorbs float noise)
            "min_pick_clearance_mm": Counter(math.floor(t["pick_gap"] * 1000 + 1e-9) for t in facts
                                             if t["pick_gap"] is not None),
            "partial_support_tasks": sum(1 for t in facts if any(r < 1 for r in t["ratios"])),
            "min_pick_gap": min(t["pick_gap"] for t in facts if t["pick_gap"] is not None)}


def stud_graph(blocks: list[dict]):
    """networkx graph of the bricks: an edge where bricks of adjacent layers share a stud cell."""
    import networkx as nx

    g = nx.Graph()
    g.add_nodes_from(range(len(blocks)))
    ks = [layer(b) for b in blocks]
    cs = [cells(b) for b in blocks]
    g.add_edges_from((i, j) for i in range(len(blocks)) for j in range(i + 1, len(blocks))
                     if abs(ks[i] - ks[j]) == 1 and cs[i] & cs[j])
    return g


def shared_cells(blocks: list[dict]) -> list[tuple[int, int]]:
    """Pairs of bricks on one layer that claim the same stud cell (on the lattice: bodies that overlap)."""
    ks = [layer(b) for b in blocks]
    cs = [cells(b) for b in blocks]
    return [(i, j) for i in range(len(blocks)) for j in range(i + 1, len(blocks)) if ks[i] == ks[j] and cs[i] & cs[j]]
