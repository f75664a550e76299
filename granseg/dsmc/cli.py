"""The ``granseg simulate`` subcommand: run a scene (or sweep) and print its headline.

    granseg simulate SCENE.toml|NAME [--set key=value ...] [--json] [--out DIR]
                     [--resume] [--force] [--threads N] [--scheduler tcp://...] [--workers N]

Two geometries: a homogeneous box (the default; prints gamma and D0* beside the theory,
gamma of (n4.1) and D0* at the default Sonine order, with the distance in standard errors,
then T, zeta*, a2) and, for a scene with a [geometry] section, a slab between walls at
different temperatures or a periodic box resolved along z (prints Lambda with its error and
status beside the default order's Lambda at the bulk's phi, gamma, the bulk's phi and the
theory's Lambda at the compared Sonine orders). Built-in scenes: fign2, mu2, mu15 (the
paper's homogeneous sweeps) and slab-demo (a small slab, seconds).

A slab scene is checked before it runs (granseg.dsmc.preflight): one whose cold wall would
pack beyond the allowed solid fraction is refused with the reason, and a long run prints its
steps, particle-steps and an estimate of its time first.

One line per point of a sweep; --json prints the results' summaries (the keys of
result.json). Writes result.json, checkpoint.npz and timeseries.csv (homogeneous) or
profiles.csv (slab; `granseg plot RUN_DIR` draws it) per point under --out/<point name>
(default ./granseg-runs). A stored run of the same name but other parameters is refused:
another --out keeps both, --force replaces it. Bad input, and OS errors (an --out that is a
file, an unreachable --scheduler, out of memory): one line on stderr, exit code 2.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any, Sequence

from .scene import parse_value


def add_parser(subparsers: "argparse._SubParsersAction") -> argparse.ArgumentParser:
    """Register the ``simulate`` subcommand; its handler is :func:`run`."""
    p = subparsers.add_parser(
        "simulate", help="DSMC of the Enskog-Lorentz equation for a scene (homogeneous box, "
                         "walled slab or periodic box)",
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scene", help="scene TOML file (a [geometry] section makes it a slab or "
                                 "periodic box) or built-in scene name (fign2, mu2, mu15)")
    p.add_argument("--set", dest="overrides", action="append", default=[],
                   metavar="KEY=VALUE",
                   help="override a scene key of any section, e.g. --set system.alpha=0.8 "
                        "--set budget.duration=10 --set geometry.cells=100 --set "
                        "enskog.contact0=0.5 (TOML syntax for values; lists allowed in sweep.*)")
    p.add_argument("--json", action="store_true", help="print the results as JSON on stdout")
    p.add_argument("--out", default="granseg-runs", help="output directory (default ./granseg-runs)")
    p.add_argument("--resume", action="store_true", help="continue from the checkpoints in --out")
    p.add_argument("--force", action="store_true",
                   help="replace a stored run of the same name but other parameters (without "
                        "it such a run is refused: runs are not overwritten silently)")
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
    from .outputs import refuse_overwrite
    from .threads import check_threads

    try:
        check_workers(args.workers)
        check_threads(args.threads)
        overrides = _overrides(args.overrides)
        points = expand(args.scene, overrides)
        if not (args.resume or args.force):
            for sc in points:
                refuse_overwrite(args.out, sc)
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
    if args.json:
        summaries = [r.summary() for r in results]
        json.dump(summaries if len(summaries) > 1 else summaries[0], sys.stdout, indent=2)
        print()
        return 0
    for r in results:
        print(r.headline())
    print(f"results under {args.out}/", file=sys.stderr)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Stand-alone entry point (``python -m granseg.dsmc.cli simulate ...``)."""
    parser = argparse.ArgumentParser(prog="granseg", allow_abbrev=False)
    sub = parser.add_subparsers(dest="command", required=True)
    add_parser(sub)
    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
