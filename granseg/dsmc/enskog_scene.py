"""The optional [enskog] section of a slab scene (validated here).

    [enskog]    contact0: where chi0 is read for an intruder-gas candidate, as a fraction of
                sigma12 along the collision direction from the intruder's centre: a number
                in [0, 1] (default 1/2, the midpoint of the centres) or "consistent" (the
                fraction for which the tracer's equilibrium force matches the chemical
                potential (7.4); d = 3), see granseg.dsmc.enskog_slab

Spatial Enskog collisions themselves are asked for by effects.dense with system.phi > 0 in
a slab scene; the section only tunes them, and a scene that does not name it does not get it.
"""
from __future__ import annotations

from typing import Any, Mapping

DEFAULTS: dict[str, dict[str, Any]] = {"enskog": {"contact0": 0.5}}


def validate(spec: Mapping[str, Mapping[str, Any]], dense: bool) -> None:
    """Range checks of [enskog] (ValueError naming the key); dense: the point's Scene.dense."""
    if "enskog" not in spec:
        return
    c0 = spec["enskog"]["contact0"]
    ok = c0 == "consistent" or (isinstance(c0, (int, float)) and not isinstance(c0, bool)
                                and 0.0 <= c0 <= 1.0)
    if not ok:
        raise ValueError(f"enskog.contact0 = {c0!r} is invalid; allowed: a number in [0, 1] "
                         "or 'consistent'")
    if "geometry" not in spec or not dense:
        raise ValueError("enskog = {...} is invalid; allowed: only in a slab scene with "
                         "effects.dense = true and system.phi > 0 (spatial Enskog collisions)")
