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
(a point already in slab_diffusion.json reuses its D0*).

--local: under gravity g* = m g/(dT/dz) varies along the slab, so one Lambda per run pairs a
curved profile with a mean g*. Instead, the bulk of every gravity run is cut into --bins
slices; in each, the local Lambda (slope of ln(n0/n) against ln T) and the local g* (g over
the slope of T(z)) are measured, with their covariance from a delete-one-block jackknife
over the run's production batches (read from the run's checkpoint under --slab-runs), and
(4) is fitted as Lambda(z) = Lambda_0 + s g*(z) over all slices and the g = 0 point (whose
Lambda is uniform). chi^2/dof tests that Lambda(z) is linear in the local g*.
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
from granseg.dsmc.slab.profiles import cell_profiles  # noqa: E402
from granseg.dsmc.slab.setup import setup as slab_setup  # noqa: E402
from granseg.dsmc.scene import load_scene  # noqa: E402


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


def local_slices(point: dict, scene: dict, slab_runs: Path, bins: int,
                 blocks: int = 16) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(g*_b, Lambda_b, cov(Lambda), var(g*)) of the bulk slices of one gravity run, from its
    checkpoint's production batches (merged into `blocks` blocks for the jackknife)."""
    sc = load_scene(scene)
    su = slab_setup(sc)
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
        d = json.loads((data / f"{stem}.json").read_text())
        out += list(zip(d["points"], d["scenes"]))
    return out


def _size(pair) -> tuple[float, float]:
    return pair[1]["geometry"]["length"], pair[1]["budget"]["duration"]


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
    args = ap.parse_args(argv)
    data = Path(args.data)
    method = "local" if args.local else "mean"
    groups: dict[tuple, list] = {}
    for p, sc in _points(data):
        if p["Lambda"] is None:
            continue
        if p["g"] == 0 and p["status"] != "measured":
            continue  # the zero-field point must be clean in either method
        if p["g"] > 0 and not args.local and p["status"] != "measured" \
                and not args.include_flagged:
            continue
        groups.setdefault((p["omega"], p["alpha"], p["alpha0"]), []).append((p, sc))
    prev = (json.loads((data / "slab_diffusion.json").read_text())
            if (data / "slab_diffusion.json").exists() else {"rows": [], "homogeneous_scenes": []})
    prev_rows = {(r["omega"], r["alpha"], r["alpha0"], r.get("method", "mean")): r
                 for r in prev["rows"]}
    prev_d0 = {(r["omega"], r["alpha"], r["alpha0"]): (r, sc)
               for r, sc in zip(prev["rows"], prev["homogeneous_scenes"])}
    rows, scenes = dict(prev_rows), {k: v[1] for k, v in prev_d0.items()}
    for (w, a, a0), ps in sorted(groups.items()):
        zero = [q for q in ps if q[0]["g"] == 0]
        grav = [q for q in ps if q[0]["g"] > 0]
        if not zero or len({q[0]["g"] for q in grav}) < 1 or len(ps) < 2:
            continue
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
                continue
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
        if (w, a, a0) in prev_d0:
            r0 = prev_d0[(w, a, a0)][0]
            D0, D0e, gam_h = r0["D0_star"], r0["D0_star_err"], r0["gamma_homogeneous"]
        else:
            scenes[(w, a, a0)] = d0_scene(w, a, a0, 9100 + int(round(100 * w)))
            h = simulate(scenes[(w, a, a0)], out=args.runs, resume=True, progress=True)
            D0, D0e, gam_h = h.D0_star, h.D0_star_err, h.gamma
        # D* = -D0 (1 + s), D^T* = D0 (Lambda_0 - s), errors from cov(lam0, s) and D0
        D = -D0 * (1 + s)
        DT = D0 * (lam0 - s)
        D_err = math.sqrt((D0 * cov[1, 1] ** 0.5) ** 2 + ((1 + s) * D0e) ** 2)
        DT_err = math.sqrt(D0 ** 2 * (cov[0, 0] + cov[1, 1] - 2 * cov[0, 1])
                           + ((lam0 - s) * D0e) ** 2)
        row = {"omega": w, "M": w ** 3, "alpha": a, "alpha0": a0, "method": method,
               "points": npts, "chi2": chi2, "dof": dof,
               "Lambda0": float(lam0), "Lambda0_err": float(cov[0, 0] ** 0.5),
               "slope": float(s), "slope_err": float(cov[1, 1] ** 0.5),
               "D0_star": D0, "D0_star_err": D0e, "D_star": float(D), "D_star_err": D_err,
               "DT_star": float(DT), "DT_star_err": DT_err, "gamma_homogeneous": gam_h,
               "statuses": "; ".join(f"g={q[0]['g']:g}: {q[0]['status']}"
                                     for q in [(zero, None)] + grav)}
        for order in (1, 2, 6):
            c = granseg.coefficients(d=3, M=w ** 3, omega=w, phi=0.0, alpha=a, alpha0=a0,
                                     order=order)
            row[f"D0_star_sonine{order}"] = float(c.D0_star)
            row[f"D_star_sonine{order}"] = float(c.D_star)
            row[f"DT_star_sonine{order}"] = float(c.DT_star)
        rows[(w, a, a0, method)] = row
        print(json.dumps(row), flush=True)
    out = [rows[k] for k in sorted(rows)]
    cols = sorted({c for r in out for c in r}, key=lambda c: (c not in out[0], c)) if out else []
    cols = list(out[0]) + [c for c in cols if c not in out[0]] if out else []
    with open(data / "slab_diffusion.csv", "w", newline="") as fh:
        wr = csv.DictWriter(fh, cols)
        wr.writeheader()
        wr.writerows(out)
    keys = [(r["omega"], r["alpha"], r["alpha0"]) for r in out]
    (data / "slab_diffusion.json").write_text(json.dumps(
        {"rows": out, "homogeneous_scenes": [scenes[k] for k in keys]}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
