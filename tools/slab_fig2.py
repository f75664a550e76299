"""Lambda measured by the slab DSMC at the points of fig2 (dilute, g* = 0), and D*, D^T*.

    python -m tools.slab_fig2 [--budget fast|long] [--runs DIR] [--data DIR] [--resume]
                              [--alphas 0.7,0.7 [0.5,0.9]] [--omegas 0.7,1.3,...] [--gravity]
                              [--length 50] [--time-factor 1] [--batches 32]

d = 3, phi = 0, M = omega^3 (equal material density), sigma0/sigma = omega in
{0.7, 1.3, 1.6, 2, 3, 4}. Each point is a slab between diffuse walls (T_bottom = 0.8,
T_top = 0.25, L = 50 mean free paths, 250 cells) with the local white-noise thermostat
balancing the measured cooling; Lambda from the fit of ln(n0/n) against ln T in the bulk
(granseg.dsmc.slab_run). --gravity runs, at omega = 1.6 (--gravity-omegas), two gravity
strengths, from which tools/slab_diffusion gets D* and D^T* with D0* of the homogeneous
DSMC. Results (long budget) go to granseg/data/slab_fig2.{csv,json} after
every point (scenes and seeds included), resumable; the fast budget writes under --runs only.
Rows of earlier invocations are kept (a point re-run in a longer slab, --length, or for longer,
--time-factor, is a new row beside the old one; the figure shows the longest run of a point).
--batches N --resume extends a finished run (same seed, same run directory) to N production
batches of the same length: bit-identical to a run made that long from the start, again a new
row beside the shorter one.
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
sys.path.insert(0, str(ROOT))

from granseg.dsmc import simulate  # noqa: E402
from granseg.figures.slab_lambda import BUDGETS, OMEGAS, scene_for, seed_for  # noqa: E402

ALPHAS = ((0.7, 0.7), (0.5, 0.9))
GRAVITY = (0.0, 0.01, 0.02)  # field.g: g* ~ -0.25, -0.5 at these walls
GRAVITY_OMEGAS = (1.6,)  # --gravity-omegas 1.6,3 for the heavy point too


COLUMNS = ("alpha", "alpha0", "omega", "M", "g", "gstar", "gstar_err", "Lambda", "Lambda_err",
           "status", "Lambda_first", "Lambda_first_err", "Lambda_last", "Lambda_last_err",
           "curvature", "curvature_err", "Lambda_sonine1", "Lambda_sonine2", "gamma", "gamma_err", "gamma_theory",
           "dlnT", "lambda_grad_max", "bulk_lo", "bulk_hi", "length", "duration", "seed",
           "wall_time", "Lambda_blocks", "error_flag")


def row_of(sc: dict, r) -> dict:
    sy = sc["system"]
    return {"alpha": sy["alpha"], "alpha0": sy["alpha0"], "omega": sy["omega"], "M": sy["M"],
            "g": sc["field"]["g"], "gstar": r.gstar, "gstar_err": r.gstar_err,
            "Lambda": r.Lambda, "Lambda_err": r.Lambda_err, "status": r.Lambda_status,
            "Lambda_first": r.Lambda_first, "Lambda_first_err": r.Lambda_first_err,
            "Lambda_last": r.Lambda_last, "Lambda_last_err": r.Lambda_last_err,
            "curvature": r.curvature, "curvature_err": r.curvature_err,
            "Lambda_sonine1": r.Lambda_theory.get("1"), "Lambda_sonine2": r.Lambda_theory.get("2"),
            "gamma": r.gamma, "gamma_err": r.gamma_err, "gamma_theory": r.gamma_theory,
            "dlnT": r.dlnT, "lambda_grad_max": r.lambda_grad_max, "bulk_lo": r.bulk[0],
            "bulk_hi": r.bulk[1], "length": sc["geometry"]["length"],
            "duration": sc["budget"]["duration"], "seed": sc["budget"]["seed"],
            "wall_time": r.wall_time, "Lambda_blocks": r.Lambda_blocks,
            "error_flag": r.Lambda_error_flag}


def write(rows: list[dict], scenes: list[dict], data: Path, stem: str) -> None:
    data.mkdir(parents=True, exist_ok=True)
    with open(data / f"{stem}.csv.tmp", "w", newline="") as fh:
        w = csv.DictWriter(fh, COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r[k]) for k in COLUMNS})
    (data / f"{stem}.csv.tmp").replace(data / f"{stem}.csv")
    (data / f"{stem}.json.tmp").write_text(json.dumps({"points": rows, "scenes": scenes},
                                                      indent=1, sort_keys=True))
    (data / f"{stem}.json.tmp").replace(data / f"{stem}.json")


def _key(sc: dict) -> str:
    """A point's identity: its scene up to the seed (a stored point is not re-run)."""
    return json.dumps({**sc, "budget": {k: v for k, v in sc["budget"].items() if k != "seed"}},
                      sort_keys=True)


def _stored(data: Path, stem: str) -> dict[str, tuple[dict, dict]]:
    """The stored (scene, row) pairs by _key (empty without a file)."""
    if not (data / f"{stem}.json").exists():
        return {}
    prev = json.loads((data / f"{stem}.json").read_text())
    out = {}
    for sc, r in zip(prev["scenes"], prev["points"]):
        r.setdefault("length", sc["geometry"]["length"])
        r.setdefault("duration", sc["budget"]["duration"])
        out[_key(sc)] = (sc, r)
    return out


def _ordered(pairs) -> tuple[list[dict], list[dict]]:
    """(rows, scenes) sorted by (alpha, alpha0, g, omega, length, duration)."""
    pairs = sorted(pairs, key=lambda sr: tuple(sr[1].get(k) or 0.0 for k in (
        "alpha", "alpha0", "g", "omega")) + (sr[0]["geometry"]["length"],
                                              sr[0]["budget"]["duration"]))
    return [r for _, r in pairs], [s for s, _ in pairs]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--budget", choices=sorted(BUDGETS), default="long")
    ap.add_argument("--runs", default="granseg-runs/slab_fig2")
    ap.add_argument("--data", default=str(ROOT / "granseg" / "data"))
    ap.add_argument("--resume", action="store_true")
    ap.add_argument("--alphas", nargs="+", default=["0.7,0.7"])
    ap.add_argument("--omegas", default=",".join(f"{w:g}" for w in OMEGAS))
    ap.add_argument("--gravity", action="store_true",
                    help="only the gravity series (g = 0.01, 0.02) at --gravity-omegas")
    ap.add_argument("--gravity-omegas", default=",".join(f"{w:g}" for w in GRAVITY_OMEGAS))
    ap.add_argument("--gravity-g", default=",".join(f"{g:g}" for g in GRAVITY[1:]),
                    help="the field strengths of the gravity series")
    ap.add_argument("--length", type=float, default=50.0,
                    help="slab length in mean free paths (heavy intruders: longer)")
    ap.add_argument("--time-factor", type=float, default=1.0,
                    help="multiplies the equilibration and the production time")
    ap.add_argument("--batches", type=int, default=None,
                    help="production batches (default 32 long, 16 fast) at a fixed batch "
                         "length: with --resume a finished run of the point is extended")
    args = ap.parse_args(argv)
    omegas = [float(x) for x in args.omegas.split(",")]
    pts = []
    for k, pair in enumerate(args.alphas):
        a, a0 = (float(x) for x in pair.split(","))
        gs = [float(x) for x in args.gravity_g.split(",")] if args.gravity else (0.0,)
        for g in gs:
            for w in ([float(x) for x in args.gravity_omegas.split(",")] if args.gravity
                      else omegas):
                pts.append((w, a, a0, g))
    stem = "slab_fig2_gravity" if args.gravity else "slab_fig2"
    data = Path(args.data)
    old = _stored(data, stem) if args.budget == "long" else {}
    mine = set()
    for w, a, a0, g in pts:
        # distinct streams per point, field and slab size
        i = OMEGAS.index(w) if w in OMEGAS else len(OMEGAS) + int(round(10 * w))
        seed = (seed_for(a, a0, i) + int(round(1000 * g))
                + (0 if (args.length, args.time_factor) == (50.0, 1.0)
                   else 50 + int(args.length) + 10_000 * int(round(args.time_factor))))
        sc = scene_for(w, a, a0, g, args.budget, seed, args.length, args.time_factor,
                       args.batches)
        key = _key(sc)
        mine.add(key)
        if key in old:
            continue
        t0 = time.time()
        r = simulate(sc, out=args.runs, resume=args.resume, progress=True)
        row = row_of(sc, r)
        old[key] = (sc, row)
        print(f"omega={w:g} alpha={a:g},{a0:g} g={g:g}: Lambda = {r.Lambda:.4f} ± "
              f"{r.Lambda_err:.4f} ({r.Lambda_status}); theory 1: {row['Lambda_sonine1']}, "
              f"2: {row['Lambda_sonine2']}; gamma = {r.gamma:.4f} ± {r.gamma_err:.4f} "
              f"(theory {r.gamma_theory:.4f}); g* = {r.gstar:.3f}; {time.time() - t0:.0f} s",
              flush=True)
        if args.budget == "long":  # merge with rows another invocation stored meanwhile
            old = {**_stored(data, stem), **old}
            write(*_ordered(old.values()), data, stem)
    if args.budget != "long":
        write(*_ordered(v for k, v in old.items() if k in mine), Path(args.runs), stem)
    return 0


if __name__ == "__main__":
    sys.exit(main())
