"""What the world's modules and the robots attached to it share: the mujoco import, number precision, collision bits, default classes."""

from __future__ import annotations

import os
from typing import Any, Iterable

from .params import SimParams

#: Collision bits: 1 a brick's structure, 2 a brick's grip hull (only pads touch it), 4 the static world
#: (pads and bricks touch it). A geom touches another when one's contype meets the other's conaffinity.
BRICK, HULL, STATIC = 1, 2, 4
#: RGBA of a fingertip pad (the hand's and the Panda's).
PAD_RGBA = (0.15, 0.15, 0.15, 1.0)


def import_mujoco():
    """Import mujoco, defaulting ``MUJOCO_GL`` to ``egl`` (headless) first, as rendering needs it set before import."""
    os.environ.setdefault("MUJOCO_GL", "egl")
    import mujoco

    return mujoco


def g6(x: float) -> float:
    """``x`` at 6 significant digits: the precision of every number the scene was tuned and certified with."""
    return float(f"{float(x):.6g}")


def g6v(values: Iterable[float]) -> list[float]:
    """Each of ``values`` at 6 significant digits (:func:`g6`)."""
    return [g6(v) for v in values]


def pad_geom(params: SimParams) -> dict[str, Any]:
    """Contact attributes of a fingertip pad (``gripper.pad_*``): it touches brick grip hulls and the static world.

    A pad has contact priority over a hull, so its own friction and softness are the contact's.
    """
    gp = params.gripper
    return {"contype": HULL, "conaffinity": STATIC, "priority": 1, "friction": g6v(gp["pad_friction"]),
            "solimp": g6v(gp["pad_solimp"]), "solref": g6v(gp["pad_solref"]), "condim": int(params.contact["condim"]),
            "rgba": list(PAD_RGBA)}


def add_classes(spec: Any, params: SimParams) -> dict[str, Any]:
    """Set the spec's main geom defaults (``contact``) and add the world's classes; name -> ``MjsDefault``.

    ``brick`` (ABS density, collides as a brick), ``visual`` (no collision, no mass), ``hull`` (a brick's
    massless, invisible grip hull) and ``static`` (the table, plates and live plate studs).
    """
    c = params.contact
    main = spec.default.geom
    main.condim, main.solref, main.solimp = int(c["condim"]), g6v(c["solref"]), g6v(c["solimp"])
    main.friction = g6v(c["friction"])
    values = {"brick": {"density": float(params.brick["density"])},
              "visual": {"contype": 0, "conaffinity": 0, "group": 1, "mass": 0.0},
              "hull": {"contype": 0, "conaffinity": HULL, "group": 3, "mass": 0.0, "rgba": [0.0, 0.0, 0.0, 0.0]},
              "static": {"contype": BRICK | STATIC, "conaffinity": BRICK}}
    return {name: add_class(spec, name, attrs) for name, attrs in values.items()}


def add_class(spec: Any, name: str, geom: dict[str, Any]) -> Any:
    """Add a default class ``name`` under the main one whose geoms get the attributes ``geom``."""
    cls = spec.add_default(name, spec.default)
    for k, v in geom.items():
        setattr(cls.geom, k, v)
    return cls
