"""The slab DSMC's physics checks 3, 5 and 6 (docs/DSMC.md, "Checks of the slab"): scenes,
rows and the campaign.

Shared by the default tests (budget "fast", tests/test_slab_physics.py), the slow tests
(budget "long", tests/test_slab_slow.py) and ``python -m tools.slab_checks``, which stores the
long runs in granseg/data/slab_checks.{csv,json}.

Check 3 runs from two starting profiles on either side of the answer, Lambda_start = 0 and
2 Lambda[6]; both must end at the same Lambda (the steady state does not depend on the
start, the transient does). Its relaxation time comes from a fit of both runs' per-batch
traces to Lambda_inf + A_k exp(-t/tau) with a common Lambda_inf and tau (a derived row).
Check 5: the same tracer with half the log temperature ratio (start 0). Check 6: the
gravity pair.

* **Check 3** (elastic binary, no thermostat): a light, small tracer, sigma0/sigma = 1/2,
  m0/m = 1/8, alpha = alpha0 = 1. Chosen because it relaxes fast (its diffusion coefficient
  is ~4x the gas's self-diffusion, so the intruder profile settles over ~15/nu in this slab,
  against ~100/nu and more for heavy intruders) and because the Sonine series converges
  slowly there: the second Sonine's Lambda (-0.377) lies 16 % from the converged value
  (order 6: -0.4484, order 5: -0.4458; remainder beyond order 6 ~0.002 from the geometric
  decrease of the increments), so the simulation can tell them apart.
* **Check 5** (linear response): the same tracer with the wall temperature ratio 4 -> 2
  (T_top = 0.25 -> 0.5 at T_bottom = 1): d ln T/dz halves in the same slab.
* **Check 6** (phi = 0, large |g*|): omega = 1, alpha = alpha0 = 0.7 with the local
  thermostat, M = 1/2 (gamma - M = +0.27) and M = 2 (gamma - M = -0.54), at g* ~ -1.7. At
  g* = 0 both points have the opposite sign (the second Sonine gives -0.15 and +0.08): the
  sign measured under gravity comes from the gravity term of (4), whose sign is that of
  gamma - M ((7.1)). The intruders start from the gas profile (Lambda = 0). A shorter slab
  (20 mean free paths) relaxes faster; linear response in the gradient is not at issue in a
  sign test at |Lambda| ~ 0.5.

Slab: L = 30 mean free paths in 150 cells (dz = lambda_ref/5: <= lambda/3 in the bulk, where
n <= 5/3, and lambda/2.4 in the cold wall's cell, n = 2.06), walls 1.0/0.25, dt = 0.02/nu.
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from .. import thermal_diffusion_factor
from ..dsmc.campaign import Campaign, vary
from ..parameters import COMPARE_ORDERS

#: Check 3 and 5: the light small elastic tracer.
LIGHT_TRACER = {"M": 0.125, "omega": 0.5, "alpha": 1.0, "alpha0": 1.0}
WALLS = (1.0, 0.25)
#: The same T_bottom with half the log temperature ratio: ln(1/0.5) = ln(1/0.25)/2.
HALF_WALLS = (1.0, 0.5)
#: Check 6: the pair either side of gamma = M, and the field strength (g* ~ -1.7 in the
#: shorter gravity slab, GRAVITY_LENGTH mean free paths).
GRAVITY_PAIR = ({"M": 0.5, "omega": 1.0, "alpha": 0.7, "alpha0": 0.7},
                {"M": 2.0, "omega": 1.0, "alpha": 0.7, "alpha0": 0.7})
GRAVITY_G = 0.22
GRAVITY_LENGTH = 20.0
#: The Sonine order taken as converged, the highest of COMPARE_ORDERS (the increments from
#: 4 to 5 to 6 decrease geometrically by ~0.45, so the remainder beyond 6 is ~0.002 for the
#: light tracer).
CONVERGED_ORDER = COMPARE_ORDERS[-1]

BUDGETS: dict[str, dict[str, Any]] = {
    # ~18 CPU-s per run on a free core. (The gas's density noise dominates the error of
    # Lambda: at equal cost 16000 + 16000 gives half the error of 8000 + 24000.)
    "fast": {"particles": 16000, "intruders": 16000, "equilibration": 30.0, "duration": 150.0,
             "batches": 32},
    # ~2 CPU-min per run. The intruders are redistributed at 10/nu, so the production shows
    # their relaxation from the start (traced batch by batch); Lambda is read from its last
    # third (300/nu, > 10 relaxation times after the start)
    "long": {"particles": 16000, "intruders": 16000, "equilibration": 20.0, "duration": 900.0,
             "batches": 30},
}
GRAVITY_BUDGETS: dict[str, dict[str, Any]] = {
    "fast": {"particles": 6000, "intruders": 6000, "equilibration": 50.0, "duration": 50.0,
             "batches": 16},
    "long": {"particles": 16000, "intruders": 16000, "equilibration": 100.0, "duration": 300.0,
             "batches": 32},
}


BASE: dict[str, Any] = {
    "system": {"d": 3, "phi": 0.0},
    "effects": {"thermostat": False, "dense": False},
    "observables": {"gamma": True},
    "geometry": {"kind": "slab", "length": 30.0, "cells": 150, "intruder_start_lambda": 0.0},
    "walls": {"T_bottom": WALLS[0], "T_top": WALLS[1]}, "field": {"g": 0.0},
    "budget": {"dt": 0.02, "sample_every": 0.2, "checkpoint_every": 60.0},
}


def slab_scene(name: str, system: dict[str, float], budget: dict[str, Any], *, seed: int,
               walls: tuple[float, float] = WALLS, g: float = 0.0, thermostat: bool = False,
               start: float = 0.0, length: float = 30.0, cells: int = 150) -> dict[str, Any]:
    """BASE (a d = 3, phi = 0 slab with tracer intruders) with the given changes."""
    return vary(BASE, {"name": name, "system": system, "effects": {"thermostat": thermostat},
                       "geometry": {"length": length, "cells": cells,
                                    "intruder_start_lambda": start},
                       "walls": {"T_bottom": walls[0], "T_top": walls[1]}, "field": {"g": g},
                       "budget": {"seed": seed, **budget}})


def elastic_tracer(budget: str, *, seed: int, start: float,
                   walls: tuple[float, float] = WALLS) -> dict[str, Any]:
    """Check 3 (walls = WALLS) and check 5 (walls = HALF_WALLS); start: the Lambda of the
    intruders' starting profile n0 ~ n T^(-start)."""
    tag = "half" if walls == HALF_WALLS else "full"
    return slab_scene(f"check3_tracer_{tag}_start{start:g}_{budget}", LIGHT_TRACER,
                      BUDGETS[budget], seed=seed, walls=walls, start=start)


def strong_gravity(k: int, budget: str, *, seed: int, start: float) -> dict[str, Any]:
    """Check 6: point k of GRAVITY_PAIR under g = GRAVITY_G with the local thermostat."""
    sy = GRAVITY_PAIR[k]
    return slab_scene(f"check6_gravity_M{sy['M']:g}_{budget}", sy, GRAVITY_BUDGETS[budget],
                      seed=seed, g=GRAVITY_G, thermostat=True, start=start,
                      length=GRAVITY_LENGTH, cells=int(5 * GRAVITY_LENGTH))


def theory(system: dict[str, float], order: int, gstar: float = 0.0) -> float:
    """The theory's Lambda at a check's state point (d = 3, phi = 0)."""
    return float(thermal_diffusion_factor(d=3, phi=0.0, gstar=gstar, order=order, **system))


def gravity_sign_failures(r: Any, k: int, sigmas: float) -> list[str]:
    """Check 6's assertions on a strong-gravity run r of GRAVITY_PAIR[k] (any budget): the
    ones that fail, as text (empty: passed). gamma - M resolved (> 5 sigma), g* < -1, the
    measured sign(Lambda) = sign(gamma - M) by > `sigmas` sigma, the second Sonine's sign
    the opposite one at g* = 0 (so gravity set it) and the same one at the measured g*."""
    sy = GRAVITY_PAIR[k]
    sign = math.copysign(1.0, r.gamma - sy["M"])
    checks = {
        f"|gamma - M| = {abs(r.gamma - sy['M']):.4g} not > 5 x {r.gamma_err:.3g}":
            abs(r.gamma - sy["M"]) > 5.0 * r.gamma_err,
        f"g* = {r.gstar:.4g} not < -1": r.gstar < -1.0,
        f"sign(gamma - M) Lambda = {sign * r.Lambda:.4g} not > {sigmas:g} x {r.Lambda_err:.3g}":
            sign * r.Lambda > sigmas * r.Lambda_err,
        "Lambda[2] at g* = 0 has the sign of gamma - M": sign * theory(sy, 2) < 0,
        "Lambda[2] at the measured g* has the sign of M - gamma": sign * r.Lambda_theory["2"] > 0,
    }
    return [text for text, ok in checks.items() if not ok]


# ---------------------------------------------------------------------------- the campaign
COLUMNS = ("check", "name", "M", "omega", "alpha", "alpha0", "T_bottom", "T_top", "g", "start",
           "Lambda", "Lambda_err", "status", "Lambda_first", "Lambda_first_err", "Lambda_last",
           "Lambda_last_err", "curvature", "curvature_err", "gstar", "gstar_err", "gamma",
           "gamma_err", "gamma_theory", "dlnT", "lambda_grad_max", "bulk_lo", "bulk_hi",
           *(f"Lambda_sonine{o}" for o in COMPARE_ORDERS), "seed", "wall_time", "Lambda_blocks",
           "error_flag")
DESCRIPTION = ("Long runs of the slab DSMC's physics checks 3, 5, 6 (docs/DSMC.md): Lambda "
               "with one standard error and its per-batch trace; the theory's Sonine "
               "orders of COMPARE_ORDERS at the measured g*; the check-3 pair's common "
               "relaxation fit (derived).")


def scenes(budget: str) -> list[tuple[str, dict]]:
    """(check, scene) of every run."""
    lam6 = theory(LIGHT_TRACER, CONVERGED_ORDER)
    out = [("3", elastic_tracer(budget, seed=8301, start=0.0)),
           ("3", elastic_tracer(budget, seed=8302, start=round(2 * lam6, 4))),
           ("5", elastic_tracer(budget, seed=8303, start=0.0, walls=HALF_WALLS))]
    for k in range(len(GRAVITY_PAIR)):
        out.append(("6", strong_gravity(k, budget, seed=8304 + k, start=0.0)))
    return out


def check_of(scene: dict) -> str:
    """The check a scene of :func:`scenes` belongs to, from its name."""
    name = scene["name"]
    return "6" if name.startswith("check6") else "5" if "_half_" in name else "3"


def row(scene: dict, r: Any) -> dict:
    sy = {k: scene["system"][k] for k in ("M", "omega", "alpha", "alpha0")}
    g = r.gstar if math.isfinite(r.gstar) else 0.0
    return {"check": check_of(scene), "name": scene["name"], **sy,
            "T_bottom": scene["walls"]["T_bottom"], "T_top": scene["walls"]["T_top"],
            "g": scene["field"]["g"], "start": scene["geometry"]["intruder_start_lambda"],
            "Lambda": r.Lambda, "Lambda_err": r.Lambda_err, "status": r.Lambda_status,
            "Lambda_first": r.Lambda_first, "Lambda_first_err": r.Lambda_first_err,
            "Lambda_last": r.Lambda_last, "Lambda_last_err": r.Lambda_last_err,
            "curvature": r.curvature, "curvature_err": r.curvature_err, "gstar": r.gstar,
            "gstar_err": r.gstar_err, "gamma": r.gamma, "gamma_err": r.gamma_err,
            "gamma_theory": r.gamma_theory, "dlnT": r.dlnT,
            "lambda_grad_max": r.lambda_grad_max, "bulk_lo": r.bulk[0], "bulk_hi": r.bulk[1],
            **{f"Lambda_sonine{o}": theory(sy, o, g) for o in COMPARE_ORDERS},
            "seed": scene["budget"]["seed"], "wall_time": r.wall_time,
            "Lambda_blocks": r.Lambda_blocks, "error_flag": r.Lambda_error_flag,
            "Lambda_trace": r.Lambda_trace}


def relaxation_fit(rows: list[dict], batch_time: float) -> dict:
    """Common Lambda_inf and tau of the check-3 traces (least squares over a tau grid; the
    amplitudes and Lambda_inf are linear given tau)."""
    tr = [np.asarray(r["Lambda_trace"], float) for r in rows]
    t = [(np.arange(x.size) + 0.5) * batch_time for x in tr]
    best = None
    for tau in np.geomspace(1.0, 300.0, 400):
        cols = [np.concatenate([np.exp(-tk / tau) if j == k else np.zeros_like(tk)
                                for j, tk in enumerate(t)]) for k in range(len(t))]
        A = np.column_stack([np.ones(sum(x.size for x in tr))] + cols)
        y = np.concatenate(tr)
        coef, res, *_ = np.linalg.lstsq(A, y, rcond=None)
        ssr = float(np.sum((A @ coef - y) ** 2))
        if best is None or ssr < best[0]:
            best = (ssr, float(tau), coef)
    return {"tau": best[1], "Lambda_inf": float(best[2][0]),
            "amplitudes": [float(a) for a in best[2][1:]]}


def campaign(budget: str = "long", only: "set[str] | None" = None) -> Campaign:
    """The runs of the checks in `only` (default all) at the budget."""
    pairs = scenes(budget)
    order = [sc["name"] for _c, sc in pairs]
    b = BUDGETS[budget]

    def arrange(rows: list[dict]) -> list[dict]:
        return sorted(rows, key=lambda r: order.index(r["name"]) if r["name"] in order
                      else len(order))

    def derive(rows: list[dict]) -> list[dict]:
        three = [r for r in rows if r["check"] == "3"]
        if len(three) != 2:
            return []
        return [{"fit": "check3_relaxation", "derived_from": [r["digest"] for r in three],
                 **relaxation_fit(three, b["duration"] / b["batches"])}]

    return Campaign("slab_checks", DESCRIPTION,
                    [sc for c, sc in pairs if only is None or c in only], row,
                    columns=COLUMNS, arrange=arrange, derive=derive)
