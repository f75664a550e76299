"""D* and D^T* measured in the Enskog slab at phi = 0.1 and 0.2: Lambda at g = 0 and two
gravity strengths, D0* from the homogeneous Enskog DSMC, beside the Sonine orders 1, 2, N.

    python -m tools.enskog_diffusion [--data DIR] [--runs DIR] [--workers K] [--phis 0.1,0.2]
                                     [--gravity 0,0.01]

d = 3, sigma0/sigma = 2, m0/m = 1, alpha = alpha0 = 0.8 (the fig3 point whose Lambda the slab
resolves best: -0.62 +- 0.03, light enough to relax within the fig3 budget). (4):
Lambda = [beta D^T* - (p* + g*)(D0* + D*)]/(beta D0*) is linear in g* with slope
s = -(D0* + D*)/(beta D0*) and intercept Lambda_0 = D^T*/D0* + p* s, so
D* = -D0* (1 + beta s), D^T* = D0* (Lambda_0 - p* s), p* and beta = d(phi p*)/dphi at the
runs' mean bulk phi. s and Lambda_0: weighted least-squares line through the three
(g*, Lambda) (errors of g*, ~1 %, neglected). Slab scenes are the fig3 ones
(granseg.figures.enskog_fig3.scene_for, walls 0.65/0.4) shortened to L = 20 lambda_ref in 80
cells with 4000 + 4000 particles, so that the intruder profile relaxes (its slowest mode,
slab_run.intruder_mode_time of the measured profile: 47/nu at phi = 0.1; ~200/nu at
phi = 0.2, where two thirds of the intruders sit in the wall layers, against a flat
L^2/(pi^2 D) of 53/nu), under the gravity g (g* = g/dT/dz ~ 0, -0.2, -0.4), dt = 0.02/nu
(phi = 0.1) and 0.015/nu (phi = 0.2, chi 1.35x larger), 240/nu and 360/nu equilibration,
400/nu and 1800/nu production (see PRODUCTION, ANALYSED: at phi = 0.2 the first 600/nu
are not analysed). The slab numbers are recomputed from each run's checkpoint (every batch
kept) with the current estimators; each point reports its error flag (< 8 independent
blocks) and the start's memory left in the analysed window (start_memory). Every run is
resumable under --runs (--gravity: only some g, to spread them over processes);
granseg/data/enskog_diffusion.{csv,json} (rows, slab points with their per-batch Lambda
traces, every scene and seed) is rewritten for the phis run, keeping the others.
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

from granseg.figures.enskog_fig3 import scene_for  # noqa: E402

OMEGA, M, ALPHA = 2.0, 1.0, 0.8
GRAVITY = (0.0, 0.01, 0.02)
DT = {0.1: 0.02, 0.2: 0.015}
#: Equilibration (1/nu; intruders restart half-way): the intruder profile's slowest mode
#: relaxes over L^2/(pi^2 D) = 41/nu (phi = 0.1) and 59/nu (phi = 0.2) in this slab (D from
#: D0* = (m0 nu/T) D_self); half the equilibration is ~3 of those.
EQUILIBRATION = {0.1: 240.0, 0.2: 360.0}
#: Production (1/nu) in BATCHES batches: with 4000 tracers Lambda fluctuates by ~0.11 over
#: windows of 50/nu (the slowest mode's shot noise, correlated over ~tau), so a point needs
#: ~10 tau for |error| ~ 0.04 (docs/FINDINGS.md F19, F18). phi = 0.2: the first 600/nu (40
#: batches) were run first and did not relax (F19); at this density the intruders adsorb at
#: the walls and the slowest mode of the profile is ~200/nu, not L^2/(pi^2 D) = 59/nu
#: (docs/FINDINGS.md F24), so the production was extended (bit-identically, the batch
#: length kept) to 1800/nu and only its last ANALYSED[phi] is used.
PRODUCTION = {0.1: 400.0, 0.2: 1800.0}
BATCHES = {0.1: 40, 0.2: 120}
#: Length of production (1/nu, at its end) that enters the analysis; the rest of the
#: production counts as equilibration (its relaxation shows in Lambda_trace).
ANALYSED = {0.1: 400.0, 0.2: 1200.0}
#: Seeds 9300 + 3 * PHI_INDEX[phi] + (0, 1, 2), whichever phis a call runs.
PHI_INDEX = {0.1: 0, 0.2: 1}
ORDERS = (1, 2, 4)


def slab_scene(phi: float, g: float, index: int) -> dict:
    """The fig3 slab at solid fraction phi under gravity g (intruders restart from the mean
    of Lambda[1], Lambda[2] at the g* this g is expected to give)."""
    import granseg
    sc = scene_for(OMEGA, M, "long", 0)
    gstar_guess = -g / 0.052  # dT/dz ~ -0.052 in the bulk of this slab
    guess = np.mean([float(granseg.thermal_diffusion_factor(
        d=3, M=M, omega=OMEGA, phi=phi, alpha=ALPHA, gstar=gstar_guess, order=o))
        for o in (1, 2)])
    sc["name"] = f"enskog_diffusion_phi{phi:g}_g{g:g}"
    sc["description"] = ("d=3, sigma0/sigma=2, m0/m=1, alpha=alpha0=0.8: Lambda(g*) in an "
                         "Enskog slab with local energy balance, for D*, D^T*")
    sc["system"]["phi"] = phi
    sc["field"]["g"] = g
    sc["geometry"].update({"length": 20.0, "cells": 80})
    sc["geometry"]["intruder_start_lambda"] = round(float(guess), 4)
    sc["budget"].update({"dt": DT[phi], "equilibration": EQUILIBRATION[phi],
                         "duration": PRODUCTION[phi], "batches": BATCHES[phi],
                         "particles": 4000, "intruders": 4000, "seed": 9300 + index})
    return sc


def d0_scene(phi: float, index: int) -> dict:
    """Homogeneous heated Enskog gas at the slab point; MSD windows in units of the
    intruder's velocity relaxation time 1/(nu nu_D*) (nu_D* of the theory, for the windows)."""
    import granseg
    tv = 1.0 / float(granseg.coefficients(d=3, M=M, omega=OMEGA, phi=phi, alpha=ALPHA).nu_D_star)
    return {"name": f"enskog_diffusion_D0_phi{phi:g}",
            "system": {"d": 3, "M": M, "omega": OMEGA, "phi": phi, "alpha": ALPHA},
            "effects": {"thermostat": True, "dense": True},
            "observables": {"gamma": True, "D0": True, "msd_segment": 12 * tv,
                            "msd_fit_from": 5 * tv, "subensembles": 10},
            "budget": {"particles": 20000, "intruders": 20000, "dt": DT[phi] / 4,
                       "sample_every": tv / 4, "equilibration": 10.0,
                       "duration": 120 * tv, "seed": 9400 + index, "batches": 10}}


def _run(args: tuple) -> dict:
    from tools.dsmc_paper_points import run_or_reuse
    sc, runs = args
    r = run_or_reuse(sc, Path(runs), resume=True, collect=False)
    return {k: getattr(r, k) for k in vars(r) if k != "profiles"} \
        if not hasattr(r, "summary") else r.summary()


def analysed(sc: dict, runs: str, r: dict) -> dict:
    """The finished slab run's statistics over the last ANALYSED[phi] of its production,
    recomputed from its checkpoint (which keeps every batch's accumulators) by the current
    estimators; wall_time and kernel from the run's result."""
    from granseg.dsmc import checkpoint
    from granseg.dsmc.slab import analysis, setup as slab_setup, spec as slab_spec
    from granseg.dsmc.scene import load_scene
    scene = load_scene(sc)
    su, spec = slab_setup.setup(scene), slab_spec.spec_for(scene)
    st = checkpoint.load(Path(runs) / sc["name"] / "checkpoint.npz", scene.to_dict())
    b = sc["budget"]
    keep = round(b["batches"] * ANALYSED[sc["system"]["phi"]] / b["duration"])
    trace = analysis.analyse(scene, su, spec, st, True).Lambda_trace  # whole production
    for k in ("acc_prof", "acc_tally", "acc_n"):
        st[k] = st[k][b["batches"] - keep:]
    out = analysis.analyse(scene, su, spec, st, True).summary()
    out.update(wall_time=r["wall_time"], kernel=r["kernel"], Lambda_trace_all=trace)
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
    data = Path(args.data)
    rows, points, scenes = [], [], []
    for phi in phis:
        i = PHI_INDEX[phi]
        scs = [slab_scene(phi, g, 3 * i + k) for k, g in enumerate(GRAVITY)]
        hsc = d0_scene(phi, i)
        if args.gravity is not None:
            want = [float(x) for x in args.gravity.split(",")]
            with ProcessPoolExecutor(max_workers=max(1, args.workers)) as ex:
                list(ex.map(_run, [(s, args.runs) for s in scs if s["field"]["g"] in want]))
            continue
        with ProcessPoolExecutor(max_workers=max(1, args.workers)) as ex:
            res = list(ex.map(_run, [(s, args.runs) for s in [hsc] + scs]))
        res[1:] = [analysed(s, args.runs, r) for s, r in zip(scs, res[1:])]
        pts = [slab_point(s, r) for s, r in zip(scs, res[1:])]
        for p in pts:
            print(json.dumps(p), flush=True)
        rows.append(fit(phi, pts, res[0]))
        points += pts
        scenes += [hsc] + scs
        print(json.dumps(rows[-1]), flush=True)
    if rows:  # keep the stored rows of the phis not run here
        old = json.loads((data / "enskog_diffusion.json").read_text()) \
            if (data / "enskog_diffusion.json").exists() else {}
        keep = lambda items, f: [x for x in items if f(x) not in phis]  # noqa: E731
        rows = sorted(keep(old.get("rows", []), lambda x: x["phi"]) + rows,
                      key=lambda x: x["phi"])
        points = sorted(keep(old.get("slab_points", []), lambda x: x["phi"]) + points,
                        key=lambda x: (x["phi"], x["g"]))
        scenes = keep(old.get("scenes", []), lambda x: x["system"]["phi"]) + scenes
        cols = list(rows[0])
        with open(data / "enskog_diffusion.csv", "w", newline="") as fh:
            wr = csv.DictWriter(fh, cols)
            wr.writeheader()
            wr.writerows(rows)
        (data / "enskog_diffusion.json").write_text(json.dumps(
            {"rows": rows, "slab_points": points, "scenes": scenes}, indent=1, default=float))
    return 0


if __name__ == "__main__":
    sys.exit(main())
