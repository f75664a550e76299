"""The temperature-ratio solver and the generated d gamma/d phi.

References: gamma is checked against an independent implementation of (n4.1) written
here from the printed (n5), (n6) and solved by scipy's brentq; d gamma/d phi (generated
from the implicit differentiation (n7)) against a central finite difference of the
solver itself, on GRID below (mass ratios 1e-3..1e3, phi up to 0.6, alpha down to 0.05).
"""
import itertools
import math

import numpy as np
import pytest
from scipy.optimize import brentq

import granseg
from granseg import chain

GRID = dict(
    M=np.logspace(-3, 3, 13),
    omega=np.array([0.2, 0.5, 1.0, 2.0, 5.0, 10.0]),
    phi=np.array([0.0, 0.1, 0.3, 0.45, 0.6]),
    alpha=np.array([0.05, 0.3, 0.6, 0.9, 1.0]),
)


def _points():
    return np.array(list(itertools.product(*GRID.values()))).T


def _gamma_reference(M, omega, phi, alpha, alpha0, d=3):
    """(n4.1) from the printed (n5), (n6) with (7.2), (7.3); brentq on [gamma_min, big]."""
    chi = (1 - phi / 2) / (1 - phi) ** 3
    chi0 = 1 / (1 - phi) + 3 * omega / (1 + omega) * phi / (1 - phi) ** 2 \
        + 2 * omega**2 / (1 + omega) ** 2 * phi**2 / (1 - phi) ** 3
    pref = math.pi ** ((d - 1) / 2) / (d * math.gamma(d / 2))
    zeta = math.sqrt(2) * pref * chi * (1 - alpha**2)

    def F(g):
        z0 = 4 * pref * ((1 + omega) / 2) ** (d - 1) * chi0 / (1 + M) * math.sqrt((M + g) / M) \
            * (1 + alpha0) * (1 - (M + g) / (2 * g * (1 + M)) * (1 + alpha0))
        return g * z0 - M * zeta

    lo = M * (1 + alpha0) / (1 + 2 * M - alpha0)
    hi = 2 * lo + 1
    while F(hi) < 0:
        hi *= 2
    return brentq(F, lo, hi, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=500)


def test_gamma_matches_independent_brentq():
    M, omega, phi, alpha = _points()
    c = granseg.coefficients(M=M, omega=omega, phi=phi, alpha=alpha)
    rng = np.random.default_rng(2)
    for i in rng.choice(M.size, 400, replace=False):
        ref = _gamma_reference(M[i], omega[i], phi[i], alpha[i], alpha[i])
        assert c.gamma[i] == pytest.approx(ref, rel=1e-12)


def test_gamma_solver_iterations_are_bounded():
    M, omega, phi, alpha = _points()
    p = granseg.parameters.prepare(3, M, omega, phi, alpha)
    its = chain.run(p, 1)["iterations"]
    # Bracket doubling is logarithmic in gamma/gamma_min and Newton from the right is
    # quadratic: a few dozen at the very most, far below the cap of 200.
    assert its.max() <= 40, its.max()


def _dgamma_fd(M, omega, phi, alpha, h):
    mod = chain.kernels(3)

    def gamma_at(x):
        chi, _, chi0, _, _ = mod.closures(x, omega)
        return mod.solve_gamma(M, omega, alpha, alpha, chi, chi0)[0]

    # 4th-order central difference; the closures are analytic at phi = 0, so phi - 2h < 0 is fine.
    return (-gamma_at(phi + 2 * h) + 8 * gamma_at(phi + h) - 8 * gamma_at(phi - h) + gamma_at(phi - 2 * h)) / (12 * h)


def test_dgamma_dphi_matches_finite_difference():
    M, omega, phi, alpha = _points()
    c = granseg.coefficients(M=M, omega=omega, phi=phi, alpha=alpha)
    worst_rel = 0.0
    for i in range(M.size):
        h = 1e-3 * (1 - phi[i])
        fd = _dgamma_fd(M[i], omega[i], phi[i], alpha[i], h)
        exact = c.dgamma_dphi[i]
        # 1e-7 relative, plus the round-off floor of the difference quotient: gamma is
        # solved to ~1e-13 relative, so the quotient carries ~1e-12 gamma/h of noise. The
        # floor matters only where d gamma/d phi is itself ~0 (alpha = 1, or omega = 1
        # where gamma depends on phi only through chi0/chi = 1).
        assert abs(fd - exact) <= 1e-7 * abs(exact) + 1e-12 * c.gamma[i] / h, (i, fd, exact)
        if abs(exact) > 1e-6 * c.gamma[i]:
            worst_rel = max(worst_rel, abs(fd - exact) / abs(exact))
    assert worst_rel < 1e-7, worst_rel


def test_gamma_limits():
    # Elastic: gamma = 1 for any M, omega, phi (equipartition).
    c = granseg.coefficients(M=np.logspace(-3, 3, 7), omega=2.0, phi=0.3, alpha=1.0)
    np.testing.assert_allclose(c.gamma, 1.0, rtol=1e-13)
    # Heavier species hotter (fign2, BT02): gamma > 1 for M > 1, gamma < 1 for M < 1.
    heavy = granseg.coefficients(M=2.0, omega=2.0, phi=0.2, alpha=np.linspace(0.3, 0.95, 5))
    light = granseg.coefficients(M=0.125, omega=2.0, phi=0.2, alpha=np.linspace(0.3, 0.95, 5))
    assert np.all(heavy.gamma > 1) and np.all(light.gamma < 1)
