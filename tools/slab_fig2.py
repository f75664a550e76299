"""Lambda measured by the slab DSMC at the points of fig2 (dilute, g* = 0), and D*, D^T*.

    python -m tools.slab_fig2 [--budget fast|long] [--runs DIR] [--data DIR] [--resume]
                              [--alphas 0.7,0.7 [0.5,0.9]] [--omegas 0.7,1.3,...] [--gravity]
                              [--length 50] [--time-factor 1] [--batches 32] [--workers K]

Scenes and rows: granseg.campaigns.slab_fig2 (Lambda from the fit of ln(n0/n) against ln T
in the bulk). --gravity runs, at omega = 1.6 (--gravity-omegas), two gravity strengths, from
which tools/slab_diffusion gets D* and D^T* with D0* of the homogeneous DSMC. Results (long
budget) go to granseg/data/slab_fig2.{csv,json} (slab_fig2_gravity with --gravity) after
every point, resumable; the fast budget writes under --runs only. Stored rows are kept and a
stored scene is not re-run (a point re-run in a longer slab, --length, or for longer,
--time-factor, is a new row beside the old one; the figure shows the longest run of a
point). --batches N --resume extends a finished run (same seed, same run directory) to N
production batches of the same length: bit-identical to a run made that long from the
start, again a new row beside the shorter one.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from granseg.campaigns.slab_fig2 import BUDGETS, GRAVITY, GRAVITY_OMEGAS, OMEGAS, campaign

ROOT = Path(__file__).resolve().parents[1]


def floats(text: str) -> list[float]:
    return [float(x) for x in text.split(",")]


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
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args(argv)
    gs = floats(args.gravity_g) if args.gravity else [0.0]
    omegas = floats(args.gravity_omegas if args.gravity else args.omegas)
    points = [(w, *floats(pair), g) for pair in args.alphas for g in gs for w in omegas]
    c = campaign(points, args.budget, args.gravity, args.length, args.time_factor,
                 args.batches)
    c.run(args.data if args.budget == "long" else args.runs, args.runs, resume=args.resume,
          workers=args.workers, progress=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
