"""The thermal diffusion factor Lambda and the BNE/RBNE criterion.

Lambda = [beta D^T* - (p* + g*)(D0* + D*)] / (beta D0*)                           (4)
Lambda > 0: the intruder rises relative to the gas (BNE for a larger intruder);
Lambda < 0: it sinks (RBNE). Lambda = 0 is the transition criterion (7).

For |g*| -> infinity Lambda grows like |g*|; we return lim Lambda/|g*| =
(D0* + D*)/(beta D0*), which has the sign of Lambda (g* < 0), so that (7) reduces to
D0* + D* = 0.
"""
from __future__ import annotations

import sympy as sp

D0, D, DT, p, b, g = sp.symbols("D0_star D_star DT_star p_star beta gstar", real=True)


def thermal_diffusion_factor() -> sp.Expr:
    """Lambda in terms of (p*, beta, D0*, D*, D^T*, g*)                               (4)"""
    return (b * DT - (p + g) * (D0 + D)) / (b * D0)


def strong_gravity_limit() -> sp.Expr:
    """lim_{g* -> -inf} Lambda/|g*| = (D0* + D*)/(beta D0*)."""
    return sp.limit(thermal_diffusion_factor() / (-g), g, -sp.oo)
