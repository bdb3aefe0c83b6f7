"""Tier-1 family ``stack``: a centred vertical stack of bricks of one type and one yaw."""

from __future__ import annotations

from dataclasses import replace

from .families import register
from .structure import sample_structure


@register("stack")
def sample(rng, spec, profile, params, shape):
    """Each brick exactly on the one below, all centred on the plate centre."""
    return sample_structure(rng, replace(spec, same_type=True, same_yaw=True, centered=True), profile, params, shape)
