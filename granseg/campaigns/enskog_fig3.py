"""fig3 in the Enskog slab: Lambda at eight points of fig3 (d = 3, phi = 0.1,
alpha = alpha0 = 0.8, g* = 0): sigma0/sigma = 2 with m0/m in {1, 2.5, 3.5, 6} and
sigma0/sigma = 3 with m0/m in {1.5, 5, 10, 20}, on each side of the first (4.68, 13.7) and
second (1.62, 2.21) Sonine boundaries.

Each point is a slab between diffuse walls (T_bottom = 0.65, T_top = 0.4: the bulk solid
fraction stays within ~0.08-0.12 of the mean 0.1; L = 30 lambda_ref = 39 Enskog mean free
paths at the mean density, 120 cells of lambda_E/3, dt = 0.13 mean free times) with the
local thermostat balancing the measured cooling and spatial Enskog collisions. The
intruders restart half-way through the equilibration from n0 ~ n T^(-guess) with the guess
the *mean* of Lambda[1] and Lambda[2] (favouring neither).
"""
from __future__ import annotations

import math
from typing import Any

from .. import thermal_diffusion_factor
from ..dsmc.campaign import Campaign, vary
from ..parameters import COMPARE_ORDERS

#: (sigma0/sigma, m0/m) of the experiment: on each side of the first and second boundaries.
POINTS = ((2.0, 2.5), (2.0, 3.5), (3.0, 5.0), (3.0, 10.0),
          (2.0, 1.0), (2.0, 6.0), (3.0, 1.5), (3.0, 20.0))
PHI, ALPHA = 0.1, 0.8
#: Per-budget run sizes of one point.
BUDGETS = {
    "long": {"particles": 6000, "intruders": 6000, "equilibration": 100.0,
             "duration": 80.0, "batches": 32},
    # the heavier points' intruder profiles relax over ~100-200/nu (their runs with the
    # "long" budget drifted through the production): 260/nu of equilibration
    "long_relax": {"particles": 6000, "intruders": 6000, "equilibration": 260.0,
                   "duration": 80.0, "batches": 32},
    # errors valid for the profile's slowest mode (docs/findings/F24.md: tau_mode ~ 106/nu in
    # this slab): 1700/nu of production holds 8 independent blocks of 2 tau_mode; the
    # intruders restart at 200/nu, ~2 tau_mode before production
    "long_blocks": {"particles": 6000, "intruders": 6000, "equilibration": 400.0,
                    "duration": 1700.0, "batches": 170},
    "fast": {"particles": 3000, "intruders": 3000, "equilibration": 60.0,
             "duration": 40.0, "batches": 16},
}
#: long_blocks re-runs points of the other budgets: its own seeds make it an independent replica
SEED_BASE = {"long_blocks": 9200}
BASE: dict[str, Any] = {
    "description": "d=3, phi=0.1, alpha=alpha0=0.8, g*=0: Lambda (1) in an Enskog slab "
                   "with local energy balance",
    "system": {"d": 3, "phi": PHI, "alpha": ALPHA},
    "effects": {"thermostat": True, "dense": True},
    "observables": {"gamma": True},
    "geometry": {"kind": "slab", "length": 30.0, "cells": 120, "bulk_margin": 4.0,
                 "intruder_margin": 3.0},
    "walls": {"T_bottom": 0.65, "T_top": 0.4},
    "field": {"g": 0.0},
    # the stored runs read chi0 at the midpoint: the standard Enskog equation (named since the
    # revised one became the simulator's default; docs/DSMC.md, "Enskog slab"), drawn by the
    # serial sampler (one stream, one sweep; the chunked one is the default since)
    "enskog": {"equation": "standard", "sampler": "serial"},
    "budget": {"dt": 0.02, "sample_every": 0.2, "checkpoint_every": 60.0},
}
COLUMNS = ("omega", "M", "phi_bulk", "Lambda", "Lambda_err", "status", "Lambda_first",
           "Lambda_first_err", "Lambda_last", "Lambda_last_err", "curvature", "curvature_err",
           *(f"Lambda_sonine{o}" for o in COMPARE_ORDERS),
           "gamma", "gamma_err", "gamma_theory", "dlnT",
           "lambda_grad_max", "bulk_lo", "bulk_hi", "nu_coll_gas", "nu_coll_intruder", "seed",
           "wall_time", "Lambda_blocks", "error_flag")
DESCRIPTION = ("Enskog slab DSMC (granseg.dsmc) at points of fig3: d=3, phi=0.1, "
               "alpha=alpha0=0.8, g*=0; Lambda with one standard error, its per-batch "
               "trace, the Sonine orders of COMPARE_ORDERS at the measured bulk phi and g*.")


def theory(omega: float, M: float, order: int, phi: float = PHI) -> float:
    return float(thermal_diffusion_factor(d=3, M=M, omega=omega, phi=phi, alpha=ALPHA,
                                          gstar=0.0, order=order))


def scene_for(omega: float, M: float, budget: str, index: int) -> dict[str, Any]:
    """Point `index` of POINTS (its seed) at (omega, M) with the budget's size."""
    guess = round(0.5 * (theory(omega, M, 1) + theory(omega, M, 2)), 4)
    return vary(BASE, {
        "name": f"enskog_fig3_w{omega:g}_M{M:g}_{budget}",
        "system": {"M": M, "omega": omega},
        "geometry": {"intruder_start_lambda": guess},
        "budget": {"seed": SEED_BASE.get(budget, 9100) + index, **BUDGETS[budget]}})


def _num(x: Any) -> float:
    return math.nan if x is None else float(x)


def row(sc: dict, r: Any) -> dict[str, Any]:
    sy = sc["system"]
    return {"omega": sy["omega"], "M": sy["M"], "phi_bulk": r.phi_bulk,
            "Lambda": _num(r.Lambda), "Lambda_err": _num(r.Lambda_err),
            "status": r.Lambda_status, "Lambda_first": _num(r.Lambda_first),
            "Lambda_first_err": _num(r.Lambda_first_err), "Lambda_last": _num(r.Lambda_last),
            "Lambda_last_err": _num(r.Lambda_last_err), "curvature": _num(r.curvature),
            "curvature_err": _num(r.curvature_err),
            **{f"Lambda_sonine{o}": r.Lambda_theory.get(str(o)) for o in COMPARE_ORDERS},
            "gamma": r.gamma, "gamma_err": r.gamma_err, "gamma_theory": r.gamma_theory,
            "dlnT": r.dlnT, "lambda_grad_max": r.lambda_grad_max, "bulk_lo": r.bulk[0],
            "bulk_hi": r.bulk[1], "nu_coll_gas": r.nu_coll_gas,
            "nu_coll_intruder": r.nu_coll_intruder, "seed": sc["budget"]["seed"],
            "wall_time": r.wall_time, "Lambda_blocks": _num(r.Lambda_blocks),
            "error_flag": r.Lambda_error_flag,
            "Lambda_trace": list(r.Lambda_trace)}  # per batch: errors can be recomputed


def arrange(rows: list[dict]) -> list[dict]:
    """In the order of POINTS (others after them)."""
    index = {p: i for i, p in enumerate(POINTS)}
    return sorted(rows, key=lambda r: index.get((r["omega"], r["M"]), len(POINTS)))


def campaign(budget: str = "long", points: "list[tuple[float, float]] | None" = None) -> Campaign:
    """The points (default POINTS); seeds follow the point's place in POINTS."""
    index = {p: i for i, p in enumerate(POINTS)}
    scenes = [scene_for(w, m, budget, index.get((w, m), len(POINTS)))
              for w, m in (POINTS if points is None else points)]
    return Campaign("enskog_fig3", DESCRIPTION, scenes, row, columns=COLUMNS, arrange=arrange)
