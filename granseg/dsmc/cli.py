"""The ``granseg simulate`` subcommand: run a scene (or sweep) and report gamma, D0*.

    granseg simulate SCENE.toml|NAME [--set key=value ...] [--json] [--out DIR]
                     [--resume] [--threads N] [--scheduler tcp://...] [--workers N]

Prints gamma and D0* with their standard errors (a table for a sweep), writes
result.json, timeseries.csv and checkpoint.npz per point under --out (default
./granseg-runs). Bad input, and OS errors (an --out that is a file, an unreachable
--scheduler, out of memory): one line on stderr, exit code 2.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any, Sequence

from .scene import parse_value


def add_parser(subparsers: "argparse._SubParsersAction") -> argparse.ArgumentParser:
    """Register the ``simulate`` subcommand; its handler is :func:`run`."""
    p = subparsers.add_parser(
        "simulate", help="DSMC of the homogeneous Enskog-Lorentz equation for a scene",
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scene", help="scene TOML file or built-in scene name (fign2, mu2, mu15)")
    p.add_argument("--set", dest="overrides", action="append", default=[],
                   metavar="KEY=VALUE",
                   help="override a scene key, e.g. --set system.alpha=0.8 --set "
                        "budget.duration=10 (TOML syntax for values; lists allowed in sweep.*)")
    p.add_argument("--json", action="store_true", help="print the results as JSON on stdout")
    p.add_argument("--out", default="granseg-runs", help="output directory (default ./granseg-runs)")
    p.add_argument("--resume", action="store_true", help="continue from the checkpoints in --out")
    p.add_argument("--scheduler", default=None,
                   help="Dask scheduler address (tcp://host:port) for sweeps (an unreachable "
                        "one is an error after a few seconds)")
    p.add_argument("--workers", type=int, default=None,
                   help="local worker processes for sweeps (>= 1)")
    p.add_argument("--threads", type=int, default=None,
                   help="threads per run (default NUMBA_NUM_THREADS; a sweep on local "
                        "processes divides them among its workers); results do not depend "
                        "on it")
    p.set_defaults(func=run)
    return p


def _overrides(items: Sequence[str]) -> dict[str, Any]:
    out = {}
    for item in items:
        if "=" not in item:
            raise ValueError(f"--set expects key=value, got {item!r}")
        key, value = item.split("=", 1)
        out[key.strip()] = parse_value(value.strip())
    return out


def _fmt(x: float | None, e: float | None) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    if e is None or (isinstance(e, float) and math.isnan(e)):
        return f"{x:.5g}"
    return f"{x:.5g} ± {e:.2g}"


def _one_line(exc: BaseException) -> str:
    if isinstance(exc, MemoryError):
        return ("out of memory (MemoryError); reduce budget.particles / budget.intruders or "
                "the number of samples")
    text = " ".join(str(exc).split())
    return text or type(exc).__name__


def run(args: argparse.Namespace) -> int:
    """Execute ``simulate``; returns the exit code (2 on bad input or an OS error)."""
    from .campaign import check_workers, expand, run_campaign
    from .dispatch import simulate
    from .threads import check_threads

    try:
        check_workers(args.workers)
        check_threads(args.threads)
        overrides = _overrides(args.overrides)
        points = expand(args.scene, overrides)
        try:  # fail early, and by name, on an unusable --out
            Path(args.out).mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise OSError(f"--out {args.out!r} is not a usable directory: "
                          f"{exc.strerror or exc}") from None
        if len(points) == 1:
            results = [simulate(points[0], out=args.out, resume=args.resume,
                                progress=True, threads=args.threads)]
        else:
            results = run_campaign(points, scheduler=args.scheduler, workers=args.workers,
                                   out=args.out, resume=args.resume, threads=args.threads)
    except (ValueError, OSError, MemoryError) as exc:
        print(f"granseg simulate: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    summaries = [r.summary() for r in results]
    if args.json:
        json.dump(summaries if len(summaries) > 1 else summaries[0], sys.stdout, indent=2)
        print()
        return 0
    for r in summaries:
        print(f"{r['scene']['name']}: gamma = {_fmt(r['gamma'], r['gamma_err'])}   "
              f"D0* = {_fmt(r['D0_star'], r['D0_star_err'])}   "
              f"T = {_fmt(r['T'], r['T_err'])}   zeta* = {_fmt(r['zeta_star'], r['zeta_star_err'])}"
              f"   a2 = {_fmt(r['a2'], r['a2_err'])}")
    print(f"results under {args.out}/", file=sys.stderr)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Stand-alone entry point (``python -m granseg.dsmc.cli simulate ...``)."""
    parser = argparse.ArgumentParser(prog="granseg")
    sub = parser.add_subparsers(dest="command", required=True)
    add_parser(sub)
    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
