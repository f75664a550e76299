"""The two kinetic equations for the intruder (derivations/contact_rule.py): the standard
Enskog equation (chi0 read at the midpoint of the centres) and the revised one (the
paper's, through the chemical potential (7.4)). Each test names the source of its reference.
"""
import math

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import brentq

from derivations import closures, contact_rule as cr, first_sonine, higher_sonine as hs
from derivations import second_sonine as ss
from derivations.symbols import (
    M, STATE, alpha, alpha0, chi, chi0, contact, d, dchi, dchi0, dgamma, dmu0, gamma, omega, phi,
)

D3, D2 = sp.Integer(3), sp.Integer(2)


# --------------------------------------------------------------------------------------
# The derivation (K2)-(K8)
# --------------------------------------------------------------------------------------
def test_density_factor_is_the_product_rule():
    """(K2)-(K3): d/d eps [chi0(n(z + c eps)) n(z + eps)] = n' [chi0 + c phi chi0'] (by hand)."""
    assert sp.expand(cr.density_factor() - (chi0 + contact * phi * dchi0)) == 0


@pytest.mark.parametrize("d_", [D3, D2, d], ids=str)
def test_slot_value_of_the_contact_rule(d_):
    """(K6): X(c) = 2^d phi ((1+omega)/2)^d [chi0 + c phi chi0'] (the closed form written in
    the module docstring; d = 3: (4 pi/3) n sigma12^3 [...], with 4 pi n sigma^3/3 = 8 phi)."""
    want = 2**d_ * phi * ((1 + omega) / 2) ** d_ * (chi0 + contact * phi * dchi0)
    assert sp.simplify(cr.transfer_coefficient(contact, d_) - want) == 0


@pytest.mark.parametrize("N", range(1, hs.N_MAX + 1))
@pytest.mark.parametrize("d_", [D3, D2], ids=str)
def test_the_contact_rule_is_the_slot_replacement_at_every_order(N, d_):
    """(K4) = (K5) with dmu0 -> X(c), row by row, for every emitted and derived order: the
    rows built from the displaced contact value equal the package's revised rows with the
    slot replaced; and the revised rows are linear in the slot (it enters nowhere else)."""
    rev = hs.intruder_sources(N, d_)["C0"]
    direct = cr.density_source_rows(N, d_, contact)
    x = cr.transfer_coefficient(contact, d_)
    for j in range(N):
        assert sp.diff(rev[j], dmu0, 2) == 0
        assert sp.simplify(direct[j] - rev[j].subs(dmu0, x)) == 0
    # the other two sources carry no slot: D0*, D^T* are the same in both equations (K3)
    src = hs.intruder_sources(N, d_)
    assert not (src["B0"].free_symbols | src["A0"].free_symbols) & {dmu0}


@pytest.mark.parametrize("d_", [D3, D2, d], ids=str)
def test_first_and_second_sonine_take_the_slot_only_in_Y1_Y2(d_):
    """(5), (a1)-(a3): D0* and D^T* do not contain dmu0; D* contains it only through Y1* (a6)
    and Y2* (a7), whose collisional parts are the derived rows times the slot factor
    (second_sonine.collisional_source_rows): with the slot at X(c) that factor is (K4)'s."""
    for c1 in (first_sonine.coefficients(d_), ss.coefficients(d_)):
        assert dmu0 not in c1["D0_star"].free_symbols | c1["DT_star"].free_symbols
    r0, r1 = ss.collisional_source_rows(d_)["n"]
    x = cr.transfer_coefficient(contact, d_)
    y1 = ((gamma + M) / (2 * (1 + M)) * dmu0 * (1 + alpha0)).subs(dmu0, x)
    y2 = (gamma**2 * ss.Y2_star(d_, printed=True)).subs(dmu0, x)
    want = cr.transfer_rows_factor(d_, contact)
    assert sp.simplify(y1 / r0 - want) == 0
    assert sp.simplify(y2 / r1 - want) == 0


@pytest.mark.parametrize("dim", [3, 2])
def test_equal_sizes_make_the_two_equations_identical(dim):
    """(K7) at omega = 1, every phi: X(1/2) = phi d(mu0/T)/d phi for the closures of both
    dimensions ((7.2)-(7.4); disks: Henderson, Jenkins-Mancini, derived mu0). Reference: the
    one-component identity n d(mu/T)/dn = beta - 1 = d(phi p*)/d phi - 1."""
    x = cr.with_closure(cr.standard_transfer(sp.Integer(dim)), dim).subs(omega, 1)
    assert sp.simplify(x - closures.CLOSURES[dim].dmu0.subs(omega, 1)) == 0
    cl = closures.CLOSURES[dim]
    beta_minus_1 = sp.diff(phi * 2 ** (dim - 1) * phi * cl.chi, phi)  # p* - 1 = 2^(d-1) phi chi
    assert sp.simplify(x - beta_minus_1) == 0
    assert sp.simplify(cr.consistent_contact_closed(dim).subs(omega, 1) - sp.Rational(1, 2)) == 0


@pytest.mark.parametrize("dim", [3, 2])
def test_dilute_limits_agree(dim):
    """(K7) phi -> 0: both slots are 2^d phi ((1+omega)/2)^d + O(phi^2) (the excluded volume
    of the second virial coefficient of the pair)."""
    lead = (1 + omega) ** dim
    for s in (cr.with_closure(cr.standard_transfer(sp.Integer(dim)), dim), closures.CLOSURES[dim].dmu0):
        assert sp.simplify(sp.limit(s / phi, phi, 0) - lead) == 0
    # and they part at second order for omega != 1 (the difference is physics, not zero)
    diff2 = sp.limit((cr.with_closure(cr.standard_transfer(sp.Integer(dim)), dim)
                      - closures.CLOSURES[dim].dmu0) / phi**2, phi, 0)
    assert sp.simplify(diff2.subs(omega, 1)) == 0 and diff2.subs(omega, 2) != 0


def test_revised_slot_is_the_printed_chemical_potential():
    """slot('revised') is the symbol dmu0, whose closure value is phi d/dphi of (7.4) as printed."""
    assert cr.slot("revised") == dmu0
    L = sp.log(1 - phi)
    printed = (-L + 3 * omega * phi / (1 - phi) + 3 * omega**2 * (L + phi * (2 - phi) / (1 - phi) ** 2)
               - omega**3 * (2 * L + phi * (1 - 6 * phi + 3 * phi**2) / (1 - phi) ** 3))  # (7.4)
    assert sp.simplify(closures.HARD_SPHERES.dmu0 - phi * sp.diff(printed, phi)) == 0
    with pytest.raises(ValueError, match="enskog"):
        cr.slot("midpoint")


# --------------------------------------------------------------------------------------
# Numbers: the size of the difference and the consistent contact point
# --------------------------------------------------------------------------------------
def _values(dim, ph, w):
    cl = closures.CLOSURES[dim]
    at = {phi: ph, omega: w}
    return (float(cr.with_closure(cr.standard_transfer(sp.Integer(dim)), dim).subs(at)),
            float(cl.dmu0.subs(at)))


@pytest.mark.parametrize("ph, percent", [(0.1, 5.2687), (0.2, 9.7059), (0.3, 13.4424)])
def test_standard_slot_lies_below_the_chemical_potential(ph, percent):
    """omega = 2, spheres: 1 - X(1/2)/(phi d(mu0/T)/d phi), computed independently here from
    (7.3), (7.4) with floats; the percentages stated for these three phi (5.3, 9.7, 13.4 %)
    are confirmed. At phi = 0.2 exactly: 1 - 14.390625/15.9375 = 33/340."""
    cl = closures.HARD_SPHERES
    w = 2.0
    chi0_ = 1 / (1 - ph) + 3 * w / (1 + w) * ph / (1 - ph) ** 2 + 2 * w**2 / (1 + w) ** 2 * ph**2 / (1 - ph) ** 3
    h = 1e-6
    f = sp.lambdify(phi, cl.chi0.subs(omega, w))
    dchi0_ = (f(ph + h) - f(ph - h)) / (2 * h)
    x = 8 * ph * ((1 + w) / 2) ** 3 * (chi0_ + 0.5 * ph * dchi0_)
    mu = sp.lambdify(phi, cl.mu0_excess.subs(omega, w))
    dmu = ph * (mu(ph + h) - mu(ph - h)) / (2 * h)
    assert 100 * (1 - x / dmu) == pytest.approx(percent, abs=2e-4)
    sx, sm = _values(3, ph, w)
    assert 100 * (1 - sx / sm) == pytest.approx(percent, abs=2e-4)
    if ph == 0.2:
        assert 1 - sx / sm == pytest.approx(33 / 340, rel=1e-12)


def _c_star_root(dim, ph, w):
    """c with X(c) = phi d(mu0/T)/d phi by bracketing (independent of the closed form)."""
    cl = closures.CLOSURES[dim]
    at = {phi: ph, omega: w}
    c0, dc0, dm = (float(e.subs(at)) for e in (cl.chi0, cl.dchi0, cl.dmu0))
    K = 2.0**dim * ph * ((1 + w) / 2) ** dim
    return brentq(lambda c: K * (c0 + c * ph * dc0) - dm, -5.0, 5.0, xtol=1e-15)


@pytest.mark.parametrize("dim", [3, 2])
@pytest.mark.parametrize("ph, w", [(0.1, 2.0), (0.3, 3.0), (0.05, 0.5), (0.4, 1.5)])
def test_consistent_contact_point_closed_form(dim, ph, w):
    """(K8) closed form vs a root-find of X(c) = phi d(mu0/T)/d phi."""
    c_closed = float(cr.consistent_contact_closed(dim).subs({phi: ph, omega: w}))
    assert c_closed == pytest.approx(_c_star_root(dim, ph, w), abs=1e-12)


def test_consistent_contact_point_known_values():
    """c* = 1/2 at omega = 1 (one-component Enskog); 0.6958 at omega = 2, phi = 0.1 (the
    value the Enskog slab DSMC uses, granseg.dsmc.enskog_slab.contact0_consistent, imported
    where it exists); the dilute limit 2 w^2 (2w + 3)/((1 + w)^2 (4w + 1)) (from the closed form)."""
    cs = cr.consistent_contact_closed(3)
    assert float(cs.subs({phi: 0.3, omega: 1})) == pytest.approx(0.5, abs=1e-15)
    c2 = float(cs.subs({phi: 0.1, omega: 2}))
    assert c2 == pytest.approx(0.69578, abs=1e-5)
    assert sp.simplify(sp.limit(cs, phi, 0) - 2 * omega**2 * (2 * omega + 3) / ((1 + omega) ** 2 * (4 * omega + 1))) == 0
    try:
        from granseg.dsmc.enskog_slab import contact0_consistent
    except ImportError:
        try:
            from granseg.dsmc.slab.enskog import contact0_consistent  # type: ignore
        except ImportError:
            contact0_consistent = None
    if contact0_consistent is not None:
        for ph, w in ((0.1, 2.0), (0.2, 2.0), (0.3, 3.0)):
            assert contact0_consistent(3, ph, w) == pytest.approx(float(cs.subs({phi: ph, omega: w})), abs=1e-12)
