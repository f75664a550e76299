"""The collision-integral engine (derivations/collision_integrals.py) against the paper's
printed closed forms and against exact identities of the collision operator.

References:
- nu_D* (n4), zeta* (n5), zeta0* (n6), nu3* (a11), nu_kappa* (a10): the paper, as printed.
- Galilean invariance of J0 plus the zeroth-order energy balance (n4.1): derived below.
Every comparison is symbolic (SymPy closes all of them), for d = 2, 3 and symbolic d.
"""
import pytest
import sympy as sp

from derivations import collision_integrals as ci
from derivations import cooling_rates, first_sonine
from derivations.second_sonine import nu_kappa_star
from derivations.symbols import M, alpha0, chi0, d, gamma, mass_fractions, omega, sphere_prefactor

DIMS = [sp.Integer(3), sp.Integer(2), d]
th = ci.theta


def _zero(expr) -> bool:
    return sp.simplify(expr) == 0


@pytest.mark.parametrize("d_", DIMS, ids=str)
def test_nu1_is_nu_D(d_):
    """nu1* = m0 L00/(nu n0 d T0) = 2 theta L00/d (engine units) equals (n4)."""
    nu1 = ci.to_state(2 * th * ci.lorentz_element(0, 0, d_) / d_)
    assert _zero(nu1 - first_sonine.nu_D_star(d_))


@pytest.mark.parametrize("d_", DIMS, ids=str)
def test_intruder_cooling_rate_is_n6(d_):
    assert _zero(ci.to_state(ci.intruder_cooling_rate(d_)) - cooling_rates.zeta0_star(d_))


@pytest.mark.parametrize("d_", DIMS, ids=str)
def test_gas_cooling_rate_is_n5(d_):
    """Same energy moment, gas-gas: theta = 1, mu = 1/2, alpha, chi, sigma."""
    assert _zero(ci.gas_cooling_rate(d_) - cooling_rates.zeta_star(d_))


@pytest.mark.parametrize("d_", DIMS, ids=str)
def test_nu3_is_a11(d_):
    """nu3* = rho0 K01/gamma^2 (map of second_sonine) equals (a11) as printed."""
    cM, cM0 = mass_fractions()
    t = M / gamma
    printed = (-sphere_prefactor(d_) / d_ * ((1 + omega) / 2) ** (d_ - 1) * chi0 * cM**2 / cM0
               * (1 + alpha0) * t ** sp.Rational(5, 2) * (1 + t) ** sp.Rational(-1, 2))  # (a11)
    derived = ci.to_state(-2 * th * gamma / d_ * ci.coupling_element(0, 1, d_) / gamma**2)
    assert _zero(derived / printed - 1)


@pytest.mark.parametrize("d_", DIMS, ids=str)
def test_gas_thermal_frequency_is_a10(d_):
    """<VS|L|fM VS>/<VS|fM VS> of the gas (Lorentz + coupling parts at theta = 1) equals
    (a10): this fixes the gas distortion as (a*/nu) fM V S^(1)."""
    assert _zero(ci.gas_thermal_frequency(d_) / nu_kappa_star(d_) - 1)


@pytest.mark.parametrize("d_", DIMS, ids=str)
def test_galilean_identity(d_):
    """Boosting intruder and gas together leaves J0 covariant:
    J0[(m0/T0)V f0M, fM] + J0[f0M, (m/T)V fM] = -d/dv J0[f0M, fM].
    Projected on V S^j and using the zeroth-order equation F f0M = chi0 J0[f0M, fM] (whose
    number and energy moments hold exactly at (n4.1)), this gives for j = 0, 1
        (m0/T0)(L_j0 + F_j0) + (m/T) K_j0 = 0,   i.e.  theta (L_j0 + F_j0) + K_j0 = 0,
    with zeta* = zeta0*/theta (the steady state gamma zeta0* = M zeta*)."""
    zs = sp.Symbol("zeta_star", positive=True)
    steady = {zs: ci.intruder_cooling_rate(d_) / th}
    for j in (0, 1):
        lhs = th * (ci.lorentz_element(j, 0, d_) + ci.thermostat_element(j, 0, d_, zs).subs(steady)) \
            + ci.coupling_element(j, 0, d_)
        assert _zero(lhs), j


@pytest.mark.parametrize("d_", DIMS, ids=str)
def test_thermostat_only_couples_to_the_next_lower_polynomial(d_):
    """Laguerre identity: ∇²(V S^j) = -4θ(j + d/2) V S^(j-1), so F_jk = 0 unless k = j-1,
    and F_j,j-1 = ξ² d (j + d/2) (d/2+1)_(j-1)/(j-1)! with ξ² = ζ*/2."""
    zs = sp.Symbol("zeta_star", positive=True)
    for j in range(4):
        for k in range(4):
            F = ci.thermostat_element(j, k, d_, zs)
            if k == j - 1:
                expected = zs / 2 * d_ * (j + d_ / 2) * sp.rf(d_ / 2 + 1, k) / sp.factorial(k)
                assert _zero(F - expected)
            else:
                assert F == 0
