"""Floating-point accuracy of the generated kernels against 50-digit arithmetic.

Reference: the same SymPy expressions (derivations/) evaluated by mpmath at 50 significant
digits, with gamma solved by mpmath's bracketing solver to full precision. This measures
what the generated double-precision code loses to cancellation (near alpha = 1, near
mechanical equivalence, at extreme M), not whether the formulas are right.
Tolerance (docs/THEORY.md, "Checks"): 1e-9 relative, with an absolute floor of 1e-12 times the largest of
|D0*|, |D*|, |D^T*| at that point, where a coefficient is itself near zero.
"""
from functools import lru_cache

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

import granseg
from derivations import closures, first_sonine, temperature_ratio
from derivations.symbols import M, STATE, alpha, alpha0, chi, chi0, gamma, omega, phi

DIGITS = 50
D = 3


@lru_cache(maxsize=None)
def _mp_functions(order: int):
    cl = closures.CLOSURES[D]
    if order == 1:
        c = first_sonine.coefficients(sp.Integer(D))
    else:
        from derivations import second_sonine
        c = second_sonine.coefficients(sp.Integer(D))
    lam = lambda args, e: sp.lambdify(args, e, modules="mpmath")  # noqa: E731
    return dict(
        closures=lam((phi, omega), [cl.chi, cl.dchi, cl.chi0, cl.dchi0, cl.dmu0]),
        residual=lam((gamma, M, omega, alpha, alpha0, chi, chi0), temperature_ratio.residual(sp.Integer(D))),
        gamma_min=lam((M, alpha0), temperature_ratio.gamma_min()),
        dgamma=lam((M, omega, alpha, alpha0, gamma, sp.Symbol("chi"), sp.Symbol("dchi", real=True),
                    chi0, sp.Symbol("dchi0", real=True)), temperature_ratio.dgamma_dphi(sp.Integer(D))),
        transport=lam(STATE, [c["D0_star"], c["DT_star"], c["D_star"]]),
    )


def _reference(order, Mv, wv, pv, av):
    f = _mp_functions(order)
    with mp.workdps(DIGITS):
        Mv, wv, pv, av = (mp.mpf(float(x)) for x in (Mv, wv, pv, av))
        ch, dch, ch0, dch0, dmu = f["closures"](pv, wv)
        lo = f["gamma_min"](Mv, av)
        hi = 2 * lo + 1
        F = lambda g: f["residual"](g, Mv, wv, av, av, ch, ch0)  # noqa: E731
        while F(hi) < 0:
            hi *= 2
        g = mp.findroot(F, (lo, hi), solver="anderson", tol=mp.mpf(10) ** (-DIGITS + 5))
        dg = f["dgamma"](Mv, wv, av, av, g, ch, dch, ch0, dch0)
        D0, DT, Dm = f["transport"](Mv, wv, pv, av, av, g, dg, ch, dch, ch0, dch0, dmu)
        return float(g), float(D0), float(Dm), float(DT)


def _points(n, seed=7):
    rng = np.random.default_rng(seed)
    Mv = 10 ** rng.uniform(-3, 3, n)
    wv = 10 ** rng.uniform(np.log10(0.2), 1, n)
    pv = rng.uniform(0, 0.6, n)
    av = 1 - 10 ** rng.uniform(-8, np.log10(0.95), n)  # dense near alpha = 1
    # Hard cases on purpose: exact elastic, exact and near mechanical equivalence.
    av[:50] = 1.0
    Mv[50:100], wv[50:100] = 1.0, 1.0
    Mv[100:150], wv[100:150] = 1 + 1e-7, 1 - 1e-7
    return Mv, wv, pv, av


# The closed-form orders; the Galerkin orders 3-6 are checked against 50-digit evaluation of
# their own expressions in tests/test_sonine_kernels.py.
@pytest.mark.parametrize("order", (1, 2))
def test_generated_kernels_match_50_digit_evaluation(order, record_property):
    n = 1000
    Mv, wv, pv, av = _points(n)
    c = granseg.coefficients(d=3, M=Mv, omega=wv, phi=pv, alpha=av, order=order)
    worst = {"gamma": 0.0, "D0_star": 0.0, "D_star": 0.0, "DT_star": 0.0}
    for i in range(n):
        ref = dict(zip(("gamma", "D0_star", "D_star", "DT_star"), _reference(order, Mv[i], wv[i], pv[i], av[i])))
        scale = max(abs(ref["D0_star"]), abs(ref["D_star"]), abs(ref["DT_star"]))
        for k, r in ref.items():
            got = float(getattr(c, k)[i])
            floor = 1e-12 * (scale if k != "gamma" else abs(r))
            err = abs(got - r)
            assert err <= 1e-9 * abs(r) + floor, (k, i, Mv[i], wv[i], pv[i], av[i], got, r)
            if abs(r) > 1e-3 * scale:
                worst[k] = max(worst[k], err / abs(r))
    record_property("worst_relative_error", worst)
    print(f"order {order}: worst relative error {worst}")
