"""Hard cases stay numerically stable: the corners of the admissible parameter box.

Every combination of the extreme mass ratio, size ratio, density and restitution that
granseg.parameters admits must give finite, physically signed results at every Sonine
order: gamma > 0, D0* > 0 (diffusion is dissipative), beta > 0 (mechanical stability).
References: the signs are those the paper states (beta and D0* positive, Sec. V); the
limits of the box are granseg.parameters.M_RANGE, OMEGA_RANGE, PHI_MAX.
"""
import itertools

import numpy as np
import pytest

import granseg
from granseg.parameters import M_RANGE, OMEGA_RANGE, PHI_MAX


@pytest.mark.parametrize("order", granseg.chain.orders(3))
def test_corners_of_the_parameter_box_are_finite_and_signed(order):
    M = [M_RANGE[0], 1e-3, 1.0, 1e3, M_RANGE[1]]
    omega = [OMEGA_RANGE[0], 0.2, 1.0, 10.0, OMEGA_RANGE[1]]
    phi = [0.0, 0.3, PHI_MAX[3] - 1e-3]
    alpha = [1e-3, 0.5, 1 - 1e-12, 1.0]
    P = np.array(list(itertools.product(M, omega, phi, alpha))).T
    c = granseg.coefficients(d=3, M=P[0], omega=P[1], phi=P[2], alpha=P[3], order=order)
    assert np.all(c.gamma > 0) and np.all(c.D0_star > 0) and np.all(c.beta > 0)
    for g in (0.0, -5.0, -np.inf):
        lam = granseg.thermal_diffusion_factor(d=3, M=P[0], omega=P[1], phi=P[2], alpha=P[3], order=order, gstar=g)
        assert np.all(np.isfinite(lam))


@pytest.mark.parametrize("name, value", [("M", 1e13), ("M", 1e-13), ("omega", 2e4), ("omega", 1e-5)])
def test_outside_the_box_is_a_named_error(name, value):
    kw = dict(M=1.0, omega=1.0, phi=0.1, alpha=0.9)
    kw[name] = value
    with pytest.raises(ValueError, match=rf"^{name} = .* outside the allowed range"):
        granseg.coefficients(**kw)
