"""granseg.gas_transport (the theory numbers the simulator uses) against the independent
classical reference tests/reference/chapman_cowling.py, and COMPARE_ORDERS."""
import math

import mpmath as mp
import numpy as np
import pytest

from granseg import chain, gas_transport as gt
from granseg.parameters import COMPARE_ORDERS, DEFAULT_ORDER, HIGHEST_ORDER
from tests.reference import chapman_cowling as cc

PHIS = [0.0, 0.05, 0.1, 0.2, 0.3, 0.4]


@pytest.mark.parametrize("phi", PHIS)
def test_conductivity_is_chapman_cowling_16_52(phi):
    """The sum of the parts is C&C 16.52 (whose 0.7575 is 9/25 + 32/(25 pi 1.0252) rounded
    to 4 digits: hence 1e-4), with the reference's own Carnahan-Starling chi."""
    assert gt.enskog_conductivity(np.array([phi]))[0] == pytest.approx(
        float(cc.enskog_conductivity(phi)), rel=1e-4)


@pytest.mark.parametrize("phi", PHIS[1:])
def test_kinetic_part_carries_the_enskog_source_factor(phi):
    """kinetic chi/(kappa0 K) = 1 + (3/5) 4 phi chi: the grad-T source of the one-component
    Enskog equation, which the reference derives from its collisional-transfer integrals
    (cc.sources at M = omega = 1: s1 = -(1 + 12/5 phi chi))."""
    kin, coll = gt.enskog_conductivity_parts(np.array([phi]))
    chi = float(cc.chi_cs(phi))
    factor = kin[0] * chi / (gt.KAPPA0_FIRST * gt.KAPPA_SONINE)
    assert factor == pytest.approx(-float(cc.sources(1, 1, phi)["DT_star"][1]), rel=1e-13)
    assert coll[0] > 0


def test_dilute_conductivity_is_the_textbook_first_sonine_times_sonine_factor():
    """phi = 0: no collisional part; kinetic = 1.0252 (75/64) pi^(-1/2) (C&C ch. 10)."""
    kin, coll = gt.enskog_conductivity_parts(np.array([0.0]))
    assert coll[0] == 0.0
    assert kin[0] == pytest.approx(1.0252 * 75 / 64 / math.sqrt(math.pi), rel=1e-15)


@pytest.mark.parametrize("phi,omega", [(0.1, 1.0), (0.2, 2.0), (0.3, 0.5)])
def test_contact_coupling_is_the_transfer_weight(phi, omega):
    """K = 2^3 phi sigma12^3 = (4 pi/3) n sigma12^3 (the reference's transfer weight)."""
    assert gt.contact_coupling(3, phi, omega) == pytest.approx(
        float(cc.contact_weight(phi, omega)), rel=1e-15)


@pytest.mark.parametrize("phi", [0.1, 0.3])
def test_one_component_chemical_potential_from_the_contact_coupling(phi):
    """omega = 1 (a tagged gas particle): phi d(mu0/T)/dphi = K (chi + phi dchi/dphi / 2),
    the one-component Enskog identity, with the reference's mu0 (7.4) and chi (7.2)."""
    with mp.workdps(30):
        lhs = cc.dmu0(phi, 1)
        rhs = cc.contact_weight(phi, 1) * (cc.chi_cs(phi) + phi / 2 * mp.diff(cc.chi_cs, phi))
    assert float(lhs) == pytest.approx(float(rhs), rel=1e-12)
    cl = gt.closures(3, phi, 1.0)
    assert cl.dmu0 == pytest.approx(gt.contact_coupling(3, phi, 1.0)
                                    * (cl.chi + 0.5 * phi * cl.dchi), rel=1e-12)


@pytest.mark.parametrize("phi,omega", [(0.2, 2.0), (0.35, 0.7)])
def test_closures_by_name_are_the_papers(phi, omega):
    cl = gt.closures(3, phi, omega)
    assert cl.chi == pytest.approx(float(cc.chi_cs(phi)), rel=1e-14)
    assert cl.chi0 == pytest.approx(float(cc.chi0_bmcsl(phi, omega)), rel=1e-14)
    assert cl.dmu0 == pytest.approx(float(cc.dmu0(phi, omega)), rel=1e-10)


def test_pair_helpers():
    """Equal sizes: sigma12 = sigma; equal masses: mu = 1/2; a heavy intruder: mu -> 0."""
    assert gt.contact_distance(1.0) == 1.0 and gt.contact_distance(3.0) == 2.0
    assert gt.mass_ratio(1.0) == 0.5 and gt.mass_ratio(1e12) < 1e-11


def test_compare_orders():
    """(1, 2, the default, the highest emitted), sorted and without repeats."""
    for d in (2, 3):
        assert HIGHEST_ORDER == max(chain.orders(d))
    assert COMPARE_ORDERS == tuple(sorted({1, 2, DEFAULT_ORDER, HIGHEST_ORDER}))
    assert set(COMPARE_ORDERS) <= set(chain.orders(3))
