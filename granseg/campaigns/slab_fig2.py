"""fig2 in the slab: Lambda at the points of fig2 (d = 3, phi = 0, g* = 0, M = omega^3,
sigma0/sigma = omega in {0.7, 1.3, 1.6, 2, 3, 4}), and its gravity series for D*, D^T*.

Each point is a slab between diffuse walls (T_bottom = 0.8, T_top = 0.25, L = 50 mean free
paths in 250 cells) with the local white-noise thermostat balancing the measured cooling.
The intruders start (half-way through the equilibration) from n0 ~ n T^(-Lambda[2]), the
second Sonine's Lambda at the expected g*: heavy intruders relax diffusively over ~50-150/nu,
so a start near the answer shortens the equilibration; the production run's
first-vs-last-third test reports a point as not relaxed otherwise.
"""
from __future__ import annotations

from typing import Any

from .. import thermal_diffusion_factor
from ..dsmc.campaign import Campaign, vary
from ..parameters import COMPARE_ORDERS

OMEGAS = (0.7, 1.3, 1.6, 2.0, 3.0, 4.0)
ALPHAS = ((0.7, 0.7), (0.5, 0.9))
GRAVITY = (0.0, 0.01, 0.02)  # field.g: g* ~ -0.25, -0.5 at these walls
GRAVITY_OMEGAS = (1.6,)  # --gravity-omegas 1.6,3 for the heavy point too
#: Per-budget run sizes of one point (see docs/DSMC.md, "Sizes").
BUDGETS = {
    "long": {"particles": 25000, "intruders": 25000, "equilibration": 150.0,
             "duration": 250.0, "batches": 32},
    "fast": {"particles": 6000, "intruders": 6000, "equilibration": 100.0,
             "duration": 100.0, "batches": 16},
}
#: g*/g in the bulk of this slab (walls 0.8/0.25, L = 50 lambda): m/(dT/dz) ~ -30
#: (measured: g* = -0.299 at g = 0.01); used only for the intruders' starting profile.
GSTAR_PER_G = -30.0
BASE: dict[str, Any] = {
    "description": "d=3, phi=0, M=omega^3: Lambda (1) in a slab with local energy balance",
    "system": {"d": 3, "phi": 0.0},
    "effects": {"thermostat": True, "dense": False},
    "observables": {"gamma": True},
    "geometry": {"kind": "slab", "bulk_margin": 5.0, "intruder_margin": 3.0},
    "walls": {"T_bottom": 0.8, "T_top": 0.25},
    "budget": {"dt": 0.025, "sample_every": 0.25, "checkpoint_every": 60.0},
}
COLUMNS = ("alpha", "alpha0", "omega", "M", "g", "gstar", "gstar_err", "Lambda", "Lambda_err",
           "status", "Lambda_first", "Lambda_first_err", "Lambda_last", "Lambda_last_err",
           "curvature", "curvature_err", *(f"Lambda_sonine{o}" for o in COMPARE_ORDERS),
           "gamma",
           "gamma_err", "gamma_theory", "dlnT", "lambda_grad_max", "bulk_lo", "bulk_hi",
           "length", "duration", "seed", "wall_time", "Lambda_blocks", "error_flag")
DESCRIPTION = {
    "slab_fig2": "Slab DSMC (granseg.dsmc) at the points of fig2: d=3, phi=0, g=0, M=omega^3; "
                 "Lambda with one standard error, the Sonine orders of COMPARE_ORDERS at "
                 "the measured g*.",
    "slab_fig2_gravity": "Slab DSMC (granseg.dsmc) at fig2's point omega=1.6 under gravity "
                         "(g = 0.01, 0.02): Lambda(g*) for D* and D^T*.",
}


def scene_for(omega: float, alpha: float, alpha0: float, g: float, budget: str,
              seed: int, length: float = 50.0, time_factor: float = 1.0,
              batches: "int | None" = None) -> dict:
    """One fig2 point in the slab: BASE at (omega, alpha, alpha0, g) with the budget's size.

    length (mean free paths, 5 cells each) and time_factor (multiplies the equilibration and
    the production) size the slab for heavy intruders, whose relaxation length and time are
    longer than the gas's; at the defaults the scene is the shipped long/fast one. batches
    (default: the budget's) lengthens the production at a fixed batch length: the same run
    directory, so a finished run resumed at more batches is extended, not re-run."""
    guess = round(float(thermal_diffusion_factor(
        d=3, M=omega ** 3, omega=omega, phi=0.0, alpha=alpha, alpha0=alpha0,
        gstar=GSTAR_PER_G * g * 50.0 / length, order=2)), 4)
    b = dict(BUDGETS[budget])
    tag = ""
    if length != 50.0 or time_factor != 1.0:
        b["equilibration"] *= time_factor
        b["duration"] *= time_factor
        tag = f"_L{length:g}_t{time_factor:g}"
    if batches is not None and batches != b["batches"]:
        b["duration"] *= batches / b["batches"]
        b["batches"] = batches
    return vary(BASE, {
        "name": f"slab_fig2_a{alpha:g}_a0{alpha0:g}_w{omega:g}_g{g:g}_{budget}{tag}",
        "system": {"M": omega ** 3, "omega": omega, "alpha": alpha, "alpha0": alpha0},
        "geometry": {"length": length, "cells": int(round(5 * length)),
                     "intruder_start_lambda": guess},
        "field": {"g": g}, "budget": {"seed": seed, **b}})


def seed_for(alpha: float, alpha0: float, index: int) -> int:
    return 7000 + 100 * int(round(10 * alpha)) + 10 * int(round(10 * alpha0)) + index


#: The seeds of the stored runs made under an earlier seed rule, by (omega, alpha, alpha0,
#: g) in the L = 50 slab: kept, so that the campaign's scenes are the stored ones.
STORED_SEEDS = {(0.7, 0.7, 0.7, 0.0): 7771, (1.3, 0.7, 0.7, 0.0): 7772,
                (1.6, 0.7, 0.7, 0.0): 7770, (2.0, 0.7, 0.7, 0.0): 7770,
                (3.0, 0.7, 0.7, 0.0): 7771, (1.6, 0.7, 0.7, 0.01): 7780,
                (1.6, 0.7, 0.7, 0.02): 7790}


def point_seed(omega: float, alpha: float, alpha0: float, g: float, length: float = 50.0,
               time_factor: float = 1.0) -> int:
    """Distinct streams per point, field and slab size (STORED_SEEDS where they apply)."""
    if (length, time_factor) == (50.0, 1.0) and (omega, alpha, alpha0, g) in STORED_SEEDS:
        return STORED_SEEDS[(omega, alpha, alpha0, g)]
    i = OMEGAS.index(omega) if omega in OMEGAS else len(OMEGAS) + int(round(10 * omega))
    return (seed_for(alpha, alpha0, i) + int(round(1000 * g))
            + (0 if (length, time_factor) == (50.0, 1.0)
               else 50 + int(length) + 10_000 * int(round(time_factor))))


def row(sc: dict, r: Any) -> dict:
    sy = sc["system"]
    return {"alpha": sy["alpha"], "alpha0": sy["alpha0"], "omega": sy["omega"], "M": sy["M"],
            "g": sc["field"]["g"], "gstar": r.gstar, "gstar_err": r.gstar_err,
            "Lambda": r.Lambda, "Lambda_err": r.Lambda_err, "status": r.Lambda_status,
            "Lambda_first": r.Lambda_first, "Lambda_first_err": r.Lambda_first_err,
            "Lambda_last": r.Lambda_last, "Lambda_last_err": r.Lambda_last_err,
            "curvature": r.curvature, "curvature_err": r.curvature_err,
            **{f"Lambda_sonine{o}": r.Lambda_theory.get(str(o)) for o in COMPARE_ORDERS},
            "gamma": r.gamma, "gamma_err": r.gamma_err, "gamma_theory": r.gamma_theory,
            "dlnT": r.dlnT, "lambda_grad_max": r.lambda_grad_max, "bulk_lo": r.bulk[0],
            "bulk_hi": r.bulk[1], "length": sc["geometry"]["length"],
            "duration": sc["budget"]["duration"], "seed": sc["budget"]["seed"],
            "wall_time": r.wall_time, "Lambda_blocks": r.Lambda_blocks,
            "error_flag": r.Lambda_error_flag}


def arrange(rows: list[dict]) -> list[dict]:
    """By (alpha, alpha0, g, omega, length, duration)."""
    return sorted(rows, key=lambda r: tuple(r.get(k) or 0.0 for k in (
        "alpha", "alpha0", "g", "omega")) + (r["length"], r["duration"]))


def campaign(points: list[tuple[float, float, float, float]] | None = None,
             budget: str = "long", gravity: bool = False, length: float = 50.0,
             time_factor: float = 1.0, batches: "int | None" = None) -> Campaign:
    """points: (omega, alpha, alpha0, g); default the g = 0 points at alpha = alpha0 = 0.7
    (gravity: GRAVITY[1:] at GRAVITY_OMEGAS)."""
    if points is None:
        gs = GRAVITY[1:] if gravity else (0.0,)
        points = [(w, 0.7, 0.7, g) for g in gs
                  for w in (GRAVITY_OMEGAS if gravity else OMEGAS)]
    scenes = [scene_for(w, a, a0, g, budget, point_seed(w, a, a0, g, length, time_factor),
                        length, time_factor, batches) for w, a, a0, g in points]
    stem = "slab_fig2_gravity" if gravity else "slab_fig2"
    return Campaign(stem, DESCRIPTION[stem], scenes, row, columns=COLUMNS, arrange=arrange)
