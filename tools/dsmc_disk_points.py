"""DSMC data for dense disks: gamma and D0* of an intruder in a heated hard-disk gas.

    python -m tools.dsmc_disk_points [--runs DIR] [--data DIR] [--resume] [--collect]

d = 2, omega = 2, alpha0 = alpha, phi in {0.2, 0.4}, M in {1/8, 2}, alpha in {1, 0.9, 0.5}
(alpha = 1 gives the normalisation D0*(alpha)/D0*(1)). One process, points in sequence;
every point checkpoints under --runs (resumable with --resume, bit-identical; finished
points are reused) and granseg/data/dsmc_disk_points.{csv,json} are rewritten after every
finished point. Error bars are one standard error. The theory columns (Sonine orders 1, 2
from granseg.coefficients) are a convenience; tests/test_dsmc_disks.py recomputes them.
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

from tools.dsmc_paper_points import measured_row, report, run_or_reuse

D = 2
OMEGA = 2.0
PHIS = (0.2, 0.4)
MASSES = (0.125, 2.0)
ALPHAS = (1.0, 0.9, 0.5)
STEM = "dsmc_disk_points"

#: MSD windows (msd_fit_from, msd_segment) in 1/nu per (phi, M): the fit starts after
#: >= 8 velocity relaxation times 1/(nu nu_D*) at the smallest nu_D* of the alpha range
#: (nu_D* from (n4): 9.4, 2.6 at phi = 0.2 and 15.9, 4.3 at phi = 0.4 for M = 1/8, 2).
WINDOWS = {(0.2, 0.125): (1.0, 3.0), (0.2, 2.0): (3.5, 10.0),
           (0.4, 0.125): (0.6, 2.0), (0.4, 2.0): (2.0, 6.0)}


def scene_for(phi: float, M: float, alpha: float, seed: int) -> dict:
    """One dense-disk point: 5e4 gas particles and 5e4 intruders at the paper's time step."""
    fit_from, segment = WINDOWS[(phi, M)]
    return {
        "name": f"disks_phi{phi:g}_M{M:g}_alpha{alpha:g}",
        "description": f"d=2, omega={OMEGA:g}, phi={phi:g}, alpha0=alpha (dense disks)",
        "system": {"d": D, "M": M, "omega": OMEGA, "phi": phi, "alpha": alpha},
        "effects": {"thermostat": True, "dense": True},
        "observables": {"gamma": True, "D0": True, "cooling_rate": True, "a2": True,
                        "msd_segment": segment, "msd_fit_from": fit_from, "subensembles": 10},
        "budget": {"particles": 50000, "intruders": 50000, "dt": 2.5e-4,
                   "sample_every": 0.25, "equilibration": 10.0 if M >= 1 else 5.0,
                   "duration": 8 * segment, "seed": seed, "batches": 10,
                   "checkpoint_every": 60.0},
    }


def theory(phi: float, M: float, alpha: float) -> dict:
    """gamma and D0* in Sonine orders 1, 2 from granseg.coefficients (empty if refused)."""
    import granseg

    out = {}
    for order in (1, 2):
        try:
            c = granseg.coefficients(d=D, M=M, omega=OMEGA, phi=phi, alpha=alpha, order=order)
        except ValueError:
            continue
        out[f"D0_star_sonine{order}"] = float(c.D0_star)
        out["gamma_theory"] = float(c.gamma)
    return out


COLS = ["d", "omega", "phi", "M", "alpha", "alpha0", "gamma", "gamma_err", "gamma_theory",
        "D0_star", "D0_star_err", "D0_ratio", "D0_ratio_err", "D0_star_sonine1",
        "D0_ratio_sonine1", "D0_star_sonine2", "D0_ratio_sonine2", "T", "a2", "a2_intruder",
        "zeta_star", "seed"]


def write(rows: list[dict], scenes: dict, data: Path) -> None:
    """Rewrite the CSV and JSON atomically; D0_ratio = D0*(alpha)/D0*(1) at the same phi, M."""
    groups: dict = {}
    for r in rows:
        groups.setdefault((r["phi"], r["M"]), {})[r["alpha"]] = r
    out = []
    for _, pts in sorted(groups.items()):
        ref = pts.get(1.0)
        for a, r in sorted(pts.items(), reverse=True):
            row = dict(r)
            if ref is not None:
                q = r["D0_star"] / ref["D0_star"]
                row["D0_ratio"] = q
                row["D0_ratio_err"] = 0.0 if a == 1.0 else q * math.hypot(
                    r["D0_star_err"] / r["D0_star"], ref["D0_star_err"] / ref["D0_star"])
                for o in (1, 2):
                    k = f"D0_star_sonine{o}"
                    if k in r and k in ref:
                        row[f"D0_ratio_sonine{o}"] = r[k] / ref[k]
            out.append(row)
    data.mkdir(parents=True, exist_ok=True)
    tmp = data / f"{STEM}.csv.tmp"
    with open(tmp, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLS, extrasaction="ignore")
        w.writeheader()
        for row in out:
            w.writerow({k: (f"{row[k]:.6g}" if isinstance(row.get(k), float) else row.get(k, ""))
                        for k in COLS})
    tmp.replace(data / f"{STEM}.csv")
    meta = {"description": "DSMC (granseg.dsmc) of the homogeneous Enskog-Lorentz equation for "
                           "hard disks (d=2), heated by a white-noise thermostat; omega=2, "
                           "alpha0=alpha. Errors: one standard error. D0_ratio = "
                           "D0*(alpha)/D0*(1) at the same phi and M.",
            "points": out, "scenes": scenes}
    tmp = data / f"{STEM}.json.tmp"
    tmp.write_text(json.dumps(meta, indent=1, sort_keys=True))
    tmp.replace(data / f"{STEM}.json")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", default=str(ROOT / "granseg-runs" / STEM))
    ap.add_argument("--data", default=str(ROOT / "granseg" / "data"))
    ap.add_argument("--resume", action="store_true")
    ap.add_argument("--collect", action="store_true",
                    help="only rebuild the data files from the finished points under --runs")
    args = ap.parse_args(argv)
    rows, scenes = [], {}
    seed = 200
    for phi in PHIS:
        for M in MASSES:
            for alpha in ALPHAS:
                seed += 1
                sc = scene_for(phi, M, alpha, seed)
                t0 = time.time()
                r = run_or_reuse(sc, Path(args.runs), args.resume, args.collect)
                if r is None:
                    continue
                rows.append({"d": D, "omega": OMEGA, "phi": phi, "M": M, "alpha": alpha,
                             "alpha0": alpha, **measured_row(r, seed), **theory(phi, M, alpha)})
                scenes[sc["name"]] = sc
                write(rows, scenes, Path(args.data))
                report(f"phi={phi:g} M={M:g} alpha={alpha:g}", r, t0)
    return 0


if __name__ == "__main__":
    sys.exit(main())
