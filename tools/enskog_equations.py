"""The Enskog slab under both kinetic equations (docs/DSMC.md, "Enskog slab";
docs/findings/F26.md): the long runs that tell the revised from the standard equation.

    python -m tools.enskog_equations [--which equilibrium|elastic_tracer] [--runs DIR]
                                     [--data DIR] [--resume] [--workers K]

* equilibrium (granseg.campaigns.enskog_equilibrium): an elastic periodic box with
  F0 sin(2 pi z/L) on the gas only, tracers at omega = 2, phi = 0.1 and 0.2 under both
  equations, and a time-step series: d ln n0/d ln n against each equation's equilibrium;
* elastic_tracer (granseg.campaigns.enskog_elastic_tracer): Lambda of the elastic tracer
  (phi = 0.1, sigma0/sigma = 2, m0/m = 1, no thermostat, walls 0.65/0.4) under both
  equations against the classical Enskog Lambda[6] of each at the bulk phi.

Every run adds a row to granseg/data/<campaign>.{csv,json} when it ends (scenes, seeds,
per-batch traces); a stored scene is not re-run, and with --resume a shorter finished run
under --runs is extended from its checkpoint (same batch length).
"""
from __future__ import annotations

import argparse
import importlib
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
WHICH = ("equilibrium", "elastic_tracer")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--which", choices=WHICH, default=WHICH[0])
    ap.add_argument("--runs", default=None, help="default granseg-runs/enskog_<which>")
    ap.add_argument("--data", default=str(ROOT / "granseg" / "data"))
    ap.add_argument("--resume", action="store_true")
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args(argv)
    mod = importlib.import_module(f"granseg.campaigns.enskog_{args.which}")
    mod.campaign().run(args.data, args.runs or f"granseg-runs/enskog_{args.which}",
                       resume=args.resume, workers=args.workers, progress=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
