"""Generator parameters as data: the release's measured distributions and stated shape rules."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

from ..model.errors import ProfileError
from ..model.profile import TierProfile, load_tier_profile


@dataclass(frozen=True)
class Dist:
    """A discrete distribution: values and normalised probabilities."""

    values: tuple[Any, ...]
    probs: tuple[float, ...]

    @classmethod
    def of(cls, weights: Mapping[Any, float]) -> "Dist":
        total = float(sum(weights.values()))
        if total <= 0 or any(w < 0 for w in weights.values()):
            raise ValueError(f"distribution {dict(weights)} needs non-negative weights with a positive sum")
        return cls(tuple(weights), tuple(float(w) / total for w in weights.values()))

    def draw(self, rng, allowed=None, weight=None):
        """One value drawn with ``rng``, restricted to ``allowed`` and reweighted by ``weight(value)``
        (renormalised); None if no value is left."""
        vals, ps = self.values, self.probs
        if allowed is not None or weight is not None:
            pairs = [(v, p * (weight(v) if weight else 1.0)) for v, p in zip(vals, ps)
                     if (allowed is None or v in allowed) and p > 0]
            pairs = [(v, p) for v, p in pairs if p > 0]
            if not pairs:
                return None
            vals, ps = zip(*pairs)
            s = sum(ps)
            ps = [p / s for p in ps]
        return vals[int(rng.choice(len(vals), p=ps))]


def ratio_label(r: float) -> str:
    """A support ratio as the keys write it: ``0.5``, ``0.625``, ``1.0``."""
    return f"{r:.3f}".rstrip("0").rstrip(".") if r < 1 else "1.0"


def brick_key(group: int, btype: str, ratio: float = 1.0, supporters: int = 0) -> str:
    """A brick's calibration key: ``"0 <type>"`` on the ground, else
    ``"<group> <type> <support ratio> <supporters>"`` (the measured support keys, prefixed)."""
    return f"0 {btype}" if group == 0 else f"{group} {btype} {ratio_label(ratio)} {supporters}"


@dataclass(frozen=True)
class TierSpec:
    """How one tier is sampled.

    Attributes:
        family: Name of the sampler (see :mod:`wbm_gen.generators.families`).
        shapes: Distribution of per-layer brick counts (bottom first).
        span: Distribution of the largest extent in studs (a per-task maximum), or None.
        yaw: Distribution of yaw (0 or 90).
        types: Per layer group (0 ground, 1, 2 = above) the brick-type distribution.
        support: Per layer group (1, 2) the distribution of (type, support ratio, supporters).
        same_type, same_yaw: Every brick has the ground brick's type / yaw.
        centered: Every brick centred on the plate centre (tier 1) or the ground brick is (tier 2).
        base_type: Type of the (single) ground brick.
        within_base: Upper bricks stay inside the ground brick's footprint.
        single_supporter: Each upper brick rests on exactly one brick.
        start_offset_studs: The first ground brick's centre offset range (+-) from the plate centre.
        ground_touching: Later ground bricks touch an earlier one edge to edge.
        limit_span: Draw a per-task largest extent from ``span``.
        calibration: Per brick key (see :func:`wbm_gen.generators.fit.brick_keys`) a weight that
            multiplies the key's measured probability when it is drawn. The grid cannot always offer
            every key, so drawing the measured distribution alone under-produces the rare ones;
            the weights (``fit --calibrate`` derives them) pull the result onto the release.
    """

    tier: int
    family: str
    shapes: Dist
    yaw: Dist
    types: Mapping[int, Dist]
    support: Mapping[int, Dist]
    span: Dist | None = None
    same_type: bool = False
    same_yaw: bool = False
    centered: bool = False
    base_type: str | None = None
    within_base: bool = False
    single_supporter: bool = False
    start_offset_studs: int = 0
    ground_touching: bool = False
    limit_span: bool = False
    calibration: Mapping[str, float] = field(default_factory=dict)

    def weight(self, group: int):
        """The calibration weight function for keys of a layer group (None: no calibration)."""
        if not self.calibration:
            return None
        cal = self.calibration
        if group == 0:
            return lambda t: cal.get(brick_key(0, t), 1.0)
        return lambda k: cal.get(brick_key(group, *k), 1.0)

    def types_at(self, layer: int) -> Dist:
        return self.types.get(min(layer, 2)) or self.types[max(self.types)]

    def support_at(self, layer: int) -> Dist | None:
        return self.support.get(min(layer, 2)) or (self.support[max(self.support)] if self.support else None)


@dataclass(frozen=True)
class PickSlots:
    origin: tuple[float, float]
    step: tuple[float, float]
    grid: tuple[int, int]
    jitter: float
    decimals: int
    yaw: int

    @property
    def capacity(self) -> int:
        return self.grid[0] * self.grid[1]


@dataclass(frozen=True)
class GeneratorParams:
    tiers: Mapping[int, TierSpec]
    pick: PickSlots
    center: tuple[float, float]
    decimals: int
    source: str | None = field(default=None, compare=False)


_RULES = {"same_type": bool, "same_yaw": bool, "centered": bool, "base_type": str, "within_base": bool,
          "single_supporter": bool, "start_offset_studs": int, "ground_touching": bool,
          "limit_span": bool}


def _tier(t: Any, spec: Mapping[str, Any]) -> TierSpec:
    m = spec["measured"]
    shapes = {tuple(int(x) for x in str(k).split()): v for k, v in m["shapes"].items()}
    if any(not s or min(s) < 1 for s in shapes):
        raise ValueError(f"tier {t}: shapes need a positive brick count on every layer")
    support = {int(g): Dist.of({(k.split()[0], float(k.split()[1]), int(k.split()[2])): v for k, v in d.items()})
               for g, d in m.get("support", {}).items()}
    rules = {}
    for k, v in (spec.get("rules") or {}).items():
        if k not in _RULES:
            raise ValueError(f"tier {t}: unknown rule {k!r} (known: {', '.join(_RULES)})")
        rules[k] = _RULES[k](v)
    return TierSpec(tier=int(t), family=str(spec.get("family", "multicolumn")), shapes=Dist.of(shapes),
                    yaw=Dist.of({int(k): v for k, v in m["yaw_weights"].items()}),
                    types={int(g): Dist.of(dict(d)) for g, d in m["types"].items()}, support=support,
                    span=Dist.of({int(k): v for k, v in m["span_studs"].items()}) if "span_studs" in m else None,
                    calibration={str(k): float(v) for k, v in (spec.get("calibration") or {}).items()},
                    **rules)


def load_generator_params(tier_profile: str | Path | TierProfile = "released") -> GeneratorParams:
    """The generator settings of a tier profile (``generator`` sections of its YAML).

    Args:
        tier_profile: A :class:`TierProfile`, a shipped name (``released``) or a YAML path.

    Raises:
        LoadError: unreadable or not YAML. ProfileError: malformed, or no generator settings.
    """
    tp = tier_profile if isinstance(tier_profile, TierProfile) else load_tier_profile(tier_profile)
    d = tp.data
    src = tp.source
    shared = d.get("generator")
    if not isinstance(shared, dict):
        raise ProfileError(f"tier profile {tp.name!r} has no 'generator' settings", file=src, path="$.generator",
                           hint="generate with the 'released' tier profile, or add a generator section")
    try:
        ps = shared["pick_slots"]
        pick = PickSlots((float(ps["origin"][0]), float(ps["origin"][1])), (float(ps["step"][0]), float(ps["step"][1])),
                         (int(ps["grid"][0]), int(ps["grid"][1])), float(ps["jitter"]), int(ps["decimals"]),
                         int(ps.get("yaw", 0)))
        tiers = {int(t): _tier(t, spec["generator"]) for t, spec in d["tiers"].items()
                 if isinstance(spec, dict) and "generator" in spec}
        return GeneratorParams(tiers, pick, (float(shared["center"][0]), float(shared["center"][1])),
                               int(shared["decimals"]), src)
    except (KeyError, TypeError, ValueError, IndexError, AttributeError) as exc:
        raise ProfileError(f"malformed generator settings: {exc}", file=src, path="$.generator") from None
