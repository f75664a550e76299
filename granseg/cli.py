"""The ``granseg`` command line, and the theory subcommands.

    granseg coeffs  --d 3 --M 0.125 --omega 2 --phi 0.2 --alpha 0.5 [--alpha0 A] [--order N] [--gstar G|-inf]
                    [--enskog revised|standard] [--json]
    granseg phase   [--d 2|3] --phi F --alpha A [--gstar G|-inf] [--order N] [--enskog E] [...]   (BNE/RBNE boundary)
    granseg convergence [--out DIR]                                           (Sonine order study)
        here (theory: granseg.chain, granseg.phase_boundary)
    granseg figure  NAME [--out DIR] [--budget fast|paper]
    granseg reproduce [--out DIR] [--budget fast|paper]                   (every figure)
        in granseg/figures/cli.py
    granseg simulate SCENE.toml|NAME [...]      (DSMC; see granseg simulate --help)
        in granseg/dsmc/cli.py
    granseg cost [SCENE | --M --omega --phi --alpha ...] [--quick] [--out DIR] [--markdown PATH]
        what accuracy costs in time (granseg/cost.py)
    granseg plot RUN_DIR                        (a slab run's profiles.png; granseg/figures/slab_profiles.py)
    granseg --version

coeffs prints Lambda at g* = 0 unless --gstar is given, with a one-line BNE/RBNE verdict.

Bad input prints one line ``granseg: error: ...`` and exits with status 2.
"""
from __future__ import annotations

import argparse
import json
import math
import sys

import numpy as np
from pathlib import Path

from .dsmc import cli as dsmc_cli
from .parameters import DEFAULT_ENSKOG, DEFAULT_ORDER, ENSKOG_LABELS, KINETIC_EQUATIONS
from .figures import cli as figures_cli


def _gstar(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid g* value {text!r} (a number <= 0, or -inf)") from None


ENSKOG_HELP = (f"kinetic equation of the intruder-gas pair: {' or '.join(KINETIC_EQUATIONS)} "
               f"(default {DEFAULT_ENSKOG}: the paper's revised Enskog theory, D* through the chemical "
               "potential (7.4); standard: chi0 read at the midpoint of the centres, only D* differs)")


def _add_enskog(p: argparse.ArgumentParser) -> None:
    # no argparse choices: granseg.parameters.check_enskog is the one validation
    p.add_argument("--enskog", default=None, metavar="|".join(KINETIC_EQUATIONS), help=ENSKOG_HELP)


ORDER_HELP = (f"Sonine order 1-6 (default {DEFAULT_ORDER}: the lowest converged to 1 %% in Lambda over "
              "the paper's figure windows; 1, 2 are the paper's first and second Sonine)")


def _add_physics(p: argparse.ArgumentParser) -> None:
    p.add_argument("--d", type=int, default=3, help="dimension (2 or 3; default 3)")
    p.add_argument("--M", type=float, required=True, help="mass ratio m0/m > 0")
    p.add_argument("--omega", type=float, required=True, help="size ratio sigma0/sigma > 0")
    p.add_argument("--phi", type=float, required=True, help="solid fraction, [0, 0.64) for spheres, [0, 0.82) for disks")
    p.add_argument("--alpha", type=float, required=True, help="gas-gas restitution in (0, 1]")
    p.add_argument("--alpha0", type=float, default=None, help="intruder-gas restitution in (0, 1] (default alpha)")
    p.add_argument("--order", type=int, default=DEFAULT_ORDER, help=ORDER_HELP)
    p.add_argument("--no-dgamma", action="store_true", help="drop d gamma/d phi (the criterion of Ref. [G08])")
    p.add_argument("--equipartition", action="store_true", help="impose T0 = T")
    _add_enskog(p)


def verdict(lam: float, gstar: float) -> str:
    """One line: the sign of Lambda and what it means ("Lambda = 0.28 > 0: BNE, the
    intruder rises"); at g* = -inf the number is lim Lambda/|g*|, which has Lambda's sign."""
    name = "Lambda/|g*|" if math.isinf(gstar) else "Lambda"
    if lam > 0:
        return f"{name} = {lam:.4g} > 0: BNE, the intruder rises"
    if lam < 0:
        return f"{name} = {lam:.4g} < 0: RBNE, the intruder sinks"
    return f"{name} = 0: on the BNE/RBNE boundary"


def _coeffs(args: argparse.Namespace) -> int:
    from .coefficients import coefficients_and_lambda

    gstar = 0.0 if args.gstar is None else args.gstar
    enskog = DEFAULT_ENSKOG if args.enskog is None else args.enskog
    c, lam = coefficients_and_lambda(
        d=args.d, M=args.M, omega=args.omega, phi=args.phi, alpha=args.alpha, alpha0=args.alpha0,
        gstar=gstar, order=args.order, dgamma=not args.no_dgamma, equipartition=args.equipartition,
        enskog=enskog)
    # the inputs as used (alpha0 resolved); JSON has no infinity, so g* = -inf is the string "-inf"
    inputs = {"d": args.d, "M": args.M, "omega": args.omega, "phi": args.phi, "alpha": args.alpha,
              "alpha0": args.alpha if args.alpha0 is None else args.alpha0,
              "gstar": "-inf" if math.isinf(gstar) else gstar,
              "dgamma": not args.no_dgamma, "equipartition": args.equipartition}
    result = c.as_dict()
    lam_key = "Lambda_over_abs_gstar" if math.isinf(gstar) else "Lambda"
    result[lam_key] = float(lam)
    result["verdict"] = verdict(float(lam), gstar)
    if args.json:
        print(json.dumps({"inputs": inputs, **result}))
        return 0
    default = " (the default: converged to 1 % in Lambda over the paper's figure windows)" \
        if args.order == DEFAULT_ORDER else ""
    print("inputs: " + ", ".join(f"{k} = {v}" for k, v in inputs.items()))
    print(f"{'Sonine order':>26} = {args.order}{default}")
    print(f"{'kinetic equation':>26} = {ENSKOG_LABELS[c.enskog]}")
    for k, v in result.items():
        if isinstance(v, float):
            label = "Lambda/|g*| (|g*| -> inf)" if k == "Lambda_over_abs_gstar" else k
            print(f"{label:>26} = {v:.12g}")
    print(result["verdict"])
    return 0


def _add_cost(sub) -> None:
    from .cost import SCENES
    p = sub.add_parser("cost", help="what accuracy costs in time: theory orders and DSMC budgets at one point")
    p.add_argument("scene", nargs="?", default=None, help=f"built-in scene ({', '.join(SCENES)})")
    p.add_argument("--d", type=int, default=None, help="dimension (2 or 3; default 3)")
    for k in ("M", "omega", "phi", "alpha", "alpha0"):
        p.add_argument(f"--{k}", type=float, default=None)
    p.add_argument("--gstar", type=_gstar, default=None, help="reduced gravity g* <= 0 (default 0)")
    p.add_argument("--quick", action="store_true", help="a shorter DSMC ladder; reuses stored runs")
    p.add_argument("--out", default="granseg-cost", help="output directory (default ./granseg-cost)")
    p.add_argument("--markdown", default=None, metavar="PATH",
                   help="also put this scene's table and chart into the Markdown report PATH (e.g. docs/COST.md)")
    p.set_defaults(func=_cost)


def _cost(args: argparse.Namespace) -> int:
    from . import cost

    given = {k: getattr(args, k) for k in ("d", "M", "omega", "phi", "alpha", "alpha0", "gstar")}
    if args.scene is not None and any(v is not None for v in given.values()):
        raise ValueError("give either a scene name or the parameters (--M --omega --phi --alpha ...), not both")
    name, point = cost.resolve_point(args.scene, **given)
    rep = cost.report(point, name, Path(args.out), args.quick)
    if args.markdown:
        print(cost.write_markdown(rep, name, Path(args.markdown)))
    return 0


def _add_phase(sub) -> None:
    p = sub.add_parser("phase", help="a BNE/RBNE phase diagram Lambda = 0 in the (sigma0/sigma, m0/m) plane")
    p.add_argument("--d", type=int, default=3, help="dimension (2 or 3; default 3)")
    p.add_argument("--phi", type=float, required=True,
                   help="solid fraction, [0, 0.64) for spheres, [0, 0.82) for disks")
    p.add_argument("--alpha", type=float, required=True, help="gas-gas restitution in (0, 1]")
    p.add_argument("--alpha0", type=float, default=None, help="intruder-gas restitution (default alpha)")
    p.add_argument("--gstar", type=_gstar, default=0.0, help="reduced gravity g* <= 0, or -inf (default 0)")
    p.add_argument("--order", type=int, default=DEFAULT_ORDER, help=ORDER_HELP)
    p.add_argument("--no-dgamma", action="store_true", help="drop d gamma/d phi (Ref. [G08])")
    p.add_argument("--equipartition", action="store_true", help="impose T0 = T")
    _add_enskog(p)
    p.add_argument("--omega-range", type=float, nargs=2, default=None, metavar=("LO", "HI"),
                   help="window in sigma0/sigma (default 0.5 5, the figures')")
    p.add_argument("--M-range", type=float, nargs=2, default=None, metavar=("LO", "HI"),
                   help="window in m0/m, log axis (default 0.1 100, the figures')")
    p.add_argument("--out", default=figures_cli.DEFAULT_OUT,
                   help=f"output directory (default ./{figures_cli.DEFAULT_OUT}; checked first)")
    p.set_defaults(func=_phase)


def _phase(args: argparse.Namespace) -> int:
    """Draw the diagram (PNG + CSV) and print the boundary at a few omega."""
    from .figures.phase import M_RANGE, OMEGA_RANGE, build_phase

    pd, png, csv = build_phase(Path(args.out), d=args.d, phi=args.phi, alpha=args.alpha, alpha0=args.alpha0,
                               gstar=args.gstar, order=args.order, dgamma=not args.no_dgamma,
                               equipartition=args.equipartition,
                               enskog=DEFAULT_ENSKOG if args.enskog is None else args.enskog,
                               omega_range=tuple(args.omega_range or OMEGA_RANGE),
                               M_range=tuple(args.M_range or M_RANGE))
    print(f"{png}\n{csv}\n{ENSKOG_LABELS[pd.settings['enskog']]}: {pd.describe()}")
    lo, hi = float(pd.omega[0]), float(pd.omega[-1])
    for w in [w for w in (1.0, 2.0, 3.0, 4.0) if lo <= w <= hi] or np.linspace(lo, hi, 4):
        roots = pd.boundary_at(w)
        print(f"  omega = {w:g}: M on the boundary = {', '.join(f'{m:.8g}' for m in roots) or 'none'}")
    return 0


def _plot(args: argparse.Namespace) -> int:
    from .figures.slab_profiles import plot_run

    print(plot_run(args.run_dir))
    return 0


def _convergence(args: argparse.Namespace) -> int:
    """The Sonine-order study: print the table and the fig3 boundaries, write PNG + CSV."""
    from .figures.convergence import NAMES, build_convergence

    res = build_convergence(Path(args.out))
    orders = sorted(int(k.split("=")[1]) for k in res.numbers if k.startswith("fig3 boundary N="))
    print(f"{res.png}\n{res.csv}")
    print(f"{'point':<34} {'N':>2} " + " ".join(f"{k:>12}" for k in NAMES))
    for label, rows in res.numbers["table"].items():
        for i, n in enumerate(orders):
            print(f"{label:<34} {n:>2} " + " ".join(f"{rows[k][i]:>12.6f}" for k in NAMES))
    for n in orders:
        b = res.numbers[f"fig3 boundary N={n}"]
        cost = res.numbers["seconds_per_evaluation"][n]
        print(f"fig3 boundary N={n}: " + ", ".join(f"{k}: M = {v:.5f}" for k, v in b.items())
              + f";  {cost * 1e6:.2f} us per evaluation")
    return 0


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (exit status 2) instead of usage dumps, and no prefix
    matching (``--orde 3`` is an error, not ``--order 3``); the subcommands' parsers are of
    this class too (argparse makes them of the parent's class)."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("allow_abbrev", False)
        super().__init__(*args, **kwargs)

    def error(self, message: str):  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def _join_negative_values(argv: list[str]) -> list[str]:
    """Let ``--gstar -inf`` through: argparse would take '-inf' for an option."""
    out: list[str] = []
    it = iter(argv)
    for tok in it:
        if tok in ("--gstar", "--set") :
            nxt = next(it, None)
            out.append(tok if nxt is None else f"{tok}={nxt}")
        else:
            out.append(tok)
    return out


def build_parser() -> argparse.ArgumentParser:
    from . import __version__

    parser = _Parser(prog="granseg", description="Segregation of an intruder in a heated granular dense gas.")
    parser.add_argument("--version", action="version", version=f"granseg {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    c = sub.add_parser("coeffs", help="temperature ratio, D0*, D*, D^T* and Lambda (BNE or RBNE) at one point")
    _add_physics(c)
    c.add_argument("--gstar", type=_gstar, default=None,
                   help="reduced gravity g* <= 0, or -inf (default 0); -inf prints lim Lambda/|g*| "
                        "(JSON key Lambda_over_abs_gstar), which has the sign of Lambda")
    c.add_argument("--json", action="store_true", help="print one JSON object")
    c.set_defaults(func=_coeffs)
    _add_phase(sub)
    v = sub.add_parser("convergence", help="D0*, D*, D^T*, Lambda vs Sonine order N (fig2 peak, fig3 points), "
                       "fig3 boundary per N, cost per N")
    v.add_argument("--out", default=figures_cli.DEFAULT_OUT,
                   help=f"output directory (default ./{figures_cli.DEFAULT_OUT})")
    v.set_defaults(func=_convergence)
    _add_cost(sub)
    pl = sub.add_parser("plot", help="the picture of a slab run: profiles n, n0, T, T0 against z and "
                        "ln(n0/n) against ln T with the bulk's fit (RUN_DIR/profiles.png)")
    pl.add_argument("run_dir", metavar="RUN_DIR", help="a slab run's directory, e.g. granseg-runs/slab-demo")
    pl.set_defaults(func=_plot)
    figures_cli.add_parser(sub)
    dsmc_cli.add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(_join_negative_values(list(sys.argv[1:] if argv is None else argv)))
    try:
        return int(args.func(args) or 0)
    except (ValueError, FloatingPointError, OSError) as exc:
        print(f"granseg: error: {exc}", file=sys.stderr)
        return 2
    except MemoryError:
        print("granseg: error: out of memory (reduce the grid, the particle number or the sweep)", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("granseg: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
