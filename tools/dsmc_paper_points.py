"""DSMC data for the paper's comparison figures: gamma(alpha) and D0*(alpha)/D0*(1).

    python -m tools.dsmc_paper_points [--budget long|paper] [--runs DIR] [--data DIR]
                                      [--resume] [--collect] [--extra] [--workers K]

Scenes and rows: granseg.campaigns.paper_points. --budget paper: the paper's statistics,
2e6 particles and 2e6 intruders per point; long (the default): 5e4 of each (the stored
data: ``python -m tools.dsmc_paper_points --extra --resume``).
--extra adds M in {1/5, 1/2} (fig mu15). Every point checkpoints under --runs (resumable
with --resume, bit-identical); a point whose scene is stored is not re-run, and
granseg/data/dsmc_paper_points.{csv,json} are rewritten after every finished point. Error
bars are one standard error; the target is <= 1.5 % on gamma and on D0*(alpha)/D0*(1).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from granseg.campaigns import paper_points

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--budget", choices=sorted(paper_points.PARTICLES), default="long",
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
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args(argv)
    suffix = "" if args.budget == "long" else f"_{args.budget}"
    runs = args.runs or str(ROOT / "granseg-runs" / f"dsmc_paper_points{suffix}")
    paper_points.campaign(args.budget, args.extra).run(
        args.data, runs, resume=args.resume, collect=args.collect, workers=args.workers,
        threads=args.threads, progress=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
