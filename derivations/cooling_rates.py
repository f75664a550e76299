"""Cooling rates of the gas and of the intruder in the Gaussian approximation.

zeta*  (n5): the gas's reduced cooling rate, zeta/nu with nu = n sigma^(d-1) sqrt(2T/m).
zeta0* (n6): the intruder's, as a function of the temperature ratio gamma = T0/T.
Both are also derived from the collision integrals in ``collision_integrals`` (the
energy moment of the same machinery) and checked equal to these printed forms.
"""
from __future__ import annotations

import sympy as sp

from .symbols import M, alpha, alpha0, chi, chi0, d, gamma, omega, sphere_prefactor


def zeta_star(d_: sp.Expr = d) -> sp.Expr:
    """zeta* = sqrt(2) pi^((d-1)/2) / (d Gamma(d/2)) chi (1 - alpha^2)           (n5)"""
    return sp.sqrt(2) * sphere_prefactor(d_) / d_ * chi * (1 - alpha**2)


def intruder_collision_prefactor(d_: sp.Expr = d) -> sp.Expr:
    """pi^((d-1)/2)/(d Gamma(d/2)) ((1+omega)/2)^(d-1) chi0/(1+M) ((M+gamma)/M)^(1/2) (1+alpha0).

    The common factor of nu_D* (n4) (times 2) and zeta0* (n6) (times 4).
    """
    return (
        sphere_prefactor(d_) / d_ * ((1 + omega) / 2) ** (d_ - 1) * chi0 / (1 + M)
        * sp.sqrt((M + gamma) / M) * (1 + alpha0)
    )


def zeta0_star(d_: sp.Expr = d) -> sp.Expr:
    """zeta0* = 4 [prefactor] [1 - (M+gamma)(1+alpha0)/(2 gamma (1+M))]              (n6)"""
    return 4 * intruder_collision_prefactor(d_) * (
        1 - (M + gamma) / (2 * gamma * (1 + M)) * (1 + alpha0)
    )
