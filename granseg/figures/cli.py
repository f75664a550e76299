"""CLI subcommands ``figure`` and ``reproduce`` (registered by granseg.cli).

    granseg figure NAME [--out DIR] [--budget fast|paper]
    granseg reproduce [--out DIR] [--budget fast|paper]

``reproduce`` builds every figure with a progress bar on stderr, prints a summary table
(figure, file, status, key number) and exits 1 naming the figures that failed.
"""
from __future__ import annotations

import argparse
import sys

DEFAULT_OUT = "granseg-figures"

#: The paper's figure numbers (the order of its figures) of the figure names; the names are
#: the paper's LaTeX labels. The rest are this package's additions beside them.
PAPER_NUMBERS = {"fign1": "Fig. 1: Delta = -phi d gamma/d phi against phi",
                 "fign2": "Fig. 2: gamma against alpha", "mu2": "Fig. 3: D0(alpha)/D0(1), M = 1/8, 2",
                 "mu15": "Fig. 4: D0(alpha)/D0(1), M = 1/5, 1/2",
                 "fig2": "Fig. 5: Lambda against sigma0/sigma (phi = 0)",
                 "fig3": "Fig. 6: phase diagram phi = 0.1", "fig4": "Fig. 7: phase diagram phi = 0.5",
                 "fig5": "Fig. 8: phase diagram |g*| -> inf", "fig6": "Fig. 9: phase diagrams, alpha = 0.5, 0.9"}


def _figure_epilog() -> str:
    from . import REGISTRY

    rows = [f"  {n:<13} {PAPER_NUMBERS.get(n, 'not in the paper: ' + REGISTRY[n][1])}" for n in _names()]
    return "figures (name, the paper's figure):\n" + "\n".join(rows)


def _names():
    from . import NAMES

    return NAMES


def add_parser(sub) -> None:
    """Register the subcommands on the ``granseg`` subparsers object."""
    f = sub.add_parser("figure", help="one figure of the paper: PNG + CSV",
                       epilog=_figure_epilog(), formatter_class=argparse.RawDescriptionHelpFormatter)
    f.add_argument("name", choices=_names(), metavar="NAME",
                   help="the paper's figure label (list below)")
    _out_budget(f)
    f.set_defaults(func=_figure)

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
