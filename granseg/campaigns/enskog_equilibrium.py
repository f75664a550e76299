"""The equilibrium test of the contact rule, long runs: tracers in an elastic periodic box
whose gas alone feels F0 sin(2 pi z/L) (granseg.dsmc.slab.equilibrium), d = 3, omega = 2,
M = 1/4 (light: the profile relaxes in ~9/nu), at phi = 0.1 and 0.2 under both kinetic
equations ([enskog] equation). L = 20 lambda_ref in 80 cells, dt = 0.005/nu (intruder
collision rate ~35/nu at phi = 0.2: dt = 0.02 biased the slope by ~10 %, 0.01 and 0.005
agree), 8000 + 8000 particles, 40/nu of equilibration (the intruders restart at 20/nu
half-way between the two equations' profiles) and 600/nu (phi = 0.1) or 300/nu (phi = 0.2,
~17 blocks of its 9/nu mode) of production in batches of 5/nu. The time-step series
repeats the revised runs with 300/nu at other dt: 0.0025, 0.01, 0.02 (phi = 0.1) and
0.02 (phi = 0.2), dt = 0.02/nu being the stored Enskog slab runs' step.
"""
from __future__ import annotations

import math
from typing import Any

from ..dsmc.campaign import Campaign, vary

PHIS = (0.1, 0.2)
EQUATIONS = ("revised", "standard")
#: F0 per phi: ln n modulated by ~0.13 (phi = 0.1) and ~0.04 (phi = 0.2), so that n0 (slope
#: ~ -4.5 and -15) varies by a factor ~1.8 across the box
FORCE = {0.1: 0.2, 0.2: 0.1}
#: The time steps of the series at phi = 0.1 besides 0.005 and 0.0025.
DT_SERIES = (0.01, 0.02)
#: Production (1/nu) per phi.
DURATION = {0.1: 600.0, 0.2: 300.0}
BASE: dict[str, Any] = {
    "description": "d=3, omega=2, M=1/4, elastic periodic box, force on the gas only: "
                   "d ln n0/d ln n against -X of the simulated equation",
    "system": {"d": 3, "omega": 2.0, "M": 0.25, "alpha": 1.0},
    "effects": {"thermostat": False, "dense": True},
    "observables": {"gamma": True},
    "geometry": {"kind": "periodic", "length": 20.0, "cells": 80},
    "budget": {"particles": 8000, "intruders": 8000, "dt": 0.005, "sample_every": 0.2,
               "equilibration": 40.0, "duration": 600.0, "batches": 120,
               "checkpoint_every": 60.0},
}
DESCRIPTION = ("Enskog slab DSMC (granseg.dsmc) equilibrium test: elastic periodic box, force "
               "F0 sin(2 pi z/L) on the gas only, tracers at omega = 2; the measured "
               "d ln n0/d ln n (fundamental-mode ratio) with one standard error and its "
               "per-batch trace, against both equations' exact (nonlocal) equilibrium at the "
               "measured n(z), their local limit and -X at phi_bulk.")
COLUMNS = ("phi", "equation", "dt", "duration", "phi_bulk", "slope", "slope_err", "blocks", "error_flag",
           "theory_revised", "theory_standard", "local_revised", "local_standard",
           "minus_X_revised", "minus_X_standard", "sigmas_revised", "sigmas_standard",
           "tau_mode", "T", "gamma", "seed", "wall_time")


def scene_for(phi: float, equation: str, index: int, dt: float | None = None,
              duration: float | None = None) -> dict[str, Any]:
    dur = DURATION[phi] if duration is None else duration
    return vary(BASE, {
        "name": f"enskog_equilibrium_phi{phi:g}_{equation}" + (f"_dt{dt:g}" if dt else ""),
        "system": {"phi": phi}, "gas_force": {"sine": FORCE[phi]},
        "enskog": {"equation": equation, "sampler": "serial"},  # the stored runs' sampler
        "budget": {"seed": 9400 + index, "duration": dur, "batches": int(round(dur / 5.0)),
                   **({"dt": dt} if dt else {})}})


def row(sc: dict, r: Any) -> dict[str, Any]:
    def num(x: Any) -> float:
        return math.nan if x is None else float(x)

    b, e = num(r.equilibrium_slope), num(r.equilibrium_slope_err)
    th, loc, mx = r.equilibrium_slope_theory, r.equilibrium_slope_local, r.equilibrium_minus_X
    return {"phi": sc["system"]["phi"], "equation": sc["enskog"]["equation"],
            "dt": sc["budget"]["dt"], "duration": sc["budget"]["duration"],
            "phi_bulk": r.phi_bulk, "slope": b, "slope_err": e,
            "blocks": num(r.equilibrium_blocks), "error_flag": r.equilibrium_error_flag,
            **{f"theory_{k}": th[k] for k in th}, **{f"local_{k}": loc[k] for k in loc},
            **{f"minus_X_{k}": mx[k] for k in mx},
            **{f"sigmas_{k}": (b - th[k]) / e for k in th},
            "tau_mode": num(r.equilibrium_tau_mode), "T": r.T, "gamma": r.gamma,
            "seed": sc["budget"]["seed"], "wall_time": r.wall_time,
            "slope_trace": list(r.equilibrium_trace)}


def campaign() -> Campaign:
    scenes = [scene_for(p, e, 2 * i + j) for i, p in enumerate(PHIS)
              for j, e in enumerate(EQUATIONS)]
    scenes.append(scene_for(0.1, "revised", 4, dt=0.0025, duration=300.0))
    scenes += [scene_for(0.1, "revised", 5 + i, dt=dt, duration=300.0)
               for i, dt in enumerate(DT_SERIES)]
    scenes.append(scene_for(0.2, "revised", 7, dt=0.02, duration=300.0))
    return Campaign("enskog_equilibrium", DESCRIPTION, scenes, row, columns=COLUMNS)
