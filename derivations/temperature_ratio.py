"""The temperature ratio gamma = T0/T and its density derivative.

With the same stochastic acceleration for both species the steady state requires
gamma zeta0* = M zeta*                                                           (n4.1)
We write it as the residual F(gamma) = gamma zeta0*(gamma) - M zeta* = 0. For gamma
above gamma_min = M(1+alpha0)/(1+2M-alpha0) (where the bracket of (n6) vanishes) F is
increasing and convex, so it has exactly one admissible root: the runtime solver
(``solve_gamma`` of the generated modules, tools/templates/dimension_module.py.j2) brackets it and runs a monotone Newton iteration from the
right, using the residual and its gamma-derivative emitted from here.

d gamma/d phi follows by implicit differentiation of F(gamma(phi), chi(phi), chi0(phi)) = 0
(n7); SymPy derives it here and tests/test_limits.py checks it against the printed (n7).
"""
from __future__ import annotations

import sympy as sp

from .cooling_rates import zeta0_star, zeta_star
from .symbols import M, alpha0, chi, chi0, d, dchi, dchi0, gamma


def residual(d_: sp.Expr = d) -> sp.Expr:
    """F = gamma zeta0*(gamma) - M zeta*                                            (n4.1)"""
    return gamma * zeta0_star(d_) - M * zeta_star(d_)


def residual_dgamma(d_: sp.Expr = d) -> sp.Expr:
    """dF/d gamma, for the Newton step."""
    return sp.diff(residual(d_), gamma)


def gamma_min() -> sp.Expr:
    """Zero of the bracket of (n6): gamma zeta0* vanishes there and is increasing above."""
    root = sp.solve(sp.Eq(2 * gamma * (1 + M) - (M + gamma) * (1 + alpha0), 0), gamma)
    (g,) = root
    return sp.simplify(g)


def cubic(d_: sp.Expr = d) -> tuple[sp.Expr, sp.Expr]:
    """(p, q) with (n4.1) equivalent to s³ + p s + q = 0, s = sqrt(M + gamma) > 0.

    With gamma = s² - M the factor sqrt(M + gamma) of (n6) becomes s and F is a depressed
    cubic in s times a positive factor (derived here, and checked: a residual of any other
    form raises). p < 0, q <= 0, so the cubic has exactly one positive root, its largest
    (s³ + p s + q is negative on (0, sqrt(-p/3)] and convex beyond): the runtime solver's
    closed-form start (Viète's trigonometric / hyperbolic form), polished by Newton on F."""
    s = sp.Symbol("s", positive=True)
    num, _den = sp.fraction(sp.together(sp.simplify(residual(d_).subs(gamma, s**2 - M))))
    poly = sp.Poly(sp.expand(num), s)
    c3, c2, c1, c0 = (poly.all_coeffs() + [0] * 4)[:4] if poly.degree() == 3 else (None,) * 4
    if c3 is None or c2 != 0:
        raise ValueError(f"(n4.1) is not a depressed cubic in sqrt(M + gamma) for d = {d_}")
    return sp.factor(c1 / c3), sp.factor(c0 / c3)


def dgamma_dphi(d_: sp.Expr = d) -> sp.Expr:
    """d gamma/d phi by implicit differentiation of (n4.1)                         (n7)

    F(gamma(phi), chi(phi), chi0(phi)) = 0 for all phi, so by the chain rule
    gamma' = -(F_chi chi' + F_chi0 chi0') / F_gamma. ``limits`` checks this equals
    the printed (n7) identically.
    """
    F = residual(d_)
    return -(sp.diff(F, chi) * dchi + sp.diff(F, chi0) * dchi0) / sp.diff(F, gamma)


def dgamma_dphi_printed(d_: sp.Expr = d) -> sp.Expr:
    """(n7) as printed: [M zeta*_chi chi' - gamma zeta0*_chi0 chi0'] / [zeta0* + gamma d zeta0*/d gamma]."""
    z, z0 = zeta_star(d_), zeta0_star(d_)
    num = M * sp.diff(z, chi) * dchi - gamma * sp.diff(z0, chi0) * dchi0
    return num / (z0 + gamma * sp.diff(z0, gamma))
