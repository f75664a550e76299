"""D* and D^T* measured in the Enskog slab at phi = 0.1 and 0.2: Lambda at g = 0 and two
gravity strengths, D0* from the homogeneous Enskog DSMC, beside the Sonine orders of
granseg.parameters.COMPARE_ORDERS.

    python -m tools.enskog_diffusion [--data DIR] [--runs DIR] [--workers K] [--phis 0.1,0.2]
                                     [--gravity 0,0.01]

Scenes: granseg.campaigns.enskog_diffusion. (4):
Lambda = [beta D^T* - (p* + g*)(D0* + D*)]/(beta D0*) is linear in g* with slope
s = -(D0* + D*)/(beta D0*) and intercept Lambda_0 = D^T*/D0* + p* s, so
D* = -D0* (1 + beta s), D^T* = D0* (Lambda_0 - p* s), p* and beta = d(phi p*)/dphi at the
runs' mean bulk phi. s and Lambda_0: weighted least-squares line through the three
(g*, Lambda) (errors of g*, ~1 %, neglected). The slab numbers are recomputed from each
run's checkpoint (every batch kept) by the current estimators over the last ANALYSED[phi]
of the production (at phi = 0.2 the first 600/nu are not analysed); each point reports its
error flag (< 8 independent blocks) and the start's memory left in the analysed window
(start_memory). Every run is resumable under --runs (--gravity: only some g, to spread them
over processes; no data written); granseg/data/enskog_diffusion.{csv,json} holds the runs'
rows (slab points with their per-batch Lambda traces) and the fits per phi (derived rows,
the CSV), every scene and seed; rows of the phis not run are kept.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np

from granseg.campaigns.enskog_diffusion import (ALPHA, ANALYSED, DESCRIPTION, GRAVITY, M, OMEGA,
                                                scenes, slab_scene)
from granseg.dsmc.campaign import Campaign, run_campaign
from granseg.parameters import COMPARE_ORDERS

ROOT = Path(__file__).resolve().parents[1]
ORDERS = COMPARE_ORDERS
COLUMNS = ("phi", "phi_bulk", "phi_bulk_spread", "omega", "M", "alpha", "points", "chi2",
           "Lambda0", "Lambda0_err", "slope", "slope_err", "p_star", "beta", "D0_star",
           "D0_star_err", "D_star", "D_star_err", "DT_star", "DT_star_err", "gamma_homogeneous",
           "statuses", *(f"{q}_sonine{o}" for o in ORDERS
                         for q in ("D0_star", "D_star", "DT_star", "Lambda0")))


def reanalysed(sc: dict, runs: str, r: Any) -> dict:
    """The finished slab run's statistics over the last ANALYSED[phi] of its production,
    recomputed from its checkpoint by the current estimators (granseg.dsmc.reanalyse;
    Lambda_trace_all: the whole production's trace)."""
    from granseg.dsmc import reanalyse
    from granseg.dsmc.scene import load_scene

    b = sc["budget"]
    keep = round(b["batches"] * ANALYSED[sc["system"]["phi"]] / b["duration"])
    run_dir = Path(runs) / load_scene(sc).label()
    trace = list(reanalyse(run_dir).Lambda_trace)
    out = reanalyse(run_dir, last_batches=keep).summary()
    out.update(wall_time=r.wall_time, kernel=r.kernel, Lambda_trace_all=trace)
    out["start_memory"], out["start_memory_err"] = start_memory(
        trace, b["equilibration"] / 2, b["duration"], keep / b["batches"],
        out["Lambda_tau_mode"])
    return out


def start_memory(trace: list[float], since_start: float, duration: float, kept: float,
                 tau: float) -> tuple[float, float]:
    """What the analysed window still remembers of the intruders' start: Lambda_i =
    Lambda_inf + A exp(-t_i/tau) fitted to the whole production's batch trace (t_i from the
    restart half-way through the equilibration, tau the profile's slowest mode), averaged
    over the analysed last fraction `kept` of the batches; the error from the trace's
    scatter about the fit (batches taken as independent: indicative only)."""
    y = np.asarray(trace, float)
    k = y.size
    t = since_start + duration / k * (np.arange(k) + 0.5)
    X = np.column_stack([np.ones(k), np.exp(-t / tau)])
    coef, *_ = np.linalg.lstsq(X, y, rcond=None)
    s2 = np.sum((y - X @ coef) ** 2) / (k - 2)
    cov = s2 * np.linalg.inv(X.T @ X)
    w = np.exp(-t[k - round(kept * k):] / tau).mean()
    return float(coef[1] * w), float(math.sqrt(cov[1, 1]) * w)


def fit(phi: float, points: list[dict], hom: dict) -> dict:
    """The row of one phi: line through (g*, Lambda), D0* of the homogeneous run, D*, D^T*
    by (4) at the mean bulk phi, the theory at the same phi."""
    import granseg
    x = np.array([p["gstar"] if p["g"] > 0 else 0.0 for p in points])
    y = np.array([p["Lambda"] for p in points])
    e = np.array([p["Lambda_err"] for p in points])
    (s, lam0), cov = np.polyfit(x, y, 1, w=1.0 / e, cov="unscaled")
    cov = cov[::-1, ::-1]  # order (Lambda_0, s)
    chi2 = float(np.sum(((y - lam0 - s * x) / e) ** 2))
    phib = float(np.mean([p["phi_bulk"] for p in points]))
    c1 = granseg.coefficients(d=3, M=M, omega=OMEGA, phi=phib, alpha=ALPHA, order=1)
    ps, beta = float(c1.p_star), float(c1.beta)
    D0, D0e = hom["D0_star"], hom["D0_star_err"]
    D = -D0 * (1 + beta * s)
    DT = D0 * (lam0 - ps * s)
    D_err = math.sqrt((D0 * beta) ** 2 * cov[1, 1] + ((1 + beta * s) * D0e) ** 2)
    DT_err = math.sqrt(D0 ** 2 * (cov[0, 0] + ps ** 2 * cov[1, 1] - 2 * ps * cov[0, 1])
                       + ((lam0 - ps * s) * D0e) ** 2)
    row = {"phi": phi, "phi_bulk": phib,
           "phi_bulk_spread": float(np.ptp([p["phi_bulk"] for p in points])),
           "omega": OMEGA, "M": M, "alpha": ALPHA, "points": len(points), "chi2": chi2,
           "Lambda0": float(lam0), "Lambda0_err": float(cov[0, 0] ** 0.5), "slope": float(s),
           "slope_err": float(cov[1, 1] ** 0.5), "p_star": ps, "beta": beta,
           "D0_star": D0, "D0_star_err": D0e, "D_star": float(D), "D_star_err": D_err,
           "DT_star": float(DT), "DT_star_err": DT_err, "gamma_homogeneous": hom["gamma"],
           "statuses": "; ".join(f"g={p['g']:g}: {p['status']}"
                                 + (f" ({p['error_flag']})" if p.get("error_flag") else "")
                                 for p in points)}
    for order in ORDERS:
        c = granseg.coefficients(d=3, M=M, omega=OMEGA, phi=phib, alpha=ALPHA, order=order)
        row[f"D0_star_sonine{order}"] = float(c.D0_star)
        row[f"D_star_sonine{order}"] = float(c.D_star)
        row[f"DT_star_sonine{order}"] = float(c.DT_star)
        row[f"Lambda0_sonine{order}"] = float(granseg.thermal_diffusion_factor(
            d=3, M=M, omega=OMEGA, phi=phib, alpha=ALPHA, gstar=0.0, order=order))
    return row


def slab_point(sc: dict, r: dict) -> dict:
    return {"phi": sc["system"]["phi"], "g": sc["field"]["g"], "gstar": r["gstar"],
            "gstar_err": r["gstar_err"], "Lambda": r["Lambda"], "Lambda_err": r["Lambda_err"],
            "status": r["Lambda_status"], "error_flag": r["Lambda_error_flag"],
            "Lambda_tau_mode": r["Lambda_tau_mode"], "Lambda_blocks": r["Lambda_blocks"],
            "start_memory": r["start_memory"], "start_memory_err": r["start_memory_err"],
            "Lambda_trace": r["Lambda_trace_all"], "analysed": ANALYSED[sc["system"]["phi"]],
            "curvature": r["curvature"],
            "curvature_err": r["curvature_err"], "phi_bulk": r["phi_bulk"],
            "gamma": r["gamma"], "gamma_err": r["gamma_err"], "seed": sc["budget"]["seed"],
            "wall_time": r["wall_time"]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", default=str(ROOT / "granseg" / "data"))
    ap.add_argument("--runs", default="granseg-runs/enskog_diffusion")
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--phis", default="0.1,0.2")
    ap.add_argument("--gravity", default=None,
                    help="run only these g (comma-separated, of 0, 0.01, 0.02); no data "
                         "written (for spreading the points over processes)")
    args = ap.parse_args(argv)
    phis = [float(x) for x in args.phis.split(",")]
    if args.gravity is not None:
        run_campaign([slab_scene(phi, float(g)) for phi in phis for g in args.gravity.split(",")],
                     out=args.runs, resume=True, workers=args.workers)
        return 0

    def row(sc: dict, r: Any) -> dict:
        if "geometry" not in sc:  # the homogeneous D0* run
            return {"phi": sc["system"]["phi"], "D0_star": r.D0_star,
                    "D0_star_err": r.D0_star_err, "gamma": r.gamma}
        return slab_point(sc, reanalysed(sc, args.runs, r))

    def derive(runs: list[dict]) -> list[dict]:
        out = []
        for phi in sorted({r["phi"] for r in runs}):
            hom = [r for r in runs if r["phi"] == phi and "g" not in r]
            pts = sorted((r for r in runs if r["phi"] == phi and "g" in r), key=lambda r: r["g"])
            if hom and len(pts) == len(GRAVITY):
                out.append({**fit(phi, pts, hom[0]),
                            "derived_from": [hom[0]["digest"]] + [p["digest"] for p in pts]})
        return out

    Campaign("enskog_diffusion", DESCRIPTION, [s for phi in phis for s in scenes(phi)], row,
             columns=COLUMNS, derive=derive, csv="derived", derived_key=lambda r: r["phi"],
             arrange=lambda rows: sorted(rows, key=lambda r: (r["phi"], r.get("g", -1.0)))
             ).run(args.data, args.runs, resume=True, workers=args.workers, progress=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
