"""Benchmark one BNE/RBNE phase diagram: ``python -m tools.bench_phase [--grid 400] [--baseline 2000]``.

Times, warm and in one run,
  1. granseg.phase_diagram on an N x N (sigma0/sigma, m0/m) grid plus brentq refinement of
     every boundary vertex (fig. fig3's parameters: phi = 0.1, g* = 0, alpha = 0.8), and the
     bare grid evaluation (the compiled chain closures -> gamma -> d gamma/d phi -> D's -> Lambda);
  2. a plain baseline of the same Lambda: SymPy expressions from derivations/ lambdified to
     numpy, gamma solved per point by scipy.optimize.brentq, on a subset of the same grid.
Prints seconds, Lambda evaluations per second per core (the kernel loop is serial: one core)
and the ratio, plus the agreement of the two. Uses the second Sonine when the kernels have
it, else the first. Targets: >= 1e6 evaluations/s/core incl. the gamma solve; <= 1 s per
400 x 400 diagram.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

PARAMS = dict(phi=0.1, alpha=0.8, gstar=0.0)  # fig3
WINDOW = dict(omega_range=(0.5, 5.0), M_range=(0.1, 100.0))


def baseline(order: int):
    """Lambda(M, omega) at PARAMS: sympy.lambdify (numpy) of the derivations, brentq for gamma."""
    import sympy as sp
    from scipy.optimize import brentq

    from derivations import closures, equation_of_state as eos, first_sonine
    from derivations import temperature_ratio as tr, thermal_diffusion_factor as tdf
    from derivations.symbols import STATE, M, alpha, alpha0, chi, chi0, gamma, omega, phi

    d = sp.Integer(3)
    if order == 2:
        from derivations import second_sonine

        coeffs = second_sonine.coefficients(d)
    else:
        coeffs = first_sonine.coefficients(d)
    lam = tdf.thermal_diffusion_factor().subs({
        tdf.p: eos.pressure(d), tdf.b: eos.beta(d), tdf.D0: coeffs["D0_star"],
        tdf.D: coeffs["D_star"], tdf.DT: coeffs["DT_star"], tdf.g: PARAMS["gstar"]})
    cl = closures.CLOSURES[3]
    f_clo = sp.lambdify((phi, omega), [cl.chi, cl.dchi, cl.chi0, cl.dchi0, cl.dmu0], "numpy")
    f_res = sp.lambdify((gamma, M, omega, alpha, alpha0, chi, chi0), tr.residual(d), "math")
    f_dg = sp.lambdify((M, omega, alpha, alpha0, gamma) + STATE[7:11], tr.dgamma_dphi(d), "numpy")
    f_lam = sp.lambdify(STATE, lam, "numpy", cse=True)
    g_min = sp.lambdify((M, alpha0), tr.gamma_min(), "math")
    a, ph = PARAMS["alpha"], PARAMS["phi"]

    def evaluate(Mv: np.ndarray, wv: np.ndarray) -> np.ndarray:
        c, dc, c0, dc0, dm = (np.broadcast_to(x, wv.shape).astype(float) for x in f_clo(ph, wv))
        g = np.empty(Mv.size)
        for i in range(Mv.size):  # gamma per point: brentq on the lambdified residual (n4.1)
            args = (Mv[i], wv[i], a, a, c[i], c0[i])
            lo = g_min(Mv[i], a) * (1 + 1e-12)
            hi = max(2 * lo, lo + 1)
            while f_res(hi, *args) < 0:
                hi *= 2
            g[i] = brentq(f_res, lo, hi, args=args, xtol=1e-14, rtol=1e-14)
        dg = f_dg(Mv, wv, a, a, g, c, dc, c0, dc0)
        return f_lam(Mv, wv, ph, a, a, g, dg, c, dc, c0, dc0, dm)

    return evaluate


def best_of(fn, repeat: int) -> tuple[float, object]:
    best, out = np.inf, None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--grid", type=int, default=400, help="nodes per axis (default 400)")
    ap.add_argument("--baseline", type=int, default=2000, help="grid points for the baseline (default 2000)")
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args(argv)

    from granseg import chain
    from granseg.parameters import prepare
    from granseg.phase_boundary import phase_diagram

    order = max(chain.orders(3))
    n = args.grid
    run = lambda: phase_diagram(3, **PARAMS, order=order, grid=(n, n), **WINDOW)  # noqa: E731
    run()  # compile / load the numba cache
    t_pd, pd = best_of(run, args.repeat)
    W, MM = np.meshgrid(pd.omega, pd.M, indexing="ij")
    p = prepare(3, MM, W, PARAMS["phi"], PARAMS["alpha"], None, PARAMS["gstar"])
    t_grid, v = best_of(lambda: chain.run(p, order), args.repeat)
    lam_k = v["Lambda"].ravel()
    refine_evals = pd.evaluations - n * n
    rate_k = n * n / t_grid

    rng = np.random.default_rng(0)
    idx = rng.choice(n * n, size=min(args.baseline, n * n), replace=False)
    t0 = time.perf_counter()
    base = baseline(order)
    t_build = time.perf_counter() - t0
    t_base, lam_b = best_of(lambda: base(MM.ravel()[idx], W.ravel()[idx]), 1)
    rate_b = idx.size / t_base
    agree = np.max(np.abs(lam_b - lam_k[idx]) / (1 + np.abs(lam_k[idx])))

    print(f"phase diagram, fig3 parameters, Sonine order {order}, {n} x {n} grid (warm, best of {args.repeat}):")
    print(f"  whole diagram (grid + contour + refinement): {t_pd:.3f} s "
          f"[{pd.describe()}; {refine_evals} refinement evaluations]  target <= 1 s: "
          f"{'met' if t_pd <= 1.0 else 'MISSED'}")
    print(f"  grid evaluation alone: {t_grid:.3f} s = {rate_k:.3e} Lambda evaluations/s/core "
          f"(incl. the gamma solve)  target >= 1e6: {'met' if rate_k >= 1e6 else 'MISSED'}")
    print(f"  refinement: {refine_evals} point evaluations in {t_pd - t_grid:.3f} s (incl. contouring)")
    print(f"baseline: sympy.lambdify (numpy) + brentq per point for gamma, {idx.size} points of the same grid "
          f"(symbolic build {t_build:.1f} s, not counted):")
    print(f"  {t_base:.3f} s = {rate_b:.3e} evaluations/s/core; the whole grid would take {n * n / rate_b:.1f} s")
    print(f"ratio granseg/baseline: {rate_k / rate_b:.0f}x per evaluation; "
          f"diagram {n * n / rate_b / t_pd:.0f}x faster than the baseline grid alone")
    print(f"agreement: max |Lambda_baseline - Lambda_granseg|/(1 + |Lambda|) = {agree:.1e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
