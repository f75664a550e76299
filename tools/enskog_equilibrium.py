"""The equilibrium test of the Enskog slab's contact rule, long runs (docs/DSMC.md, "The
equilibrium test of the contact rule").

    python -m tools.enskog_equilibrium [--runs DIR] [--data DIR] [--resume] [--workers K]

Scenes and rows: granseg.campaigns.enskog_equilibrium (an elastic periodic box with
F0 sin(2 pi z/L) on the gas only, omega = 2, phi = 0.1 and 0.2, both kinetic equations).
Every run adds a row to granseg/data/enskog_equilibrium.{csv,json} when it ends (scenes,
seeds, per-batch traces of the measured d ln n0/d ln n); a stored scene is not re-run.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from granseg.campaigns.enskog_equilibrium import campaign

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", default="granseg-runs/enskog_equilibrium")
    ap.add_argument("--data", default=str(ROOT / "granseg" / "data"))
    ap.add_argument("--resume", action="store_true")
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args(argv)
    campaign().run(args.data, args.runs, resume=args.resume, workers=args.workers,
                   progress=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
