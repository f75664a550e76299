"""D* and D^T* measured: Lambda(g*) from the slab DSMC at three gravity strengths, D0* from
the homogeneous DSMC, against the first and second Sonine approximations.

    python -m tools.slab_diffusion [--data DIR] [--runs DIR]

At phi = 0 (beta = p* = 1), (4) reads Lambda = [D^T* - (1 + g*)(D0* + D*)]/D0*: linear in g*
with slope s = -(D0* + D*)/D0* and intercept Lambda_0 = (D^T* - D0* - D*)/D0*, so
D* = -D0* (1 + s) and D^T* = D0* (Lambda_0 - s). The slab points are those of
tools/slab_fig2 (g = 0, granseg/data/slab_fig2.json) and of its --gravity series
(granseg/data/slab_fig2_gravity.json); s and Lambda_0 come from a weighted least-squares
line through (g*, Lambda) with the errors of both propagated (errors of g* are ~1 %, neglected).
D0* is measured here by the homogeneous DSMC (mean-square displacement) at the same point.
Writes granseg/data/slab_diffusion.{csv,json}.
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import granseg  # noqa: E402
from granseg.dsmc import simulate  # noqa: E402


def d0_scene(omega: float, alpha: float, alpha0: float, seed: int) -> dict:
    """Homogeneous dilute heated gas at the slab point; MSD windows in units of the intruder's
    velocity relaxation time 1/(nu nu_D*) (nu_D* of the theory, used only for the windows)."""
    M = omega ** 3
    tv = 1.0 / float(granseg.coefficients(d=3, M=M, omega=omega, phi=0.0, alpha=alpha,
                                          alpha0=alpha0).nu_D_star)
    return {"name": f"D0_w{omega:g}_a{alpha:g}_a0{alpha0:g}",
            "system": {"d": 3, "M": M, "omega": omega, "phi": 0.0, "alpha": alpha,
                       "alpha0": alpha0},
            "effects": {"thermostat": True, "dense": False},
            "observables": {"gamma": True, "D0": True, "msd_segment": 12 * tv,
                            "msd_fit_from": 5 * tv, "subensembles": 10},
            "budget": {"particles": 20000, "intruders": 20000, "dt": 2.5e-3,
                       "sample_every": tv / 4, "equilibration": 10.0,
                       "duration": 120 * tv, "seed": seed, "batches": 10}}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", default=str(ROOT / "granseg" / "data"))
    ap.add_argument("--runs", default="granseg-runs/slab_diffusion")
    ap.add_argument("--include-flagged", action="store_true",
                    help="also use points the slab reports as not relaxed or curved (under "
                         "gravity g* varies along the slab, so ln(n0/n) vs ln T curves)")
    args = ap.parse_args(argv)
    data = Path(args.data)
    pts = json.loads((data / "slab_fig2.json").read_text())["points"]
    pts += json.loads((data / "slab_fig2_gravity.json").read_text())["points"]
    groups: dict[tuple, list] = {}
    for p in pts:
        if p["Lambda"] is None or (p["status"] != "measured" and not args.include_flagged):
            continue
        groups.setdefault((p["omega"], p["alpha"], p["alpha0"]), []).append(p)
    rows, scenes = [], []
    usable = [(key, ps) for key, ps in sorted(groups.items()) if len({p["g"] for p in ps}) >= 2]
    for i, ((w, a, a0), ps) in enumerate(usable):
        x = np.array([p["gstar"] for p in ps])
        y = np.array([p["Lambda"] for p in ps])
        e = np.array([p["Lambda_err"] for p in ps])
        A = np.vstack([np.ones_like(x), x]).T / e[:, None]
        cov = np.linalg.inv(A.T @ A)
        lam0, s = cov @ (A.T @ (y / e))
        chi2 = float(np.sum(((y - lam0 - s * x) / e) ** 2))
        scenes.append(d0_scene(w, a, a0, 9100 + i))
        h = simulate(scenes[-1], out=args.runs, resume=True, progress=True)
        D0, D0e = h.D0_star, h.D0_star_err
        # D* = -D0 (1 + s), D^T* = D0 (Lambda_0 - s), errors from cov(lam0, s) and D0
        D = -D0 * (1 + s)
        DT = D0 * (lam0 - s)
        D_err = math.sqrt((D0 * cov[1, 1] ** 0.5) ** 2 + ((1 + s) * D0e) ** 2)
        DT_err = math.sqrt(D0 ** 2 * (cov[0, 0] + cov[1, 1] - 2 * cov[0, 1])
                           + ((lam0 - s) * D0e) ** 2)
        row = {"omega": w, "M": w ** 3, "alpha": a, "alpha0": a0, "points": len(ps),
               "chi2": chi2, "Lambda0": float(lam0), "Lambda0_err": float(cov[0, 0] ** 0.5),
               "slope": float(s), "slope_err": float(cov[1, 1] ** 0.5),
               "D0_star": D0, "D0_star_err": D0e, "D_star": float(D), "D_star_err": D_err,
               "DT_star": float(DT), "DT_star_err": DT_err, "gamma_homogeneous": h.gamma,
               "statuses": "; ".join(f"g={p['g']:g}: {p['status']}" for p in ps)}
        for order in (1, 2):
            c = granseg.coefficients(d=3, M=w ** 3, omega=w, phi=0.0, alpha=a, alpha0=a0,
                                     order=order)
            row[f"D0_star_sonine{order}"] = float(c.D0_star)
            row[f"D_star_sonine{order}"] = float(c.D_star)
            row[f"DT_star_sonine{order}"] = float(c.DT_star)
        rows.append(row)
        print(json.dumps(row), flush=True)
    cols = list(rows[0]) if rows else []
    with open(data / "slab_diffusion.csv", "w", newline="") as fh:
        wr = csv.DictWriter(fh, cols)
        wr.writeheader()
        wr.writerows(rows)
    (data / "slab_diffusion.json").write_text(json.dumps(
        {"rows": rows, "homogeneous_scenes": scenes}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
