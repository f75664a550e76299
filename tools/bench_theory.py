"""What accuracy costs in time: ``python -m tools.bench_theory [--n N]``.

Times, in one run, the generated chain (closures -> gamma -> d gamma/d phi -> D0*, D*, D^T*
-> Lambda) for every Sonine order against a plain baseline: the same formulas lambdified
by SymPy to numpy, with gamma solved per point by scipy.optimize.brentq. Prints
evaluations per second per core and the ratio, plus how far order N moves Lambda from
order N-1 (what the extra time buys). The points are independent and random (every
parameter, so also the gas-only part, changes from point to point). Times are this
process's CPU time (``time.process_time``; everything runs on one thread), i.e. the rate
per core, less sensitive than wall time to other jobs on a shared machine.
"""
from __future__ import annotations

import argparse
import time

import numpy as np


def _points(n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    return (10 ** rng.uniform(-1, 1.5, n), 10 ** rng.uniform(-0.5, 0.7, n),
            rng.uniform(0, 0.5, n), rng.uniform(0.3, 1.0, n))


def _baseline(order: int):
    """Lambda(M, omega, phi, alpha) from sympy.lambdify (numpy) + brentq per point."""
    import sympy as sp

    from derivations import equation_of_state as eos, first_sonine
    from derivations import thermal_diffusion_factor as tdf
    from derivations.symbols import STATE

    d = sp.Integer(3)
    if order > 2:
        return _baseline_galerkin(order)
    coeffs = first_sonine.coefficients(d) if order == 1 else __import__(
        "derivations.second_sonine", fromlist=["x"]).coefficients(d)
    lam = tdf.thermal_diffusion_factor().subs({
        tdf.p: eos.pressure(d), tdf.b: eos.beta(d), tdf.D0: coeffs["D0_star"],
        tdf.D: coeffs["D_star"], tdf.DT: coeffs["DT_star"], tdf.g: 0})
    f_lam = sp.lambdify(STATE, lam, "numpy")
    state = _baseline_state()

    def evaluate(Mv, wv, pv, av):
        return np.array([f_lam(*state(*x)) for x in zip(Mv, wv, pv, av)])

    return evaluate


def _baseline_state():
    """(M, omega, phi, alpha) -> the STATE tuple (alpha0 = alpha): closures lambdified to
    numpy, gamma by scipy.optimize.brentq on the residual of (n4.1), d gamma/d phi (n7)."""
    import sympy as sp
    from scipy.optimize import brentq

    from derivations import closures, temperature_ratio as tr
    from derivations.symbols import M, STATE, alpha, alpha0, chi, chi0, gamma, omega, phi

    d = sp.Integer(3)
    cl = closures.CLOSURES[3]
    f_clo = sp.lambdify((phi, omega), [cl.chi, cl.dchi, cl.chi0, cl.dchi0, cl.dmu0], "numpy")
    f_res = sp.lambdify((gamma, M, omega, alpha, alpha0, chi, chi0), tr.residual(d), "numpy")
    f_dg = sp.lambdify(STATE[:2] + (alpha, alpha0, gamma) + STATE[7:11], tr.dgamma_dphi(d), "numpy")

    def state(Mi, wi, pi, ai):
        c, dc, c0, dc0, dm = f_clo(pi, wi)
        lo = Mi * (1 + ai) / (1 + 2 * Mi - ai)
        hi = 2 * lo + 1
        while f_res(hi, Mi, wi, ai, ai, c, c0) < 0:
            hi *= 2
        g = brentq(f_res, lo, hi, args=(Mi, wi, ai, ai, c, c0), xtol=1e-14, rtol=1e-14)
        dg = f_dg(Mi, wi, ai, ai, g, c, dc, c0, dc0)
        return (Mi, wi, pi, ai, ai, g, dg, c, dc, c0, dc0, dm)

    return state


def _baseline_galerkin(order: int):
    """Orders >= 3: the same matrix elements (derivations.higher_sonine.system) lambdified to
    numpy, numpy.linalg.solve per point, the state from _baseline_state."""
    import sympy as sp

    from derivations import equation_of_state as eos, higher_sonine as hs
    from derivations.symbols import STATE

    d = sp.Integer(3)
    pieces = hs.system(order, d)
    names = list(pieces)
    f_sys = sp.lambdify(hs.SYSTEM_ARGS, [pieces[k] for k in names], "numpy")
    f_pb = sp.lambdify(STATE, [eos.pressure(d), eos.beta(d)], "numpy")
    state = _baseline_state()

    def evaluate(Mv, wv, pv, av):
        out = np.empty(Mv.size)
        for i in range(Mv.size):
            st = state(Mv[i], wv[i], pv[i], av[i])
            g = st[5]
            v = dict(zip(names, (np.asarray(x, dtype=float) for x in f_sys(*st, Mv[i] / g, (1 + av[i]) / (1 + Mv[i])))))
            D = hs.solve_system(v, order, g, np.linalg.solve, matmul=np.matmul)
            p, b = f_pb(*st)
            out[i] = (b * D["DT_star"][0] - p * (D["D0_star"][0] + D["D_star"][0])) / (b * D["D0_star"][0])
        return out

    return evaluate


def _time(fn, repeat: int = 3) -> float:
    """Best of ``repeat`` runs, in CPU seconds of this (single-threaded) process."""
    best = np.inf
    for _ in range(repeat):
        t = time.process_time()
        fn()
        best = min(best, time.process_time() - t)
    return best


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=200_000, help="points for the generated kernel")
    ap.add_argument("--n-baseline", type=int, default=2_000, help="points for the baseline")
    args = ap.parse_args(argv)

    import granseg

    Mv, wv, pv, av = _points(args.n)
    orders = granseg.chain.orders(3)
    print(f"{'order':>5} {'granseg [eval/s/core]':>22} {'baseline [eval/s/core]':>23} {'ratio':>8} {'agree':>9}")
    previous, t_prev = None, None
    for order in orders:
        run = lambda: granseg.thermal_diffusion_factor(M=Mv, omega=wv, phi=pv, alpha=av, order=order)  # noqa: E731
        run()  # compile / load cache
        t_k = _time(run)
        base = _baseline(order)
        nb = args.n_baseline
        t_b = _time(lambda: base(Mv[:nb], wv[:nb], pv[:nb], av[:nb]), repeat=1)
        lam = run()
        agree = np.max(np.abs(base(Mv[:200], wv[:200], pv[:200], av[:200]) - lam[:200]) / (1 + np.abs(lam[:200])))
        rate_k, rate_b = args.n / t_k, nb / t_b
        print(f"{order:>5} {rate_k:>22.3e} {rate_b:>23.3e} {rate_k / rate_b:>8.0f} {agree:>9.1e}")
        if previous is not None:
            shift = np.median(np.abs(lam - previous))
            print(f"      order {order} vs {order - 1}: median |delta Lambda| = {shift:.3g}; "
                  f"time per point x{t_k / t_prev:.2f}")
        previous, t_prev = lam, t_k
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
