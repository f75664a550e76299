"""DSMC data for dense disks: gamma and D0* of an intruder in a heated hard-disk gas.

    python -m tools.dsmc_disk_points [--runs DIR] [--data DIR] [--resume] [--collect]
                                     [--workers K]

Scenes and rows: granseg.campaigns.disk_points (d = 2, omega = 2, alpha0 = alpha, phi in
{0.2, 0.4}, M in {1/8, 2}, alpha in {1, 0.9, 0.5}). Every point checkpoints under --runs
(resumable with --resume, bit-identical); a point whose scene is stored is not re-run, and
granseg/data/dsmc_disk_points.{csv,json} are rewritten after every finished point. Error
bars are one standard error. The theory columns (Sonine orders 1, 2 from
granseg.coefficients) are a convenience; tests/test_dsmc_disks.py recomputes them.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from granseg.campaigns import disk_points

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", default=str(ROOT / "granseg-runs" / "dsmc_disk_points"))
    ap.add_argument("--data", default=str(ROOT / "granseg" / "data"))
    ap.add_argument("--resume", action="store_true")
    ap.add_argument("--collect", action="store_true",
                    help="only rebuild the data files from the finished points under --runs")
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args(argv)
    disk_points.campaign().run(args.data, args.runs, resume=args.resume,
                               collect=args.collect, workers=args.workers, progress=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
