"""CLI subcommands ``figure``, ``phase`` and ``reproduce`` (plugged into granseg.cli).

    granseg figure NAME [--out DIR] [--budget fast|paper]
    granseg phase [--d 2|3] --phi F --alpha A [--alpha0 A0] [--gstar G|-inf] [--order N]
                  [--no-dgamma] [--equipartition] [--out DIR]
    granseg reproduce [--out DIR] [--budget fast|paper]

``reproduce`` builds every figure with a progress bar on stderr, prints a summary table
(figure, file, status, key number) and exits 1 naming the figures that failed.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

DEFAULT_OUT = "granseg-figures"


def _names():
    from . import NAMES

    return NAMES


def add_parser(sub) -> None:
    """Register the subcommands on the ``granseg`` subparsers object."""
    from ..cli import _gstar

    f = sub.add_parser("figure", help="one figure of the paper: PNG + CSV")
    f.add_argument("name", choices=_names(), help="the paper's figure label")
    _out_budget(f)
    f.set_defaults(func=_figure)

    p = sub.add_parser("phase", help="a BNE/RBNE phase diagram Lambda = 0 in the (sigma0/sigma, m0/m) plane")
    p.add_argument("--d", type=int, default=3, help="dimension (2 or 3; default 3)")
    p.add_argument("--phi", type=float, required=True,
                   help="solid fraction, [0, 0.64) for spheres, [0, 0.82) for disks")
    p.add_argument("--alpha", type=float, required=True, help="gas-gas restitution in (0, 1]")
    p.add_argument("--alpha0", type=float, default=None, help="intruder-gas restitution (default alpha)")
    p.add_argument("--gstar", type=_gstar, default=0.0, help="reduced gravity g* <= 0, or -inf (default 0)")
    p.add_argument("--order", type=int, default=1, help="Sonine order (1 or 2)")
    p.add_argument("--no-dgamma", action="store_true", help="drop d gamma/d phi (Ref. [G08])")
    p.add_argument("--equipartition", action="store_true", help="impose T0 = T")
    p.add_argument("--out", default=DEFAULT_OUT, help=f"output directory (default ./{DEFAULT_OUT})")
    p.set_defaults(func=_phase)

    r = sub.add_parser("reproduce", help="every figure of the paper, with a summary table")
    _out_budget(r)
    r.set_defaults(func=_reproduce)


def _out_budget(p) -> None:
    p.add_argument("--out", default=DEFAULT_OUT, help=f"output directory (default ./{DEFAULT_OUT})")
    p.add_argument("--budget", choices=("fast", "paper"), default="fast",
                   help="DSMC statistics: fast (minutes for everything) or paper (dt = 2.5e-4, 2e6 particles)")


def _figure(args: argparse.Namespace) -> int:
    from . import make

    res = make(args.name, args.out, args.budget)
    print(f"{res.name}: {res.status}  {res.png}  {res.csv}")
    print(f"  {res.key}")
    for m in res.missing:
        print(f"  missing: {m}")
    return 0


def _phase(args: argparse.Namespace) -> int:
    from .phase import build_phase

    pd, png, csv = build_phase(Path(args.out), d=args.d, phi=args.phi, alpha=args.alpha, alpha0=args.alpha0,
                               gstar=args.gstar, order=args.order, dgamma=not args.no_dgamma,
                               equipartition=args.equipartition)
    print(f"{png}\n{csv}\n{pd.describe()}")
    for w in (1.0, 2.0, 3.0, 4.0):
        roots = pd.boundary_at(w)
        print(f"  omega = {w:g}: M on the boundary = {', '.join(f'{m:.8g}' for m in roots) or 'none'}")
    return 0


def _reproduce(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from . import NAMES, make
    from .dsmc_points import check_budget

    check_budget(args.budget)
    results, failed = [], []
    bar = tqdm(NAMES, desc="figures", unit="fig", file=sys.stderr)
    for name in bar:
        bar.set_postfix_str(name)

        def progress(done: int, total: int, _name=name) -> None:
            bar.set_postfix_str(f"{_name} DSMC {done}/{total}")

        try:
            res = make(name, args.out, args.budget, progress)
        except Exception as exc:  # reported in the table; the run goes on
            from . import FigureResult

            res = FigureResult(name, status="failed", key=f"{type(exc).__name__}: {exc}")
            failed.append(name)
        results.append(res)
    bar.close()
    print(_table(results))
    if failed:
        print(f"granseg: error: reproduce: figure(s) failed: {', '.join(failed)}", file=sys.stderr)
        return 1
    return 0


def _table(results) -> str:
    rows = [("figure", "file", "status", "seconds", "key number")]
    for r in results:
        rows.append((r.name, str(r.png or "-"), r.status, f"{r.seconds:.1f}", r.key))
    widths = [max(len(row[i]) for row in rows) for i in range(4)]
    lines = ["  ".join(c.ljust(w) for c, w in zip(row[:4], widths)) + "  " + row[4] for row in rows]
    lines.insert(1, "-" * min(120, len(lines[0]) + 10))
    return "\n".join(lines)
