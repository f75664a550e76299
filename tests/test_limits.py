"""Symbolic limit checks of the first-Sonine theory (docs/THEORY.md, checks 1, 2 and 4).

References: the identities themselves are the paper's own consistency checks
(mechanically equivalent particles: gamma = 1, D^T* = 0, D0* = -D*; dilute first Sonine:
criterion (7) reduces to g*(gamma - M) = 0, eq. (7.1)) and the printed (n7).
"""
import sympy as sp

from derivations import closures, equation_of_state as eos, first_sonine as fs
from derivations import temperature_ratio as tr, thermal_diffusion_factor as tdf
from derivations.cooling_rates import zeta0_star, zeta_star
from derivations.symbols import (
    M, alpha, alpha0, chi, chi0, d, dchi, dchi0, dgamma, dmu0, gamma, gstar, omega, phi,
)

HS = closures.HARD_SPHERES


def _criterion(coeffs, d_):
    """beta D^T* - (p* + g*)(D0* + D*): zero on the BNE/RBNE boundary (7)."""
    return eos.beta(d_) * coeffs["DT_star"] - (eos.pressure(d_) + gstar) * (coeffs["D0_star"] + coeffs["D_star"])


def _mechanically_equivalent(expr, d_=3):
    """Substitute M = omega = 1, alpha0 = alpha, gamma = 1 and the hard-sphere closures."""
    sub = {M: 1, omega: 1, alpha0: alpha, gamma: 1}
    return expr.subs(dgamma, tr.dgamma_dphi(d_)).subs(sub).subs({
        chi0: HS.chi0.subs(omega, 1), dchi0: HS.dchi0.subs(omega, 1), dmu0: HS.dmu0.subs(omega, 1),
        chi: HS.chi, dchi: HS.dchi,
    })


def test_gamma_is_one_for_mechanically_equivalent_particles():
    # gamma = 1 solves (n4.1) for every phi, alpha and every d.
    res = tr.residual(d).subs({M: 1, omega: 1, alpha0: alpha, gamma: 1, chi0: chi})
    assert sp.simplify(res) == 0


def test_implicit_derivative_equals_printed_n7():
    assert sp.simplify(tr.dgamma_dphi(d) - tr.dgamma_dphi_printed(d)) == 0


def test_mechanically_equivalent_first_sonine():
    c = fs.coefficients(3)
    assert sp.simplify(_mechanically_equivalent(c["DT_star"])) == 0
    assert sp.simplify(_mechanically_equivalent(c["D0_star"] + c["D_star"])) == 0
    # ... and therefore Lambda = 0 for every g*, phi, alpha (no segregation).
    assert sp.simplify(_mechanically_equivalent(_criterion(c, 3))) == 0


def test_dgamma_vanishes_for_mechanically_equivalent_particles():
    assert sp.simplify(_mechanically_equivalent(tr.dgamma_dphi(3))) == 0


def test_dilute_criterion_reduces_to_7_1():
    # phi = 0: p* = beta = 1 and phi d(mu0/T)/dphi = 0 (the closure (7.4) is analytic at
    # phi = 0, checked below); (7) must reduce to g*(gamma - M) = 0 for every d.
    assert HS.dmu0.subs(phi, 0) == 0
    c = fs.coefficients(d)
    crit = _criterion(c, d).subs({phi: 0, dmu0: 0}) * fs.nu_D_star(d)
    assert sp.simplify(crit - (-gstar * (gamma - M))) == 0


def test_printed_n3_fails_the_dilute_criterion():
    # Erratum E2: (n3) as printed lacks phi in its collisional term; (7.1) then fails.
    nu = fs.nu_D_star(d)
    printed = (gamma - M * eos.pressure(d)) / nu + (1 + omega) ** d / (2 * nu) * M / (1 + M) * chi0 * (1 + alpha0)
    c = dict(fs.coefficients(d), DT_star=printed)
    crit = _criterion(c, d).subs({phi: 0, dmu0: 0}) * nu
    assert sp.simplify(crit - (-gstar * (gamma - M))) != 0


def test_first_sonine_D0_matches_nu_D():
    # (n2): D0*[1] = gamma/nu_D*, nu_D* = zeta0*-prefactor / 2 (n4 vs n6).
    ratio = sp.simplify(zeta0_star(d) / fs.nu_D_star(d))
    assert sp.simplify(ratio - 2 * (1 - (M + gamma) / (2 * gamma * (1 + M)) * (1 + alpha0))) == 0


def test_strong_gravity_limit_is_D0_plus_D_over_beta_D0():
    assert sp.simplify(tdf.strong_gravity_limit() - (tdf.D0 + tdf.D) / (tdf.b * tdf.D0)) == 0


def test_elastic_cooling_rates_vanish():
    assert zeta_star(d).subs(alpha, 1) == 0
    # Elastic intruder at equipartition: zeta0* = 0 at gamma = 1 for any M (detailed balance).
    assert sp.simplify(zeta0_star(d).subs({alpha0: 1, gamma: 1})) == 0


def test_gibbs_duhem_of_the_closure():
    # At omega = 1 the intruder is a gas particle: phi d(mu/T)/dphi = d(phi p*_elastic)/dphi - 1,
    # the Gibbs-Duhem relation of the Carnahan-Starling gas (what makes D0* = -D* hold).
    p_el = 1 + 4 * HS.chi * phi
    assert sp.simplify(HS.dmu0.subs(omega, 1) - (sp.diff(phi * p_el, phi) - 1)) == 0
