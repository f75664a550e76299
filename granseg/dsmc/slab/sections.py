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


    [enskog]    equation: the kinetic equation of the intruder-gas pair the collisions solve,
                "revised" (the paper's, default: chi0 read at c*(omega, phi) of each cell's
                density, so that the tracer's equilibrium force is the gradient of its
                chemical potential (7.4)) or "standard" (chi0 at the midpoint of the centres);
                contact0: a fixed fraction of sigma12 in [0, 1] at which chi0 is read instead
                (experiments: 0.5 is the standard equation, any other value neither);
                see granseg.dsmc.slab.enskog and kinetic_equation below;
                sampler: "chunked" (default: the cells in chunks, a random stream each, in
                parallel) or "serial" (one stream, one sweep over the cells: every stored
                Enskog run was made so), the same collision rule (enskog_sampler below).
    [gas_force] sine: F0 of a static force F(z) = F0 sin(2 pi z/L) along z on the gas only,
                none on the intruders (periodic box: the equilibrium test of the contact
                rule, granseg.dsmc.slab.equilibrium)
    [heating]   profile = "sine", amplitude a in [0, 0.8]: the periodic box's thermostat
                strength xi^2 (1 + a sin(2 pi z/L)) (granseg.dsmc.slab.heating): a steady
                gradient without walls; Lambda from ln(n0/n) against ln T over the box
    [flux]      reset_every, skip (1/nu), tilt: the intruder-flux observable of the heated
                periodic box (granseg.dsmc.slab.flux): in production the intruders restart
                every reset_every, alternately at x0 = n0/n uniform and x0 ~ T^(-tilt); their
                mean velocity after skip gives D0*, D0* + D* - D^T* and Lambda

Spatial Enskog collisions themselves are asked for by effects.dense with system.phi > 0 in
a slab scene; the section only tunes them. [enskog] and [gas_force] exist only in a scene
that names them (so that the scenes of earlier runs keep their digests).
"""
from __future__ import annotations

import math
from typing import Any, Mapping

from ...parameters import DEFAULT_ENSKOG, KINETIC_EQUATIONS

DEFAULTS: dict[str, dict[str, Any]] = {
    "geometry": {"kind": "slab", "length": 60.0, "cells": 300, "bulk_margin": 5.0,
                 "intruder_margin": 3.0, "intruder_start_lambda": 0.0},
    "walls": {"T_bottom": 0.7, "T_top": 0.35},
    "field": {"g": 0.0},
}

#: The optional sections: they exist only when a scene names them (a dense slab scene
#: without [enskog] gets its defaults: kinetic_equation).
OPTIONAL_DEFAULTS: dict[str, dict[str, Any]] = {
    "enskog": {"equation": DEFAULT_ENSKOG, "contact0": None, "sampler": "chunked"},
    "gas_force": {"sine": 0.0},
    "heating": {"profile": "sine", "amplitude": 0.0},
    "flux": {"reset_every": 10.0, "skip": 2.0, "tilt": 1.0},
}

KINDS = ("slab", "periodic")

#: The samplers of the spatial Enskog collisions (enskog.sampler): the same rule, two orders
#: of drawing (enskog_sampler).
SAMPLERS = ("chunked", "serial")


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


def validate_optional(spec: Mapping[str, Mapping[str, Any]], dense: bool) -> None:
    """Range checks of [gas_force] and [enskog] (ValueError naming the key); dense: the
    point's Scene.dense."""
    if "gas_force" in spec:
        F0 = spec["gas_force"]["sine"]
        _check(_finite(F0) and abs(F0) <= 10.0, "gas_force.sine",
               "a finite number in [-10, 10]", F0)
        _check(spec.get("geometry", {}).get("kind") == "periodic", "gas_force.sine",
               "only in a scene with geometry.kind = 'periodic' (F0 sin(2 pi z/L) is periodic "
               "in z)", F0)
    _validate_heating(spec)
    if "enskog" not in spec:
        return
    eq, c0 = spec["enskog"]["equation"], spec["enskog"]["contact0"]
    _check(eq in KINETIC_EQUATIONS, "enskog.equation", " or ".join(map(repr, KINETIC_EQUATIONS)),
           eq)
    _check(c0 is None or (_finite(c0) and 0.0 <= c0 <= 1.0), "enskog.contact0",
           "a number in [0, 1] (or omit it: the rule of enskog.equation)", c0)
    sa = spec["enskog"]["sampler"]
    _check(sa in SAMPLERS, "enskog.sampler", " or ".join(map(repr, SAMPLERS)), sa)
    if "geometry" not in spec or not dense:
        raise ValueError("enskog = {...} is invalid; allowed: only in a slab scene with "
                         "effects.dense = true and system.phi > 0 (spatial Enskog collisions)")


def _validate_heating(spec: Mapping[str, Mapping[str, Any]]) -> None:
    """Range checks of [heating] and [flux] (ValueError naming the key)."""
    from .heating import MAX_AMPLITUDE, PROFILES
    periodic = spec.get("geometry", {}).get("kind") == "periodic"
    if "heating" in spec:
        h = spec["heating"]
        _check(h["profile"] in PROFILES, "heating.profile", " or ".join(map(repr, PROFILES)),
               h["profile"])
        _check(_finite(h["amplitude"]) and 0.0 <= h["amplitude"] <= MAX_AMPLITUDE,
               "heating.amplitude", f"a finite number in [0, {MAX_AMPLITUDE}]", h["amplitude"])
        _check(periodic and spec["effects"]["thermostat"] and spec["system"]["alpha"] < 1.0,
               "heating.amplitude", "only in a periodic scene (geometry.kind = 'periodic') "
               "with effects.thermostat = true and system.alpha < 1", h["amplitude"])
    if "flux" in spec:
        f = spec["flux"]
        for k in ("reset_every", "skip"):
            _check(_finite(f[k]) and f[k] >= 0, f"flux.{k}", "a finite number >= 0 (1/nu)",
                   f[k])
        _check(f["skip"] < f["reset_every"], "flux.skip", "< flux.reset_every", f["skip"])
        _check(_finite(f["tilt"]) and 0 < abs(f["tilt"]) <= 10, "flux.tilt",
               "a finite nonzero number in [-10, 10]", f["tilt"])
        _check("heating" in spec and float(spec["heating"]["amplitude"]) > 0, "flux",
               "only with [heating] amplitude > 0 (the imposed gradient the flux responds to)",
               "given")


def gas_force(spec: Mapping[str, Mapping[str, Any]]) -> float:
    """F0 of the static force F0 sin(2 pi z/L) on the gas (0 without [gas_force])."""
    return float(spec.get("gas_force", {}).get("sine", 0.0))


def kinetic_equation(spec: Mapping[str, Mapping[str, Any]]) -> str | None:
    """The kinetic equation (granseg.parameters.KINETIC_EQUATIONS) a dense slab scene's
    intruder-gas collisions solve: the one place that maps a scene to it.

    enskog.equation, "revised" by default (also when the scene has no [enskog] section);
    with a fixed enskog.contact0 "standard" for 1/2 (the midpoint) and None for any other
    fraction (neither equation). Stored runs made before the rule was named read chi0 at the
    midpoint: their scenes say equation = "standard" (docs/DSMC.md, "Enskog slab")."""
    sec = {**OPTIONAL_DEFAULTS["enskog"], **dict(spec.get("enskog", {}))}
    if sec["contact0"] is None:
        return str(sec["equation"])
    return "standard" if sec["contact0"] == 0.5 else None


def enskog_sampler(spec: Mapping[str, Mapping[str, Any]]) -> str:
    """How a dense slab scene draws its Enskog candidates (SAMPLERS): the one place that maps
    a scene to it. enskog.sampler, "chunked" by default (also without an [enskog] section):
    the cells in chunks with a random stream each, run in parallel; "serial": one stream and
    one sweep over all cells, the sampler of every stored Enskog slab run (their scenes say
    so: docs/DSMC.md, "Enskog slab"). Both draw the same candidates in distribution."""
    return str({**OPTIONAL_DEFAULTS["enskog"], **dict(spec.get("enskog", {}))}["sampler"])
