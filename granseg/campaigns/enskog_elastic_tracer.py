"""The elastic tracer in the Enskog slab under both kinetic equations: d = 3, phi = 0.1,
sigma0/sigma = 2, m0/m = 1, alpha = alpha0 = 1, no thermostat (an elastic Fourier flow
between walls at 0.65 and 0.4), g = 0. Its Lambda against the classical Enskog value of each
equation (granseg.thermal_diffusion_factor(alpha=1, order=6, enskog=...) at the run's bulk
phi): the two differ by 0.164 here, the error at this budget is ~0.03.

Slab L = 20 lambda_ref in 80 cells, 4000 + 4000 particles, dt = 0.005/nu (the equilibrium
test, granseg.campaigns.enskog_equilibrium, finds the collisional grad-n coupling biased at
dt = 0.02), 240/nu of equilibration (intruders restart at 120/nu from the mean of the two
equations' Lambda), 3000/nu of production in 300 batches (~30 blocks of the ~50/nu mode;
made as 1000/nu runs extended from their checkpoints, bit-identical to a run at this budget).
"""
from __future__ import annotations

import math
from typing import Any

from .. import thermal_diffusion_factor
from ..dsmc.campaign import Campaign, vary
from ..parameters import HIGHEST_ORDER, KINETIC_EQUATIONS

PHI, OMEGA, M = 0.1, 2.0, 1.0
BASE: dict[str, Any] = {
    "description": "d=3, phi=0.1, sigma0/sigma=2, m0/m=1, elastic tracer (alpha=alpha0=1, "
                   "no thermostat): Lambda in an Enskog slab under one kinetic equation",
    "system": {"d": 3, "phi": PHI, "omega": OMEGA, "M": M, "alpha": 1.0},
    "effects": {"thermostat": False, "dense": True},
    "observables": {"gamma": True},
    "geometry": {"kind": "slab", "length": 20.0, "cells": 80, "bulk_margin": 4.0,
                 "intruder_margin": 3.0},
    "walls": {"T_bottom": 0.65, "T_top": 0.4},
    "field": {"g": 0.0},
    "budget": {"particles": 4000, "intruders": 4000, "dt": 0.005, "sample_every": 0.2,
               "equilibration": 240.0, "duration": 3000.0, "batches": 300,
               "checkpoint_every": 60.0},
}
DESCRIPTION = ("Enskog slab DSMC (granseg.dsmc): the elastic tracer's Lambda at phi = 0.1, "
               "omega = 2, M = 1 under both kinetic equations, one standard error, per-batch "
               "trace, against Lambda[6] of both equations at the run's bulk phi.")
COLUMNS = ("equation", "phi_bulk", "Lambda", "Lambda_err", "status", "Lambda_blocks",
           "error_flag", "theory_revised", "theory_standard", "sigmas_revised",
           "sigmas_standard", "gamma", "dlnT", "lambda_grad_max", "seed", "wall_time")


def theory(phi: float, equation: str) -> float:
    return float(thermal_diffusion_factor(d=3, M=M, omega=OMEGA, phi=phi, alpha=1.0,
                                          gstar=0.0, order=HIGHEST_ORDER, enskog=equation))


def scene_for(equation: str, index: int) -> dict[str, Any]:
    start = round(0.5 * sum(theory(PHI, e) for e in KINETIC_EQUATIONS), 4)
    return vary(BASE, {"name": f"enskog_elastic_tracer_{equation}",
                       # the stored runs' sampler: one stream, one sweep
                       "enskog": {"equation": equation, "sampler": "serial"},
                       "geometry": {"intruder_start_lambda": start},
                       "budget": {"seed": 9500 + index}})


def row(sc: dict, r: Any) -> dict[str, Any]:
    def num(x: Any) -> float:
        return math.nan if x is None else float(x)

    lam, err = num(r.Lambda), num(r.Lambda_err)
    th = {e: theory(r.phi_bulk, e) for e in KINETIC_EQUATIONS}
    return {"equation": sc["enskog"]["equation"], "phi_bulk": r.phi_bulk, "Lambda": lam,
            "Lambda_err": err, "status": r.Lambda_status, "Lambda_blocks": num(r.Lambda_blocks),
            "error_flag": r.Lambda_error_flag,
            **{f"theory_{e}": th[e] for e in th},
            **{f"sigmas_{e}": (lam - th[e]) / err for e in th},
            "Lambda_theory": dict(r.Lambda_theory), "gamma": r.gamma, "dlnT": r.dlnT,
            "lambda_grad_max": r.lambda_grad_max, "seed": sc["budget"]["seed"],
            "wall_time": r.wall_time, "Lambda_trace": list(r.Lambda_trace)}


def campaign() -> Campaign:
    return Campaign("enskog_elastic_tracer", DESCRIPTION,
                    [scene_for(e, i) for i, e in enumerate(KINETIC_EQUATIONS)], row,
                    columns=COLUMNS)
