"""DSMC data for the paper's comparison figures: gamma(alpha) and D0*(alpha)/D0*(1).

    python -m tools.dsmc_paper_points [--budget long|paper] [--runs DIR] [--data DIR]
                                      [--resume] [--extra] [--threads N]

--budget paper: the paper's statistics, 2e6 particles and 2e6 intruders per point (the
stored data: ``python -m tools.dsmc_paper_points --budget paper --resume``); long (the
default): 5e4 of each, the statistics the shipped data were first made with.

(d, omega, phi) = (3, 2, 0.2), alpha = alpha0 in {1, 0.9, 0.7, 0.5}, M in {1/8, 2}
(figs fign2, mu2); --extra adds M in {1/5, 1/2} (fig mu15). One process, points in
sequence; every point checkpoints under --runs (resumable with --resume, bit-identical;
finished points are reused),
and granseg/data/dsmc_paper_points.{csv,json} are rewritten after every finished point,
so partial data exist while the run goes. Error bars are one standard error; the target is
<= 1.5 % on gamma and on D0*(alpha)/D0*(1).
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from pathlib import Path

from granseg.dsmc import load_scene, simulate

ROOT = Path(__file__).resolve().parents[1]

ALPHAS = (1.0, 0.9, 0.7, 0.5)
MAIN_M = (0.125, 2.0)
EXTRA_M = (0.2, 0.5)


#: Particles (and intruders) per point for each --budget.
PARTICLES = {"long": 50000, "paper": 2_000_000}


def scene_for(M: float, alpha: float, seed: int, particles: int = PARTICLES["long"]) -> dict:
    """The paper's system; MSD windows scaled to the intruder's velocity relaxation time
    1/(nu nu_D*) (about 0.14/nu for M = 2, 0.02/nu for M = 1/8)."""
    heavy = M >= 1.0
    return {
        "name": f"paper_M{M:g}_alpha{alpha:g}",
        "description": "d=3, omega=2, phi=0.2, alpha0=alpha (figs fign2, mu2, mu15)",
        "system": {"d": 3, "M": M, "omega": 2.0, "phi": 0.2, "alpha": alpha},
        "effects": {"thermostat": True, "dense": True},
        "observables": {"gamma": True, "D0": True, "cooling_rate": True, "a2": True,
                        "msd_segment": 4.0 if heavy else 1.5,
                        "msd_fit_from": 1.5 if heavy else 0.5, "subensembles": 10},
        "budget": {"particles": particles, "intruders": particles, "dt": 2.5e-4,
                   "sample_every": 0.25, "equilibration": 5.0,
                   "duration": 80.0 if heavy else 45.0, "seed": seed, "batches": 10,
                   "checkpoint_every": 60.0},
    }


def theory(M: float, alpha: float) -> dict:
    """First (and, when available, second) Sonine D0* and gamma from granseg.coefficients."""
    out = {}
    try:
        import granseg
        for order in (1, 2):
            try:
                c = granseg.coefficients(d=3, M=M, omega=2.0, phi=0.2, alpha=alpha, order=order)
            except ValueError:
                continue
            out[f"D0_star_sonine{order}"] = float(c.D0_star)
            out["gamma_theory"] = float(c.gamma)
    except (ImportError, AttributeError):
        pass
    return out


def write(rows: list[dict], scenes: dict, data: Path) -> None:
    by_m = {}
    for r in rows:
        by_m.setdefault(r["M"], {})[r["alpha"]] = r
    cols = ["M", "alpha", "alpha0", "gamma", "gamma_err", "gamma_theory", "D0_star",
            "D0_star_err", "D0_ratio", "D0_ratio_err", "D0_star_sonine1", "D0_ratio_sonine1",
            "D0_star_sonine2", "D0_ratio_sonine2", "T", "a2", "a2_intruder", "zeta_star",
            "seed"]
    out = []
    for M, pts in sorted(by_m.items()):
        ref = pts.get(1.0)
        for a, r in sorted(pts.items(), reverse=True):
            row = dict(r)
            if ref is not None:
                q = r["D0_star"] / ref["D0_star"]
                row["D0_ratio"] = q
                row["D0_ratio_err"] = q * math.hypot(r["D0_star_err"] / r["D0_star"],
                                                     ref["D0_star_err"] / ref["D0_star"]) \
                    if a != 1.0 else 0.0
                for o in (1, 2):
                    k = f"D0_star_sonine{o}"
                    if k in r and k in ref:
                        row[f"D0_ratio_sonine{o}"] = r[k] / ref[k]
            out.append(row)
    data.mkdir(parents=True, exist_ok=True)
    with open(data / "dsmc_paper_points.csv.tmp", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for row in out:
            w.writerow({k: (f"{row[k]:.6g}" if isinstance(row.get(k), float) else row.get(k, ""))
                        for k in cols})
    (data / "dsmc_paper_points.csv.tmp").replace(data / "dsmc_paper_points.csv")
    meta = {"description": "DSMC (granseg.dsmc) of the homogeneous Enskog-Lorentz equation, "
                           "heated by a white-noise thermostat; d=3, omega=2, phi=0.2, "
                           "alpha0=alpha. Errors: one standard error. D0_ratio = "
                           "D0*(alpha)/D0*(1) at the same M.",
            "points": out, "scenes": scenes}
    tmp = data / "dsmc_paper_points.json.tmp"
    tmp.write_text(json.dumps(meta, indent=1, sort_keys=True))
    tmp.replace(data / "dsmc_paper_points.json")


def run_or_reuse(scene: dict, runs: Path, resume: bool, collect: bool, threads: int | None = None):
    """The result of one point: reused if finished under ``runs`` with the same scene (with
    --resume or --collect), None if --collect and not finished, else simulated (resuming
    from its checkpoint with --resume)."""
    done = runs / scene["name"] / "result.json"
    finished = done.exists() and json.loads(done.read_text())["scene"] == load_scene(scene).to_dict()
    if collect or (resume and finished):
        return argparse.Namespace(**json.loads(done.read_text())) if finished else None
    return simulate(load_scene(scene), out=str(runs), resume=resume, progress=True, threads=threads)


def measured_row(r, seed: int) -> dict:
    """The measured columns of one homogeneous DSMC result, as stored in the data files
    (shared with tools/dsmc_disk_points.py)."""
    return {"gamma": r.gamma, "gamma_err": r.gamma_err, "D0_star": r.D0_star,
            "D0_star_err": r.D0_star_err, "T": r.T, "a2": r.a2,
            "a2_intruder": r.a2_intruder, "zeta_star": r.zeta_star, "seed": seed}


def report(label: str, r, t0: float) -> None:
    """One progress line per finished point."""
    print(f"{label}: gamma={r.gamma:.5f}±{r.gamma_err:.2g} "
          f"D0*={r.D0_star:.5f}±{r.D0_star_err:.2g} ({time.time() - t0:.0f} s)", flush=True)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--budget", choices=sorted(PARTICLES), default="long",
                    help="particles per point: long = 5e4, paper = 2e6 (the paper's)")
    ap.add_argument("--threads", type=int, default=None,
                    help="threads per point (default NUMBA_NUM_THREADS)")
    ap.add_argument("--runs", default=None,
                    help="checkpoints (default granseg-runs/dsmc_paper_points[_paper])")
    ap.add_argument("--data", default=str(ROOT / "granseg" / "data"))
    ap.add_argument("--resume", action="store_true")
    ap.add_argument("--extra", action="store_true", help="also M = 1/5 and 1/2 (fig mu15)")
    ap.add_argument("--collect", action="store_true",
                    help="only rebuild the data files from the finished points under --runs")
    args = ap.parse_args(argv)
    if args.runs is None:
        suffix = "" if args.budget == "long" else f"_{args.budget}"
        args.runs = str(ROOT / "granseg-runs" / f"dsmc_paper_points{suffix}")
    masses = MAIN_M + (EXTRA_M if args.extra else ())
    rows, scenes = [], {}
    seed = 100
    for M in masses:
        for alpha in ALPHAS:
            seed += 1
            sc = scene_for(M, alpha, seed, PARTICLES[args.budget])
            t0 = time.time()
            r = run_or_reuse(sc, Path(args.runs), args.resume, args.collect, args.threads)
            if r is None:
                continue
            rows.append({"M": M, "alpha": alpha, "alpha0": alpha, **measured_row(r, seed),
                         **theory(M, alpha)})
            scenes[sc["name"]] = sc
            write(rows, scenes, Path(args.data))
            report(f"M={M:g} alpha={alpha:g}", r, t0)
    return 0


if __name__ == "__main__":
    sys.exit(main())
