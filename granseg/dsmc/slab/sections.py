"""The slab sections of a scene: [geometry], [walls], [field] and the optional [enskog]
(validated here).


    [geometry]  kind = "slab" (diffuse walls at z = 0 and z = L) or "periodic" (z periodic,
                no walls: the homogeneous state resolved in cells); length L in mean free
                paths lambda_ref = 1/(sqrt(2) B_d n_ref sigma^(d-1)) of the mean density
                n_ref = 1; cells along z; bulk_margin: the measured bulk starts this many
                local mean free paths (at the rarest gas) from each wall;
                intruder_margin: ... and this many intruder relaxation lengths;
                intruder_start_lambda: half-way through the equilibration the intruders
                are redistributed as n0 ~ n T^(-value) (a guess of Lambda; 0 = the gas)
    [walls]     T_bottom > T_top (units m = 1, T = 1/2 is the homogeneous code's target)
    [field]     g >= 0: gravitational acceleration along -z (both species)

A scene with a [geometry] section of kind slab or periodic runs the slab wing (granseg.dsmc.slab).


    [enskog]    contact0: where chi0 is read for an intruder-gas candidate, as a fraction of
                sigma12 along the collision direction from the intruder's centre: a number
                in [0, 1] (default 1/2, the midpoint of the centres) or "consistent" (the
                fraction for which the tracer's equilibrium force matches the chemical
                potential (7.4); d = 3), see granseg.dsmc.slab.enskog

Spatial Enskog collisions themselves are asked for by effects.dense with system.phi > 0 in
a slab scene; the section only tunes them, and a scene that does not name it does not get it.
"""
from __future__ import annotations

import math
from typing import Any, Mapping

DEFAULTS: dict[str, dict[str, Any]] = {
    "geometry": {"kind": "slab", "length": 60.0, "cells": 300, "bulk_margin": 5.0,
                 "intruder_margin": 3.0, "intruder_start_lambda": 0.0},
    "walls": {"T_bottom": 0.7, "T_top": 0.35},
    "field": {"g": 0.0},
}

#: The optional [enskog] section: it exists only when a scene names it.
ENSKOG_DEFAULTS: dict[str, dict[str, Any]] = {"enskog": {"contact0": 0.5}}

KINDS = ("slab", "periodic")


#: Upper limit of the number of cells (each holds a few numbers per tally; typo guard).
MAX_CELLS = 100_000


def _check(cond: bool, key: str, allowed: str, value: Any) -> None:
    if not cond:
        raise ValueError(f"{key} = {value!r} is invalid; allowed: {allowed}")


def _finite(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def validate(spec: Mapping[str, Mapping[str, Any]]) -> None:
    """Range checks of the slab sections of one resolved point (ValueError naming the key)."""
    g, w, f = spec["geometry"], spec["walls"], spec["field"]
    b, ob = spec["budget"], spec["observables"]
    _check(g["kind"] in KINDS, "geometry.kind", " or ".join(map(repr, KINDS)), g["kind"])
    _check(_finite(g["length"]) and 1.0 <= g["length"] <= 1e5, "geometry.length",
           "a finite number in [1, 1e5] (mean free paths)", g["length"])
    _check(isinstance(g["cells"], int) and not isinstance(g["cells"], bool)
           and 3 <= g["cells"] <= MAX_CELLS, "geometry.cells", f"an integer in [3, {MAX_CELLS}]",
           g["cells"])
    for k in ("bulk_margin", "intruder_margin"):
        _check(_finite(g[k]) and g[k] >= 0, f"geometry.{k}", "a finite number >= 0", g[k])
    _check(_finite(g["intruder_start_lambda"]) and abs(g["intruder_start_lambda"]) <= 10,
           "geometry.intruder_start_lambda", "a finite number in [-10, 10]",
           g["intruder_start_lambda"])
    for k in ("T_bottom", "T_top"):
        _check(_finite(w[k]) and 1e-3 <= w[k] <= 1e3, f"walls.{k}",
               "a finite number in [1e-3, 1e3]", w[k])
    if g["kind"] == "slab":
        _check(w["T_bottom"] >= w["T_top"], "walls.T_bottom", ">= walls.T_top (bottom hotter)",
               w["T_bottom"])
    _check(_finite(f["g"]) and 0 <= f["g"] <= 10.0, "field.g", "a finite number in [0, 10]",
           f["g"])
    _check(not (f["g"] > 0 and g["kind"] == "periodic"), "field.g",
           "0 for geometry.kind = 'periodic' (gravity needs the walls)", f["g"])
    _check(not ob["D0"], "observables.D0", "false in the slab (D0 comes from the homogeneous "
           "DSMC)", ob["D0"])
    _check(b["particles"] >= 2 * g["cells"], "budget.particles",
           ">= 2 * geometry.cells (gas-gas pairs in every cell)", b["particles"])


def validate_enskog(spec: Mapping[str, Mapping[str, Any]], dense: bool) -> None:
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
