"""Long runs of the slab DSMC's checks 3, 5 and 6 (scenes and rows: granseg.campaigns.slab_checks).

    python -m tools.slab_checks [--budget long|fast] [--runs DIR] [--data DIR] [--only 3,5,6]
                                [--workers K]

Each run is written to granseg/data/slab_checks.{csv,json} (scenes and seeds included) as it
completes, with the check-3 pair's relaxation fit once both have run; runs are resumable
(--runs keeps the checkpoints) and a stored scene is not re-run. The fast budget writes
under --runs.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from granseg.campaigns import slab_checks

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--budget", choices=sorted(slab_checks.BUDGETS), default="long")
    ap.add_argument("--runs", default="granseg-runs/slab_checks")
    ap.add_argument("--data", default=str(ROOT / "granseg" / "data"))
    ap.add_argument("--only", default="3,5,6", help="which checks to run")
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args(argv)
    data = args.data if args.budget == "long" else args.runs
    slab_checks.campaign(args.budget, set(args.only.split(","))).run(
        data, args.runs, resume=True, workers=args.workers, progress=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
