"""DSMC against theory: gamma (n4.1), zeta* (n5), D0* vs the first Sonine (n2), (n4).

The theory values are computed here independently (brentq on (n4.1)), not by granseg.
"""
import math

import pytest
from scipy.optimize import brentq

from granseg.dsmc import simulate

OMEGA, PHI = 2.0, 0.2


def chis(phi, omega):
    chi = (1 - phi / 2) / (1 - phi) ** 3  # (7.2)
    w = omega / (1 + omega)
    chi0 = 1 / (1 - phi) + 3 * w * phi / (1 - phi) ** 2 + 2 * w * w * phi**2 / (1 - phi) ** 3
    return chi, chi0  # (7.3)


def first_sonine(M, omega, phi, alpha, alpha0):
    """(gamma, D0*[1]) for d = 3: gamma from gamma zeta0*(gamma) = M zeta* (n4.1) with
    (n5), (n6); D0*[1] = gamma/nu_D* (n2), (n4)."""
    chi, chi0 = chis(phi, omega)
    c = math.pi / (3 * math.gamma(1.5))  # pi^((d-1)/2)/(d Gamma(d/2))
    zeta = math.sqrt(2) * c * chi * (1 - alpha**2)
    pref = lambda g: c * ((1 + omega) / 2) ** 2 * chi0 / (1 + M) * math.sqrt((M + g) / M) * (1 + alpha0)  # noqa: E731
    zeta0 = lambda g: 4 * pref(g) * (1 - (M + g) / (2 * g * (1 + M)) * (1 + alpha0))  # noqa: E731
    g = 1.0 if alpha == alpha0 == 1 else brentq(lambda g: g * zeta0(g) - M * zeta, 1e-4, 1e4)
    return g, g / (2 * pref(g))


@pytest.mark.parametrize("M", [0.125, 2.0])
def test_temperature_ratio_matches_n4_1(M):
    """gamma from DSMC vs the Gaussian theory (n4.1) at the paper's point alpha = 0.7.

    Allowance: 3 standard errors plus 1.5 %. The theory replaces both distributions by
    Maxwellians; the leading non-Gaussian corrections shift zeta* by 3 a2/16 and zeta0*
    by terms of the same order in a2 and in the intruder's a2,0. For the white-noise
    thermostat |a2| <~ 0.03 down to alpha = 0.5 (van Noije & Ernst; measured here, and
    checked below), so gamma moves by well under 1.5 %.
    """
    alpha = 0.7
    res = simulate({"system": {"d": 3, "M": M, "omega": OMEGA, "phi": PHI, "alpha": alpha},
                    "budget": {"particles": 10000, "intruders": 10000, "duration": 15.0,
                               "equilibration": 2.0, "sample_every": 0.25, "seed": 11}},
                   progress=False)
    g_th, _ = first_sonine(M, OMEGA, PHI, alpha, alpha)
    assert abs(res.a2) < 0.03 and abs(res.a2_intruder) < 0.03
    assert abs(res.gamma - g_th) < 3 * res.gamma_err + 0.015 * g_th, (res.gamma, g_th)
    assert res.gamma_err < 0.005 * res.gamma  # the estimator is actually precise


@pytest.mark.parametrize("d", [2, 3])
def test_cooling_rate_matches_n5_with_the_a2_correction(d):
    """The measured collisional energy loss gives zeta*; theory: (n5) times (1 + 3 a2/16)
    (first Sonine correction of the Gaussian cooling rate, van Noije & Ernst 1998). This
    checks the sampling of sigma ~ Theta(s.g)(s.g): zeta weights <(s.g)^2 |g|>."""
    alpha, phi = 0.6, 0.25
    res = simulate({"system": {"d": d, "phi": phi, "alpha": alpha},
                    "observables": {"gamma": False},
                    "budget": {"particles": 20000, "intruders": 0, "duration": 10.0,
                               "equilibration": 1.0, "seed": 5}}, progress=False)
    chi = (1 - phi / 2) / (1 - phi) ** 3 if d == 3 else (1 - 7 * phi / 16) / (1 - phi) ** 2
    z_gauss = math.sqrt(2) * math.pi ** ((d - 1) / 2) / (d * math.gamma(d / 2)) * chi * (1 - alpha**2)
    assert abs(res.zeta_star_gaussian / z_gauss - 1) < 1e-12
    z_th = z_gauss * (1 + 3 * res.a2 / 16)
    # 3 standard errors; a2^2 terms ~ 1e-4 are neglected
    assert abs(res.zeta_star - z_th) < 3 * res.zeta_star_err + 5e-4 * z_th, (res.zeta_star, z_th)
    # steady state: the thermostat's target is reached up to O(a2)
    assert abs(res.T / 0.5 - 1) < 0.02


@pytest.mark.parametrize("d, phi", [(3, PHI), (2, 0.3)])
def test_elastic_D0_is_a_few_percent_above_first_sonine(d, phi):
    """alpha = 1, M = omega = 1: self-diffusion in a dense hard-sphere (disk) gas. The Sonine
    series for self-diffusion converges from below: for spheres the second Chapman-Cowling
    approximation is 59/58 = 1.017 times the first and the converged value ~1.02 (disks:
    similar, ~1.02-1.03). Accept D0*/D0*[1] in [1 - 3 s, 1.04 + 3 s] with s the relative
    standard error. D0*[1] = gamma/nu_D* (n2) with gamma = 1 and nu_D* of (n4)."""
    res = simulate({"system": {"d": d, "M": 1.0, "omega": 1.0, "phi": phi, "alpha": 1.0},
                    "observables": {"D0": True, "msd_segment": 5.0, "msd_fit_from": 2.0},
                    "budget": {"particles": 5000, "intruders": 10000, "duration": 80.0,
                               "equilibration": 1.0, "sample_every": 0.25, "seed": 7}},
                   progress=False)
    if d == 3:
        chi0 = chis(phi, 1.0)[1]
    else:  # Jenkins-Mancini, tracer limit
        chi0 = 1 / (1 - phi) + 9 / 8 * 0.5 * phi / (1 - phi) ** 2
    nu_D = 2 * math.pi ** ((d - 1) / 2) / (d * math.gamma(d / 2)) * chi0 / 2 * math.sqrt(2) * 2
    ratio = res.D0_star * nu_D
    s = res.D0_star_err / res.D0_star
    assert s < 0.01
    assert 1 - 3 * s <= ratio <= 1.04 + 3 * s, (ratio, s)
