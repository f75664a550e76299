"""Lambda measured by the Enskog slab DSMC at points of fig3 (phi = 0.1, alpha = alpha0 = 0.8).

    python -m tools.enskog_fig3 [--budget fast|long|long_relax|long_blocks] [--runs DIR]
                                [--data DIR] [--resume] [--points 2:2.5,3:5,...] [--workers K]

Scenes and rows: granseg.campaigns.enskog_fig3 (the slab with local energy balance and
spatial Enskog collisions, granseg.dsmc.slab.enskog); the first-vs-last-third test reports
points that have not relaxed. Results of the long budgets go to
granseg/data/enskog_fig3.{csv,json} after every point (scenes, seeds; stored points of
other scenes are kept, a stored scene is not re-run); the fast budget writes under --runs.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from granseg.campaigns.enskog_fig3 import BUDGETS, POINTS, campaign

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--budget", choices=sorted(BUDGETS), default="long")
    ap.add_argument("--runs", default="granseg-runs/enskog_fig3")
    ap.add_argument("--data", default=str(ROOT / "granseg" / "data"))
    ap.add_argument("--resume", action="store_true")
    ap.add_argument("--points", default=",".join(f"{w:g}:{m:g}" for w, m in POINTS))
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args(argv)
    pts = [tuple(float(x) for x in p.split(":")) for p in args.points.split(",")]
    data = args.data if args.budget.startswith("long") else args.runs
    campaign(args.budget, pts).run(data, args.runs, resume=args.resume, workers=args.workers,
                                   progress=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
