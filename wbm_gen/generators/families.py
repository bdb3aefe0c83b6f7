"""The registry of tier-family samplers, by name (a tier profile's ``generator.family``)."""

from __future__ import annotations

from typing import Callable

from ..model.errors import ProfileError

#: A sampler: (rng, spec, profile, params, shape) -> Grid, or None when a draw gets stuck.
Sampler = Callable[..., object]

FAMILIES: dict[str, Sampler] = {}


def register(name: str) -> Callable[[Sampler], Sampler]:
    """Decorator: register a sampler under ``name``."""

    def deco(fn: Sampler) -> Sampler:
        FAMILIES[name] = fn
        return fn

    return deco


def sampler(name: str) -> Sampler:
    """The sampler registered as ``name``.

    Raises:
        ProfileError: no such family.
    """
    _register_shipped()
    try:
        return FAMILIES[name]
    except KeyError:
        raise ProfileError(f"unknown generator family {name!r}; known: {', '.join(sorted(FAMILIES))}",
                           hint="set generator.family in the tier profile") from None


def check_families(params) -> None:
    """Refuse a tier profile whose ``generator.family`` names no registered sampler, before any draw.

    Args:
        params: :class:`wbm_gen.generators.params.GeneratorParams` of the tier profile.

    Raises:
        ProfileError: naming the tier profile file and ``$.tiers.N.generator.family``.
    """
    _register_shipped()
    for tier, spec in sorted(params.tiers.items()):
        if spec.family not in FAMILIES:
            raise ProfileError(f"unknown generator family {spec.family!r}; known: {', '.join(sorted(FAMILIES))}",
                               file=params.source, path=f"$.tiers.{tier}.generator.family")


def _register_shipped() -> None:
    from . import column, multicolumn, overhang, stack  # noqa: F401  (they register themselves)
