"""D* and D^T* measured: Lambda(g*) from the slab DSMC at three gravity strengths, D0* from
the homogeneous DSMC, against the first and second Sonine approximations.

    python -m tools.slab_diffusion [--data DIR] [--runs DIR] [--local --slab-runs DIR]

At phi = 0 (beta = p* = 1), (4) reads Lambda = [D^T* - (1 + g*)(D0* + D*)]/D0*: linear in g*
with slope s = -(D0* + D*)/D0* and intercept Lambda_0 = (D^T* - D0* - D*)/D0*, so
D* = -D0* (1 + s) and D^T* = D0* (Lambda_0 - s). The slab points are those of
tools/slab_fig2 (g = 0, granseg/data/slab_fig2.json) and of its --gravity series
(granseg/data/slab_fig2_gravity.json); s and Lambda_0 come from a weighted least-squares
line through (g*, Lambda) with the errors of both propagated (errors of g* are ~1 %, neglected).
D0* is measured here by the homogeneous DSMC (mean-square displacement) at the same point
(scenes: granseg.campaigns.slab_diffusion; a D0* run stored in slab_diffusion.json is reused).

--local: under gravity g* = m g/(dT/dz) varies along the slab, so one Lambda per run pairs a
curved profile with a mean g*. Instead, the bulk of every gravity run is cut into --bins
slices; in each, the local Lambda (slope of ln(n0/n) against ln T) and the local g* (g over
the slope of T(z)) are measured, with their covariance from a delete-one-block jackknife
over the run's production batches (read from the run's checkpoint under --slab-runs), and
(4) is fitted as Lambda(z) = Lambda_0 + s g*(z) over all slices and the g = 0 point (whose
Lambda is uniform). chi^2/dof tests that Lambda(z) is linear in the local g*.
Writes granseg/data/slab_diffusion.{csv,json}: the D0* runs' rows and the fits (derived rows,
one per point and method: the CSV).
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

import granseg
from granseg.parameters import COMPARE_ORDERS
from granseg.campaigns.slab_diffusion import DESCRIPTION, d0_row, d0_scene
from granseg.dsmc.slab.profiles import cell_profiles
from granseg.dsmc.slab.setup import setup
from granseg.dsmc.campaign import Campaign, load_points
from granseg.dsmc.scene import load_scene

ROOT = Path(__file__).resolve().parents[1]
ORDERS = COMPARE_ORDERS
COLUMNS = ("omega", "M", "alpha", "alpha0", "method", "points", "chi2", "dof", "Lambda0",
           "Lambda0_err", "slope", "slope_err", "D0_star", "D0_star_err", "D_star", "D_star_err",
           "DT_star", "DT_star_err", "gamma_homogeneous", "statuses",
           *(f"{q}_sonine{o}" for o in ORDERS for q in ("D0_star", "D_star", "DT_star")))


def local_slices(point: dict, scene: dict, slab_runs: Path, bins: int,
                 blocks: int = 16) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(g*_b, Lambda_b, cov(Lambda), var(g*)) of the bulk slices of one gravity run, from its
    checkpoint's production batches (merged into `blocks` blocks for the jackknife)."""
    sc = load_scene(scene)
    su = setup(sc)
    with np.load(slab_runs / sc.label() / "checkpoint.npz") as z:
        P, Tl, An = z["acc_prof"], z["acc_tally"], z["acc_n"]
    k = P.shape[0] // blocks * blocks
    P, Tl, An = (x[:k].reshape(blocks, k // blocks, *x.shape[1:]).sum(1) for x in (P, Tl, An))
    zc = (np.arange(su.ncell) + 0.5) * su.dz
    zl = zc / su.lam_ref
    bulk = np.flatnonzero((zl >= point["bulk_lo"] - 1e-9) & (zl <= point["bulk_hi"] + 1e-9))
    parts = np.array_split(bulk, bins)
    g = scene["field"]["g"]

    def est(pr) -> np.ndarray:
        out = []
        for c in parts:
            x, y = np.log(pr["T"][c]), np.log(pr["n0"][c] / pr["n"][c])
            out.append(-np.polyfit(x, y, 1)[0])
            out.append(g / np.polyfit(zc[c], pr["T"][c], 1)[0])
        return np.array(out)

    tot = (P.sum(0), Tl.sum(0), An.sum(0))
    full = est(cell_profiles(su, *tot[:2], tot[2][0], tot[2][1]))
    reps = np.array([est(cell_profiles(su, tot[0] - P[i], tot[1] - Tl[i],
                                                tot[2][0] - An[i, 0], tot[2][1] - An[i, 1]))
                     for i in range(blocks)])
    dev = reps - reps.mean(0)
    cov = (blocks - 1) / blocks * dev.T @ dev
    lam, gs = full[0::2], full[1::2]
    return gs, lam, cov[0::2, 0::2], np.diag(cov)[1::2]


def local_fit(zero: dict, slices: list) -> tuple[float, float, np.ndarray, float, int]:
    """Generalised least squares of Lambda = Lambda_0 + s g* over the g = 0 point and the
    slices (block-diagonal covariance; the g* errors enter as s^2 var(g*), iterated)."""
    x = np.concatenate([[0.0]] + [sl[0] for sl in slices])
    y = np.concatenate([[zero["Lambda"]]] + [sl[1] for sl in slices])
    s = 0.0
    for _ in range(5):
        n = x.size
        C = np.zeros((n, n))
        C[0, 0] = zero["Lambda_err"] ** 2
        i = 1
        for gs, lam, cl, vg in slices:
            m = lam.size
            C[i:i + m, i:i + m] = cl + np.diag(s ** 2 * vg)
            i += m
        W = np.linalg.inv(C)
        A = np.vstack([np.ones(n), x]).T
        cov = np.linalg.inv(A.T @ W @ A)
        coef = cov @ A.T @ W @ y
        s = coef[1]
    r = y - A @ coef
    return float(coef[0]), float(coef[1]), cov, float(r @ W @ r), n - 2


def _points(data: Path) -> list[tuple[dict, dict]]:
    """(row, scene) of the stored g = 0 and gravity slab runs."""
    out = []
    for stem in ("slab_fig2", "slab_fig2_gravity"):
        d = load_points(stem, data)
        out += [(p, d["scenes"][p["digest"]]) for p in d["points"] if "digest" in p]
    return out


def _size(pair) -> tuple[float, float]:
    return pair[1]["geometry"]["length"], pair[1]["budget"]["duration"]


def fit_row(key: tuple, ps: list, d0: dict, args) -> dict | None:
    """The derived row of one point (omega, alpha, alpha0): the line through (g*, Lambda) of
    its slab runs (or the local fit), D0* of its homogeneous run d0, D* and D^T* by (4)."""
    w, a, a0 = key
    zero = [q for q in ps if q[0]["g"] == 0]
    grav = [q for q in ps if q[0]["g"] > 0]
    if not zero or not grav or len(ps) < 2:
        return None
    zero = max(zero, key=_size)[0]
    if args.local:
        slices = []
        for p, sc in grav:
            try:
                slices.append(local_slices(p, sc, Path(args.slab_runs), args.bins))
            except FileNotFoundError:
                print(f"omega={w:g} g={p['g']:g}: no checkpoint under {args.slab_runs}; "
                      "skipped", flush=True)
        if not slices:
            return None
        lam0, s, cov, chi2, dof = local_fit(zero, slices)
        npts = 1 + sum(sl[0].size for sl in slices)
    else:
        sel = [zero] + [q[0] for q in grav]
        x = np.array([p["gstar"] for p in sel])
        y = np.array([p["Lambda"] for p in sel])
        e = np.array([p["Lambda_err"] for p in sel])
        A = np.vstack([np.ones_like(x), x]).T / e[:, None]
        cov = np.linalg.inv(A.T @ A)
        lam0, s = cov @ (A.T @ (y / e))
        chi2, dof = float(np.sum(((y - lam0 - s * x) / e) ** 2)), len(sel) - 2
        npts = len(sel)
    D0, D0e, gam_h = d0["D0_star"], d0["D0_star_err"], d0["gamma"]
    # D* = -D0 (1 + s), D^T* = D0 (Lambda_0 - s), errors from cov(lam0, s) and D0
    D = -D0 * (1 + s)
    DT = D0 * (lam0 - s)
    D_err = math.sqrt((D0 * cov[1, 1] ** 0.5) ** 2 + ((1 + s) * D0e) ** 2)
    DT_err = math.sqrt(D0 ** 2 * (cov[0, 0] + cov[1, 1] - 2 * cov[0, 1])
                       + ((lam0 - s) * D0e) ** 2)
    row = {"omega": w, "M": w ** 3, "alpha": a, "alpha0": a0,
           "method": "local" if args.local else "mean",
           "points": npts, "chi2": chi2, "dof": dof,
           "Lambda0": float(lam0), "Lambda0_err": float(cov[0, 0] ** 0.5),
           "slope": float(s), "slope_err": float(cov[1, 1] ** 0.5),
           "D0_star": D0, "D0_star_err": D0e, "D_star": float(D), "D_star_err": D_err,
           "DT_star": float(DT), "DT_star_err": DT_err, "gamma_homogeneous": gam_h,
           "statuses": "; ".join(f"g={q[0]['g']:g}: {q[0]['status']}"
                                 for q in [(zero, None)] + grav)}
    for order in ORDERS:
        c = granseg.coefficients(d=3, M=w ** 3, omega=w, phi=0.0, alpha=a, alpha0=a0,
                                 order=order)
        row[f"D0_star_sonine{order}"] = float(c.D0_star)
        row[f"D_star_sonine{order}"] = float(c.D_star)
        row[f"DT_star_sonine{order}"] = float(c.DT_star)
    print(row, flush=True)
    return {**row, "derived_from": [d0["digest"]]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", default=str(ROOT / "granseg" / "data"))
    ap.add_argument("--runs", default="granseg-runs/slab_diffusion")
    ap.add_argument("--include-flagged", action="store_true",
                    help="also use points the slab reports as not relaxed or curved (under "
                         "gravity g* varies along the slab, so ln(n0/n) vs ln T curves)")
    ap.add_argument("--local", action="store_true",
                    help="fit the local Lambda(z) against the local g*(z) (see above)")
    ap.add_argument("--slab-runs", default="granseg-runs/slab_fig2",
                    help="where tools.slab_fig2 kept the gravity runs' checkpoints")
    ap.add_argument("--bins", type=int, default=4, help="bulk slices per gravity run")
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args(argv)
    groups: dict[tuple, list] = {}
    for p, sc in _points(Path(args.data)):
        if p["Lambda"] is None:
            continue
        if p["g"] == 0 and p["status"] != "measured":
            continue  # the zero-field point must be clean in either method
        if p["g"] > 0 and not args.local and p["status"] != "measured" \
                and not args.include_flagged:
            continue
        groups.setdefault((p["omega"], p["alpha"], p["alpha0"]), []).append((p, sc))
    usable = {k: ps for k, ps in groups.items()
              if any(q[0]["g"] == 0 for q in ps) and any(q[0]["g"] > 0 for q in ps)}

    def derive(runs: list[dict]) -> list[dict]:
        d0 = {(r["omega"], r["alpha"], r["alpha0"]): r for r in runs}
        rows = [fit_row(k, ps, d0[k], args) for k, ps in sorted(usable.items()) if k in d0]
        return [r for r in rows if r is not None]

    Campaign("slab_diffusion", DESCRIPTION, [d0_scene(*k) for k in sorted(usable)], d0_row,
             columns=COLUMNS, derive=derive, csv="derived",
             derived_key=lambda r: (r["omega"], r["alpha"], r["alpha0"], r["method"])).run(
        args.data, args.runs, resume=True, workers=args.workers, progress=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
