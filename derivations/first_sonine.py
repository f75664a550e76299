"""First Sonine approximation to the diffusion coefficients D0*, D^T*, D*.

nu_D*   (n4)  the intruder-gas momentum-transfer frequency (= nu_1* of appendix A)
D0*[1]  (n2)  = gamma / nu_D*
D^T*[1] (n3)  = [gamma - M p* + (1+omega)^d/2 M/(1+M) chi0 phi (1+alpha0)] / nu_D*
              (the factor phi is missing in print: ERRATA.md, E2)
D*[1]   (5)   = [phi dgamma - M beta + (gamma+M)/(2(1+M)) phi d(mu0/T)/dphi (1+alpha0)] / nu_D*

All are expressions in the shared state symbols (derivations.symbols.STATE); the
dgamma=False variant of the paper's Ref. [G08] is the same expression with dgamma = 0.
"""
from __future__ import annotations

import sympy as sp

from .cooling_rates import intruder_collision_prefactor
from .equation_of_state import beta, pressure
from .symbols import M, alpha0, chi0, d, dgamma, dmu0, gamma, omega, phi


def nu_D_star(d_: sp.Expr = d) -> sp.Expr:
    """nu_D* = 2 pi^((d-1)/2)/(d Gamma(d/2)) ((1+omega)/2)^(d-1) chi0/(1+M) sqrt((M+gamma)/M) (1+alpha0)   (n4)"""
    return 2 * intruder_collision_prefactor(d_)


def X1_star(d_: sp.Expr = d) -> sp.Expr:
    """X1* = -(M p* - gamma) + (1+omega)^d/2 M0 chi0 phi (1+alpha0), M0 = M/(1+M)     (a4)"""
    return -(M * pressure(d_) - gamma) + (1 + omega) ** d_ / 2 * M / (1 + M) * chi0 * phi * (1 + alpha0)


def Y1_star(d_: sp.Expr = d) -> sp.Expr:
    """Y1* = phi dgamma - M beta + (gamma+M)/(2(1+M)) phi d(mu0/T)/dphi (1+alpha0)   (a6)"""
    return phi * dgamma - M * beta(d_) + (gamma + M) / (2 * (1 + M)) * dmu0 * (1 + alpha0)


def coefficients(d_: sp.Expr = d) -> dict[str, sp.Expr]:
    """{'D0_star', 'DT_star', 'D_star'} in the first Sonine approximation (n2), (n3), (5)."""
    nu = nu_D_star(d_)
    return {
        "D0_star": gamma / nu,        # (n2)
        "DT_star": X1_star(d_) / nu,  # (n3) with the factor phi restored (E2)
        "D_star": Y1_star(d_) / nu,   # (5)
    }
