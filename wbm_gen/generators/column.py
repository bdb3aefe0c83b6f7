"""Tier-2 family ``column``: a single-support column on a centred base, with stud offsets and overhangs."""

from __future__ import annotations

from dataclasses import replace

from .families import register
from .structure import sample_structure


@register("column")
def sample(rng, spec, profile, params, shape):
    """One brick per layer, each resting on exactly the one below; the base centred on the plate.

    Offsets (the release's +-1 stud, giving 50 % overhangs on a 2x2) come from the
    measured (type, support ratio, supporters) draw; ``within_base`` keeps the
    column above its base as in the release.
    """
    if any(c != 1 for c in shape[0]):
        return None  # a column has one brick per layer
    return sample_structure(rng, replace(spec, single_supporter=True, centered=True), profile, params, shape)
