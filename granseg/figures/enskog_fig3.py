"""Figure ``fig3-dsmc``: the fig3 phase diagram (phi = 0.1, alpha = alpha0 = 0.8, g* = 0)
with the sign of Lambda measured by the Enskog slab DSMC at eight points.

Markers on the first and second Sonine boundaries, coloured by the measured sign (BNE,
Lambda > 0: blue; RBNE, Lambda < 0: red, as the shading of the second Sonine's regions; undecided within two standard errors or not
measured: open grey). Budget "paper": the stored long runs
(granseg/data/enskog_fig3.csv, made by ``python -m tools.enskog_fig3``); budget "fast": the
four points where the two Sonine orders disagree in sign, re-run with few particles (errors
~2x larger), beside the stored ones.
"""
from __future__ import annotations

import csv
import json
import math
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from .. import thermal_diffusion_factor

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
    # errors valid for the profile's slowest mode (docs/FINDINGS.md F24: tau_mode ~ 106/nu in
    # this slab): 1700/nu of production holds 8 independent blocks of 2 tau_mode; the
    # intruders restart at 200/nu, ~2 tau_mode before production
    "long_blocks": {"particles": 6000, "intruders": 6000, "equilibration": 400.0,
                    "duration": 1700.0, "batches": 170},
    "fast": {"particles": 3000, "intruders": 3000, "equilibration": 60.0,
             "duration": 40.0, "batches": 16},
}
#: long_blocks re-runs points of the other budgets: its own seeds make it an independent replica
SEED_BASE = {"long_blocks": 9200}
COLUMNS = ("omega", "M", "phi_bulk", "Lambda", "Lambda_err", "status", "Lambda_first",
           "Lambda_first_err", "Lambda_last", "Lambda_last_err", "curvature", "curvature_err",
           "Lambda_sonine1", "Lambda_sonine2", "gamma", "gamma_err", "gamma_theory", "dlnT",
           "lambda_grad_max", "bulk_lo", "bulk_hi", "nu_coll_gas", "nu_coll_intruder", "seed",
           "wall_time", "Lambda_blocks", "error_flag")


def theory(omega: float, M: float, order: int, phi: float = PHI) -> float:
    return float(thermal_diffusion_factor(d=3, M=M, omega=omega, phi=phi, alpha=ALPHA,
                                          gstar=0.0, order=order))


def scene_for(omega: float, M: float, budget: str, index: int) -> dict[str, Any]:
    """One fig3 point in the Enskog slab (L = 30 lambda_ref = 39 Enskog mean free paths at
    the mean density, 120 cells of lambda_E/3, walls 0.65/0.4, dt = 0.13 mean free times)."""
    guess = round(0.5 * (theory(omega, M, 1) + theory(omega, M, 2)), 4)
    return {
        "name": f"enskog_fig3_w{omega:g}_M{M:g}_{budget}",
        "description": "d=3, phi=0.1, alpha=alpha0=0.8, g*=0: Lambda (1) in an Enskog slab "
                       "with local energy balance",
        "system": {"d": 3, "M": M, "omega": omega, "phi": PHI, "alpha": ALPHA},
        "effects": {"thermostat": True, "dense": True},
        "observables": {"gamma": True},
        "geometry": {"kind": "slab", "length": 30.0, "cells": 120, "bulk_margin": 4.0,
                     "intruder_margin": 3.0, "intruder_start_lambda": guess},
        "walls": {"T_bottom": 0.65, "T_top": 0.4},
        "field": {"g": 0.0},
        "budget": {"dt": 0.02, "sample_every": 0.2, "seed": SEED_BASE.get(budget, 9100) + index,
                   "checkpoint_every": 60.0, **BUDGETS[budget]},
    }


def _num(x: Any) -> float:
    return math.nan if x is None else float(x)


def row_of(sc: dict, r) -> dict[str, Any]:
    sy = sc["system"]
    return {"omega": sy["omega"], "M": sy["M"], "phi_bulk": r.phi_bulk,
            "Lambda": _num(r.Lambda), "Lambda_err": _num(r.Lambda_err),
            "status": r.Lambda_status, "Lambda_first": _num(r.Lambda_first),
            "Lambda_first_err": _num(r.Lambda_first_err), "Lambda_last": _num(r.Lambda_last),
            "Lambda_last_err": _num(r.Lambda_last_err), "curvature": _num(r.curvature),
            "curvature_err": _num(r.curvature_err),
            "Lambda_sonine1": r.Lambda_theory.get("1"), "Lambda_sonine2": r.Lambda_theory.get("2"),
            "gamma": r.gamma, "gamma_err": r.gamma_err, "gamma_theory": r.gamma_theory,
            "dlnT": r.dlnT, "lambda_grad_max": r.lambda_grad_max, "bulk_lo": r.bulk[0],
            "bulk_hi": r.bulk[1], "nu_coll_gas": r.nu_coll_gas,
            "nu_coll_intruder": r.nu_coll_intruder, "seed": sc["budget"]["seed"],
            "wall_time": r.wall_time, "Lambda_blocks": _num(r.Lambda_blocks),
            "error_flag": r.Lambda_error_flag,
            "Lambda_trace": list(r.Lambda_trace)}  # per batch: errors can be recomputed


def write_rows(rows: list[dict], scenes: list[dict], data: Path) -> None:
    """granseg/data/enskog_fig3.{csv,json} (atomically): the points with their scenes."""
    data.mkdir(parents=True, exist_ok=True)
    tmp = data / "enskog_fig3.csv.tmp"
    with open(tmp, "w", newline="") as fh:
        w = csv.DictWriter(fh, COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r[k]) for k in COLUMNS})
    tmp.replace(data / "enskog_fig3.csv")
    tmp = data / "enskog_fig3.json.tmp"
    tmp.write_text(json.dumps({"points": rows, "scenes": scenes}, indent=1, sort_keys=True,
                              default=float))
    tmp.replace(data / "enskog_fig3.json")


def stored_points() -> list[dict]:
    """Rows of granseg/data/enskog_fig3.csv (empty if absent)."""
    path = resources.files("granseg") / "data" / "enskog_fig3.csv"
    if not path.is_file():
        return []
    with path.open() as fh:
        return [{k: (v if k == "status" else (float(v) if v else np.nan)) for k, v in r.items()}
                for r in csv.DictReader(fh)]


def verdict(row: dict) -> str:
    """'BNE' / 'RBNE' when the measured Lambda is two standard errors from 0, else
    'undecided'; 'not measured' when the simulator says so."""
    if row["status"] != "measured":
        return "not measured"
    lam, err = row["Lambda"], row["Lambda_err"]
    if abs(lam) < 2.0 * err:
        return "undecided"
    return "BNE" if lam > 0 else "RBNE"


#: Marker colours by verdict.
_COLOURS = {"BNE": "#2166ac", "RBNE": "#c0392b", "undecided": "0.5", "not measured": "0.5"}
#: The points of the fast budget: where the two Sonine orders disagree in sign.
FAST_POINTS = POINTS[:4]


def fast_points(progress=None) -> list[dict]:
    """Run the fast budget at FAST_POINTS (one process, minutes; larger errors)."""
    from ..dsmc import simulate

    rows = []
    for i, (w, m) in enumerate(FAST_POINTS):
        sc = scene_for(w, m, "fast", POINTS.index((w, m)))
        rows.append(row_of(sc, simulate(sc, progress=False)))
        if progress:
            progress(i + 1, len(FAST_POINTS))
    return rows


def build_fig3_dsmc(out: Path, budget: str = "fast", progress=None):
    """fig3's boundaries (first Sonine with and without dgamma, second Sonine) with the DSMC
    markers coloured by the measured sign of Lambda."""
    from ._common import agg_figure, finish, note_missing
    from .dsmc_points import check_budget
    from .phase import FIGURES, PHASE_COLUMNS, diagrams, phase_rows, plot

    from ._common import FigureResult
    check_budget(budget)
    res = FigureResult("fig3-dsmc")
    dias = diagrams("fig3")
    _title, _params, curves = FIGURES["fig3"]
    fig, (ax,) = agg_figure(width=5.4, height=4.9)
    plot(ax, dias, curves, shade=list(dias)[-1])
    sets = [("stored long runs", stored_points(), "o")]
    if budget == "fast":
        sets.append(("fast budget", fast_points(progress), "s"))
    if not sets[0][1]:
        res.missing.append("DSMC long runs: granseg/data/enskog_fig3.csv absent "
                           "(python -m tools.enskog_fig3)")
    lines = []
    for label, rows, mk in sets:
        for r in rows:
            v = verdict(r)
            filled = v in ("BNE", "RBNE")
            c = _COLOURS[v]
            ax.plot(r["omega"] + (0.04 if mk == "s" else 0.0), r["M"], mk, ms=6, color=c,
                    mfc=c if filled else "none", mew=1.2, zorder=5)
            res.numbers[f"{label} omega={r['omega']:g} M={r['M']:g}"] = (
                float(r["Lambda"]), float(r["Lambda_err"]), v)
            lines.append(f"DSMC {label}: omega={r['omega']:g}, M={r['M']:g}: Lambda = "
                         f"{r['Lambda']:+.3f} ± {r['Lambda_err']:.3f} -> {v} ({r['status']})")
    for v in ("BNE", "RBNE", "undecided"):
        ax.plot([], [], "o", color=_COLOURS[v], mfc=_COLOURS[v] if v != "undecided" else "none",
                label=f"DSMC: {v}" + (" / not measured" if v == "undecided" else ""))
    ax.set_title("fig3 with Enskog DSMC: $\\phi = 0.1$, $g^* = 0$, $\\alpha = \\alpha_0 = 0.8$",
                 fontsize=9)
    fig.legend(fontsize=7, loc="outside lower center", ncols=2, frameon=False)
    note_missing(fig, res.missing)
    res.key = "; ".join(f"({k.split('omega=')[1]}): {v[2]}" for k, v in res.numbers.items()
                        if k.startswith("stored")) or "no stored DSMC points"
    header = ["figure fig3-dsmc: fig3's Lambda = 0 boundaries and the sign of Lambda measured by "
              "the Enskog slab DSMC (verdict: |Lambda| > 2 standard errors)"] + lines + [
              "columns: " + ", ".join(PHASE_COLUMNS)]
    return finish(res, out, fig, [], PHASE_COLUMNS, header, rows=phase_rows(dias))
