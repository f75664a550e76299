"""Hydrostatic pressure of the gas and its density derivative.

(n1) as printed, p = nT[1 + 2^(d-2) chi phi (1 + alpha], has an unbalanced parenthesis;
the closing one belongs after alpha (see ERRATA.md, E1). beta = d(phi p*)/d phi enters
(2.2), (4) and (7).
"""
from __future__ import annotations

import sympy as sp

from .symbols import alpha, chi, d, dchi, phi


def pressure(d_: sp.Expr = d) -> sp.Expr:
    """p* = p/(nT) = 1 + 2^(d-2) chi phi (1 + alpha)                              (n1)"""
    return 1 + 2 ** (d_ - 2) * chi * phi * (1 + alpha)


def beta(d_: sp.Expr = d) -> sp.Expr:
    """beta = d(phi p*)/d phi, with chi = chi(phi) so that d chi/d phi = dchi.      (2.2)"""
    chi_of_phi = sp.Function("chi_of_phi")(phi)
    expr = sp.diff(phi * pressure(d_).subs(chi, chi_of_phi), phi)
    return sp.expand(expr.subs(sp.Derivative(chi_of_phi, phi), dchi).subs(chi_of_phi, chi))
