"""Figure ``fig2-dsmc``: fig2's Lambda(sigma0/sigma) measured by the slab DSMC.

d = 3, phi = 0, g* = 0, M = omega^3, (alpha, alpha0) = (0.7, 0.7) (and (0.5, 0.9) where
data exist): DSMC points with one-standard-error bars over the first and second Sonine
curves and the converged series (order 6). Budget "paper": the stored long runs (budget "long" of the tool) (granseg/data/slab_fig2.csv, made by
``python -m tools.slab_fig2``); budget "fast": the same points re-run with 6000 + 6000
particles and shorter runs (a few minutes in all; errors ~3x larger), drawn beside the
stored ones. Points the simulator reports as not measured (not relaxed, curved profile)
are drawn open and named in the CSV.
"""
from __future__ import annotations

import csv
from importlib import resources
from pathlib import Path

import numpy as np

from .. import thermal_diffusion_factor
from ._common import SONINE1, SONINE2, FigureResult, Series, agg_figure, draw, finish, note_missing
from .dilute_lambda import CASES, lambda_curves
from .dsmc_points import check_budget

OMEGAS = (0.7, 1.3, 1.6, 2.0, 3.0, 4.0)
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


def scene_for(omega: float, alpha: float, alpha0: float, g: float, budget: str,
              seed: int, length: float = 50.0, time_factor: float = 1.0,
              batches: "int | None" = None) -> dict:
    """One fig2 point in the slab. The intruders start (half-way through the equilibration)
    from n0 ~ n T^(-Lambda[2]), the second Sonine's Lambda at the expected g*: heavy intruders relax
    diffusively over ~50-150/nu, so a start near the answer shortens the equilibration; the
    production run's first-vs-last-third test reports a point as not relaxed otherwise.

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
    return {
        "name": f"slab_fig2_a{alpha:g}_a0{alpha0:g}_w{omega:g}_g{g:g}_{budget}{tag}",
        "description": "d=3, phi=0, M=omega^3: Lambda (1) in a slab with local energy balance",
        "system": {"d": 3, "M": omega ** 3, "omega": omega, "phi": 0.0, "alpha": alpha,
                   "alpha0": alpha0},
        "effects": {"thermostat": True, "dense": False},
        "observables": {"gamma": True},
        "geometry": {"kind": "slab", "length": length, "cells": int(round(5 * length)),
                     "bulk_margin": 5.0,
                     "intruder_margin": 3.0, "intruder_start_lambda": guess},
        "walls": {"T_bottom": 0.8, "T_top": 0.25},
        "field": {"g": g},
        "budget": {"dt": 0.025, "sample_every": 0.25, "seed": seed, "checkpoint_every": 60.0,
                   **b},
    }


def seed_for(alpha: float, alpha0: float, index: int) -> int:
    return 7000 + 100 * int(round(10 * alpha)) + 10 * int(round(10 * alpha0)) + index


def stored_points() -> list[dict]:
    """Rows of granseg/data/slab_fig2.csv (empty if absent), one per (alpha, alpha0, omega):
    where a point was re-run in a longer slab or for longer, the longest run (largest
    length, then duration) stands for it; the others stay in the file."""
    path = resources.files("granseg") / "data" / "slab_fig2.csv"
    if not path.is_file():
        return []
    with path.open() as fh:
        rows = [{k: (v if k == "status" else (float(v) if v else np.nan)) for k, v in r.items()}
                for r in csv.DictReader(fh)]
    best: dict[tuple, dict] = {}
    for r in rows:
        key = (r["alpha"], r["alpha0"], r["omega"])
        size = (r.get("length", 50.0), r.get("duration", 250.0))
        if key not in best or size > (best[key].get("length", 50.0),
                                      best[key].get("duration", 250.0)):
            best[key] = r
    return list(best.values())


def chi2_against(order: int, rows: list[dict]) -> tuple[float, int]:
    """(chi^2, number of points) of the rows' measured Lambda against the Sonine order
    `order` at g* = 0: sum of ((Lambda - Lambda[order]) / Lambda_err)^2 over the rows whose
    status is "measured" (each a degree of freedom: the theory has no fitted parameter)."""
    meas = [r for r in rows if r["status"] == "measured"]
    chi2 = sum(((r["Lambda"] - float(thermal_diffusion_factor(
        d=3, M=r["omega"] ** 3, omega=r["omega"], phi=0.0, alpha=r["alpha"],
        alpha0=r["alpha0"], gstar=0.0, order=order))) / r["Lambda_err"]) ** 2 for r in meas)
    return float(chi2), len(meas)


def fast_points(progress=None) -> list[dict]:
    """Run the fast budget at (0.7, 0.7) (one process, a few minutes)."""
    from ..dsmc import simulate

    rows = []
    for i, w in enumerate(OMEGAS):
        r = simulate(scene_for(w, 0.7, 0.7, 0.0, "fast", seed_for(0.7, 0.7, i)), progress=False)
        rows.append({"alpha": 0.7, "alpha0": 0.7, "omega": w, "Lambda": r.Lambda,
                     "Lambda_err": r.Lambda_err, "status": r.Lambda_status})
        if progress:
            progress(i + 1, len(OMEGAS))
    return rows


def build_fig2_dsmc(out: Path, budget: str = "fast", progress=None) -> FigureResult:
    res = FigureResult("fig2-dsmc")
    styles = {CASES[0]: "-", CASES[1]: "--"}
    colors = {CASES[0]: "C0", CASES[1]: "C3"}
    series = []
    names = {1: SONINE1, 2: SONINE2, 6: "Sonine order 6 (converged)"}
    colors_th = {1: "0.6", 2: "k", 6: "C2"}
    for order in (1, 2, 6):
        for (a, a0), (w, lam) in lambda_curves(order).items():
            series.append(Series(f"{names[order]}, alpha = {a:g}, alpha0 = {a0:g}", w, lam,
                                 style=dict(color=colors_th[order],
                                            lw=0.8 if order == 1 else 1.0, ls=styles[(a, a0)])))
    check_budget(budget)
    sets = [("DSMC long run (stored)", stored_points())]
    if budget == "fast":
        sets.append(("DSMC fast budget", fast_points(progress)))
    if not sets[0][1]:
        res.missing.append("DSMC long run: granseg/data/slab_fig2.csv absent "
                           "(python -m tools.slab_fig2)")
    for label, rows in sets:
        for case in CASES:
            pts = [r for r in rows if (r["alpha"], r["alpha0"]) == case]
            for ok in (True, False):
                sel = [r for r in pts if (r["status"] == "measured") == ok]
                if not sel:
                    continue
                c = colors[case]
                mk = "o" if label.startswith("DSMC long") else "s"
                series.append(Series(
                    f"{label}, alpha = {case[0]:g}, alpha0 = {case[1]:g}"
                    + ("" if ok else " (not measured: not relaxed or curved)"),
                    np.array([r["omega"] for r in sel]), np.array([r["Lambda"] for r in sel]),
                    yerr=np.array([r["Lambda_err"] for r in sel]),
                    style=dict(color=c, marker=mk, ms=4, mfc=c if ok else "none")))
                if ok:
                    for r in sel:
                        res.numbers[f"{label} omega={r['omega']:g} alpha={case[0]:g}"] = (
                            float(r["Lambda"]), float(r["Lambda_err"]))
    long = [r for r in sets[0][1] if r["status"] == "measured"]
    res.key = ("; ".join(f"alpha {r['alpha']:g}/{r['alpha0']:g} omega {r['omega']:g}: "
                         f"{r['Lambda']:+.3f} ± {r['Lambda_err']:.3f}"
                         for r in sorted(long, key=lambda r: (-r["alpha"], r["omega"])))
               or "no stored DSMC points")
    if long:
        chi2, n = chi2_against(6, long)
        res.numbers["DSMC long run chi2 against Sonine order 6"] = {"chi2": chi2, "points": n}
        res.key += f"; chi2 against Sonine order 6: {chi2:.1f} for {n} points"
    fig, (ax,) = agg_figure()
    for s in series:
        draw(ax, s)
    ax.axhline(0.0, color="0.85", lw=0.6, zorder=0)
    ax.set(xlabel=r"$\sigma_0/\sigma$", ylabel=r"$\Lambda$",
           title=r"fig2 with DSMC: $\phi = 0$, $g^* = 0$, $m_0/m = (\sigma_0/\sigma)^3$")
    ax.legend(frameon=False, fontsize=5, loc="lower right")
    note_missing(fig, res.missing)
    if res.missing:
        res.status = "partial"
    header = ["figure fig2-dsmc: Lambda vs omega; d=3, phi=0, g*=0, M=omega^3; theory lines and "
              "slab-DSMC points (yerr: one standard error)",
              "columns: panel, series, x = omega, y = Lambda, yerr"]
    return finish(res, out, fig, series, ("panel", "series", "omega", "Lambda", "yerr"), header)
