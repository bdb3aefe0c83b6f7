"""Tier-3 family ``multicolumn``: connected multi-column assemblies, every upper brick >= 50 % supported."""

from __future__ import annotations

from dataclasses import replace

from .families import register
from .structure import sample_structure


@register("multicolumn")
def sample(rng, spec, profile, params, shape):
    """Ground bricks touching edge to edge, upper layers placed on the layer below without
    same-layer collisions; the support limit is the profile's (50 %)."""
    return sample_structure(rng, replace(spec, ground_touching=True), profile, params, shape)
