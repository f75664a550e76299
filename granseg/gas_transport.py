"""Theory numbers of the gas that the simulator compares with or builds on, written once.

The contact distance sigma12 and the mass ratio mu of an intruder-gas pair, the closures
chi (7.2), chi0 (7.3), phi d(mu0/T)/dphi (7.4) by name (from the generated kernels), the
intruder-gas contact coupling K of the excess chemical potential, and the elastic Enskog
thermal conductivity of hard spheres (Chapman & Cowling 16.52) split into its kinetic and
collisional parts. tests/reference/chapman_cowling.py checks them independently
(tests/test_gas_transport.py). No SymPy: this is run-time code.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from . import chain

#: Dilute hard-sphere conductivity, first Sonine, (75/64) sqrt(1/pi) (units k/sigma^2
#: sqrt(kT/m)), and the ratio of the converged to the first Sonine value (Chapman & Cowling
#: 10.21: 1.025; 1.02513 converged): docs/DSMC.md, "Enskog slab", check 3.
KAPPA0_FIRST = 75.0 / (64.0 * math.sqrt(math.pi))
KAPPA_SONINE = 1.0252


class Closures(NamedTuple):
    """The generated closures at one (phi, omega), by name."""

    chi: float    # gas-gas contact value (7.2)
    dchi: float   # d chi/d phi
    chi0: float   # intruder-gas contact value, tracer limit (7.3)
    dchi0: float  # d chi0/d phi
    dmu0: float   # phi d(mu0/T)/d phi (7.4)


def closures(d: int, phi: float, omega: float) -> Closures:
    """chi, chi0, their phi-derivatives and phi d(mu0/T)/dphi of the generated kernels."""
    return Closures(*chain.kernels(d).closures(float(phi), float(omega)))


def contact_distance(omega: float) -> float:
    """sigma12/sigma = (1 + omega)/2, omega = sigma0/sigma."""
    return 0.5 * (1.0 + omega)


def mass_ratio(M: float) -> float:
    """mu = m/(m + m0) = 1/(1 + M), M = m0/m: the gas particle's share of a pair's mass."""
    return 1.0 / (1.0 + M)


def contact_coupling(d: int, phi: float, omega: float) -> float:
    """K = Omega_d sigma12^d n/d = 2^d phi ((1 + omega)/2)^d: the weight of the intruder-gas
    contact term in the tracer's excess chemical potential, phi d(mu0/T)/dphi =
    K (chi0 + c phi dchi0/dphi) (docs/DSMC.md, "Enskog slab")."""
    return 2.0 ** d * phi * ((1.0 + omega) / 2.0) ** d


def contact_transfer(d: int, phi: float, omega: float, c: float) -> float:
    """X(c) = 2^d phi ((1 + omega)/2)^d [chi0 + c phi dchi0/dphi]: the coefficient of
    grad ln n in the equilibrium force on a tracer whose chi0 is read at the fraction c of
    sigma12 from its centre (the generated ``contact_transfer``, docs/THEORY.md section 6).
    At equilibrium in a static field on the gas only, d ln n0/d ln n = -X(c)."""
    cl = closures(d, phi, omega)
    return float(chain.kernels(d).contact_transfer(float(phi), float(omega), cl.chi0,
                                                   cl.dchi0, float(c)))


def consistent_contact(d: int, phi: float, omega: float) -> float:
    """c*(phi, omega) with X(c*) = phi d(mu0/T)/dphi (7.4): where chi0 must be read for the
    Enskog-Lorentz equation to be the revised one (the generated ``consistent_contact``;
    1/2 at omega = 1, 0.696 at omega = 2, phi = 0.1 for spheres). phi > 0."""
    cl = closures(d, phi, omega)
    return float(chain.kernels(d).consistent_contact(float(phi), float(omega), cl.chi0,
                                                     cl.dchi0, cl.dmu0))


def enskog_conductivity_parts(phi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(kinetic, collisional) parts of the elastic Enskog conductivity of hard spheres,
    kappa/sqrt(T) in units k/sigma^2 sqrt(k/m), at the solid fractions phi:

        kinetic      kappa0 K (1 + 3/5 y)/chi
        collisional  kappa0 [K 3/5 y (1 + 3/5 y) + 32/(25 pi) y^2]/chi,   y = 4 phi chi,

    kappa0 = KAPPA0_FIRST, K = KAPPA_SONINE, chi (7.2). (1 + 3/5 y)/chi is the kinetic part
    (the Enskog source of f^(1) is the Boltzmann one times 1 + 3/5 y, its collision operator
    chi times the Boltzmann one), 3/5 y (1 + 3/5 y)/chi the collisional transfer carried by
    f^(1); both depend on f^(1) only through its first Sonine coefficient, so both take the
    dilute higher-Sonine factor K exactly. The last term is the transfer carried by the
    local Maxwellian, free of any Sonine truncation. d = 3."""
    ph = np.asarray(phi, float)
    chi = np.array([closures(3, x, 1.0).chi for x in ph.ravel()]).reshape(ph.shape)
    y = 4.0 * ph * chi
    kinetic = KAPPA0_FIRST * KAPPA_SONINE * (1.0 + 0.6 * y) / chi
    collisional = KAPPA0_FIRST * (KAPPA_SONINE * 0.6 * y * (1.0 + 0.6 * y)
                                  + 32.0 / (25.0 * math.pi) * y ** 2) / chi
    return kinetic, collisional


def enskog_conductivity(phi: np.ndarray) -> np.ndarray:
    """The sum of `enskog_conductivity_parts`: Chapman & Cowling 16.52,
    kappa = K kappa0 [1 + 6/5 y + 0.7575 y^2]/chi (0.7575 = 9/25 + 32/(25 pi K)).

    Exact Enskog theory (up to K's 2e-5) at first order in the gradients. A Fourier flow at
    lambda |d ln T/dz| = eps carries a flux of relative order eps^2 below it: 0.6 % (dilute)
    and 1.2 % (phi = 0.1) at eps = 0.075 (docs/findings/F16.md)."""
    kinetic, collisional = enskog_conductivity_parts(phi)
    return kinetic + collisional
