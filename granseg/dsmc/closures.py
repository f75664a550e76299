"""Numerical contact values and Gaussian cooling rate the DSMC needs (no SymPy at run time).

The symbolic originals live in ``derivations/closures.py`` and
``derivations/cooling_rates.py``; these are the same formulas in plain floats:

    chi   spheres  Carnahan-Starling                          (7.2)
    chi0  spheres  Boublik / BMCSL in the tracer limit        (7.3)
    chi   disks    Henderson
    chi0  disks    Jenkins-Mancini in the tracer limit
    zeta*          Gaussian gas cooling rate                  (n5)
"""
from __future__ import annotations

from math import gamma as Gamma, pi, sqrt

#: Upper end (exclusive) of the admissible solid fraction (random close packing).
PHI_MAX = {3: 0.64, 2: 0.82}


def chi(d: int, phi: float) -> float:
    """Gas-gas contact value of the pair correlation function."""
    if d == 3:
        return (1.0 - 0.5 * phi) / (1.0 - phi) ** 3  # (7.2)
    return (1.0 - 7.0 / 16.0 * phi) / (1.0 - phi) ** 2  # Henderson


def chi0(d: int, phi: float, omega: float) -> float:
    """Intruder-gas contact value in the tracer limit."""
    w = omega / (1.0 + omega)
    if d == 3:  # (7.3)
        return (1.0 / (1.0 - phi) + 3.0 * w * phi / (1.0 - phi) ** 2
                + 2.0 * w**2 * phi**2 / (1.0 - phi) ** 3)
    return 1.0 / (1.0 - phi) + 9.0 / 8.0 * w * phi / (1.0 - phi) ** 2  # Jenkins-Mancini


def solid_angle_factor(d: int) -> float:
    """B_d = int dsigma Theta(s.g) (s.g) = pi^((d-1)/2)/Gamma((d+1)/2): pi (d=3), 2 (d=2)."""
    return pi ** ((d - 1) / 2) / Gamma((d + 1) / 2)


def zeta_star_gaussian(d: int, chi_: float, alpha: float) -> float:
    """zeta* = sqrt(2) pi^((d-1)/2)/(d Gamma(d/2)) chi (1 - alpha^2)   (n5)."""
    return sqrt(2.0) * pi ** ((d - 1) / 2) / (d * Gamma(d / 2)) * chi_ * (1.0 - alpha**2)


def zeta0_star_gaussian(d: int, chi0_: float, M: float, omega: float, alpha0: float,
                        gamma: float) -> float:
    """zeta0*(gamma), the intruder's Gaussian cooling rate   (n6)."""
    pref = (pi ** ((d - 1) / 2) / (d * Gamma(d / 2)) * ((1 + omega) / 2) ** (d - 1)
            * chi0_ / (1 + M) * sqrt((M + gamma) / M) * (1 + alpha0))
    return 4.0 * pref * (1.0 - (M + gamma) / (2.0 * gamma * (1.0 + M)) * (1.0 + alpha0))


def gamma_gaussian(d: int, chi_: float, chi0_: float, M: float, omega: float,
                   alpha: float, alpha0: float) -> float:
    """Root of gamma zeta0*(gamma) = M zeta*  (n4.1); used only as the intruders' initial T0."""
    from scipy.optimize import brentq

    zs = zeta_star_gaussian(d, chi_, alpha)
    f = lambda g: g * zeta0_star_gaussian(d, chi0_, M, omega, alpha0, g) - M * zs  # noqa: E731
    lo, hi = 1e-6, 1e6
    if f(lo) * f(hi) > 0:  # alpha = alpha0 = 1: every gamma with zeta0 = 0, i.e. gamma = 1
        return 1.0
    return brentq(f, lo, hi, xtol=1e-14, rtol=1e-14)
