"""Tier-4 family ``overhang``: assemblies with overhangs and bridges whose support relations make order matter."""

from __future__ import annotations

from dataclasses import replace

from .families import register
from .structure import sample_structure


@register("overhang")
def sample(rng, spec, profile, params, shape):
    """A multicolumn assembly with at least one brick overhanging (< 100 % supported).

    Bridges (bricks resting on several bricks) and overhangs come from the measured
    (type, support ratio, supporters) draw; a draw without any overhang is refused.
    """
    g = sample_structure(rng, replace(spec, ground_touching=True), profile, params, shape)
    if g is None:
        return None
    if not any(s.layer > 0 and g.support(s) < 1.0 for s in g.slots):
        return None
    return g
