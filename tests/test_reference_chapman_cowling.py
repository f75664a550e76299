"""Self-checks of the classical reference (tests/reference/chapman_cowling.py).

Each test compares the reference with a fact that does not come from the reference's own
formulas, and names where that fact comes from.  The reference is then used by
tests/test_elastic_limit.py as the classical side of docs/THEORY.md, check 3.
"""
from fractions import Fraction

import mpmath as mp
import pytest

from tests.reference import chapman_cowling as cc

PHIS = (0, "0.1", "0.3")


@pytest.fixture(autouse=True)
def _precision():
    """Compare at the reference's working precision without touching the global context."""
    with mp.workdps(cc.DPS):
        yield


def rel(a, b):
    return abs(a - b) / abs(b)


# --------------------------------------------------------------------------------------
# The building blocks, against their definitions
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("M1", [0.5, 0.01, 1 / 6, 0.75, 0.99])
def test_cc_brackets_equal_their_definition(M1):
    """C&C ch. 9 Omega-integral expressions for the five brackets vs direct quadrature of the
    bracket definition (C&C ch. 4) with the rigid-sphere collision rule: agree to ~1e-13."""
    closed, quad = cc.brackets(M1), cc.numerical_brackets(M1)
    for name in ("a00", "a01", "a11", "h0", "h1"):
        assert rel(getattr(quad, name), float(getattr(closed, name))) < 1e-11, name


def test_simple_gas_bracket_and_thermal_conductivity():
    """Same-species limit: [S1 C, S1 C]' + [S1 C1, S1 C2]'' = 4 Omega^(2)(2) (C&C ch. 9), which
    with the gas function a_g of the reference gives the textbook rigid-sphere first
    approximation [λ]_1 = (75/64)(k/σ^2)(kT/(π m))^(1/2) (C&C ch. 10)."""
    b = cc.brackets(mp.mpf(1) / 2)
    assert rel(b.a11 + b.h1, 4 * cc.omega_ratio(2, 2)) < 1e-35
    # units sigma = m = T = n = k = 1, dilute: a_g = sqrt(2) (15/16) / Omega22,
    # Omega22 = 2 Omega11 = 2 π (1/π)^(1/2); q = -T (2T/m)^(1/2) a_g n (5/4) grad ln T
    O22 = 2 * mp.pi * mp.sqrt(1 / mp.pi)
    a_g = mp.sqrt(2) * mp.mpf(15) / 16 / O22
    lam = mp.sqrt(2) * a_g * mp.mpf(5) / 4
    assert rel(lam, mp.mpf(75) / 64 * mp.sqrt(1 / mp.pi)) < 1e-30


@pytest.mark.parametrize("M1", [0.5, 0.01, 1 / 6, 0.75])
def test_transfer_source_equals_quadrature(M1):
    """The closed-form collisional-transfer ∇T source (κ M1, -(6/5) κ M1 M2) vs quadrature of
    the first-order Enskog transfer integral it was derived from."""
    s0, s1 = cc.numerical_transfer_source(M1)
    assert abs(s0 - M1) < 1e-12 and abs(s1 + 1.2 * M1 * (1 - M1)) < 1e-12


def test_mechanically_equivalent_transfer_is_enskog_heat_conduction_source():
    """M = ω = 1: total ∇T source = (C^2 - 5/2)(1 + 12 φ chi/5), i.e. s0 = 0 and
    s1 = -(1 + (3/5) b n chi), b n = 4 φ: Enskog's dense-gas factor (C&C ch. 16)."""
    for phi in PHIS[1:]:
        s0, s1 = cc.sources(1, 1, phi)["DT_star"]
        assert abs(s0) < mp.mpf(10) ** -35
        assert rel(-s1, 1 + mp.mpf(12) / 5 * mp.mpf(phi) * cc.chi_cs(phi)) < 1e-35


def test_gibbs_duhem_for_the_closures():
    """ω = 1: φ∂φ(μ0/T) of (7.4) must equal the Carnahan–Starling β - 1 = ∂φ(4 φ^2 chi)
    (Gibbs–Duhem for the one-component gas, ideal part removed)."""
    for phi in PHIS[1:] + ("0.45",):
        assert rel(cc.dmu0(phi, 1), cc.beta_cs(phi) - 1) < 1e-30


def test_chi0_reduces_to_chi_at_equal_sizes():
    """(7.3) at ω = 1 is the Carnahan–Starling (7.2)."""
    for phi in PHIS[1:]:
        assert rel(cc.chi0_bmcsl(phi, 1), cc.chi_cs(phi)) < 1e-35


# --------------------------------------------------------------------------------------
# First approximation = the paper's first Sonine at α = α0 = 1 = C&C [D12]_1
# --------------------------------------------------------------------------------------
def paper_first_sonine_elastic(M, w, phi):
    """(n2), (n3) with the factor φ of erratum E2, (5), (n4) at α = α0 = 1, γ = 1, ∂φγ = 0, d = 3,
    transcribed here from the paper."""
    M, w, phi = mp.mpf(M), mp.mpf(w), mp.mpf(phi)
    chi0 = cc.chi0_bmcsl(phi, w)
    nuD = 2 * mp.pi / (3 * mp.gamma(mp.mpf(3) / 2)) * ((1 + w) / 2) ** 2 * chi0 / (1 + M) * mp.sqrt((M + 1) / M) * 2
    pstar, beta = cc.pressure_cs(phi), cc.beta_cs(phi)
    return {
        "D0_star": 1 / nuD,
        "DT_star": (1 - M * pstar + (1 + w) ** 3 / 2 * M / (1 + M) * chi0 * phi * 2) / nuD,
        "D_star": (-M * beta + (1 + M) / (2 * (1 + M)) * cc.dmu0(phi, w) * 2) / nuD,
    }


@pytest.mark.parametrize("M", ["0.01", "0.3", "1", "4", "100"])
@pytest.mark.parametrize("w", ["0.3", "1", "2.5"])
def test_first_approximation_is_paper_first_sonine(M, w):
    for phi in PHIS:
        ref = cc.reduced_coefficients(M, w, phi, order=1)
        paper = paper_first_sonine_elastic(M, w, phi)
        for k in ref:
            assert abs(ref[k] - paper[k]) <= mp.mpf(10) ** -30 * (1 + abs(paper[k])), (k, phi)


@pytest.mark.parametrize("M", ["0.05", "1", "20"])
def test_first_approximation_is_cc_D12(M):
    """D0*[1] = m0 ν [D12]_1/T with C&C (9.81,1) [D12]_1 = 3kT/(16 n μ Ω^(1)(1)) (dilute), /chi0 dense."""
    for phi in PHIS:
        assert rel(cc.reduced_coefficients(M, 2, phi, 1)["D0_star"], cc.classical_D12_first(M, 2, phi)) < 1e-30


# --------------------------------------------------------------------------------------
# Lorentz (M -> 0) and Rayleigh (M -> ∞) limits
# --------------------------------------------------------------------------------------
def test_lorentz_second_over_first_is_13_over_12():
    """M1 -> 0: a00 = 8, a01 = -4, a11 = 26, so [D]_2/[D]_1 = 13/12; the same number from the
    exact Lorentz operator (multiplication by n π σ12^2 v) truncated to two Sonine terms."""
    assert cc.dilute_D0_ratio(0, 1) == mp.mpf(13) / 12
    assert rel(cc.lorentz_D0_ratio(2), mp.mpf(13) / 12) < 1e-35
    r = cc.reduced_coefficients("1e-20", 2, 0, 2)["D0_star"] / cc.reduced_coefficients("1e-20", 2, 0, 1)["D0_star"]
    assert rel(r, mp.mpf(13) / 12) < 1e-15


def test_lorentz_exact_value_32_over_9pi():
    """Exact Lorentz rigid-sphere diffusion D = λ<v>/3, λ = 1/(n π σ12^2), <v> = (8kT/π m0)^(1/2)
    (C&C ch. 10), over the first approximation (3/(8 n σ12^2))(kT/2π m0)^(1/2): 32/(9π) = 1.1318.
    The Sonine sequence rises monotonically to it from below (variational principle)."""
    exact_over_first = (mp.mpf(1) / 3 / mp.pi * mp.sqrt(8 / mp.pi)) / (mp.mpf(3) / 8 * mp.sqrt(1 / (2 * mp.pi)))
    assert rel(exact_over_first, 32 / (9 * mp.pi)) < 1e-35
    assert rel(cc.lorentz_beta0_exact() / cc.lorentz_beta0(1), exact_over_first) < 1e-35
    seq = [cc.lorentz_D0_ratio(N) for N in (1, 2, 3, 5, 10, 20, 40)]
    assert all(a < b for a, b in zip(seq, seq[1:])) and seq[-1] < exact_over_first
    assert rel(seq[-1], exact_over_first) < 3e-4
    assert seq[1] < exact_over_first - mp.mpf("0.04")  # the second approximation is 4.3% low


def test_lorentz_thermal_diffusion():
    """M -> 0, φ = 0: the ∇T source is C0^2 - 3/2; the exact Lorentz solution gives
    D^T/D0 = 1/2 (the rigid-sphere Lorentzian thermal-diffusion factor, C&C ch. 10); the
    second approximation of the reference gives 8/13, which the Lorentz Sonine sequence
    reproduces at N = 2 and which converges to 1/2 as N grows."""
    src = (-mp.mpf(3) / 2, 1)
    r2 = cc.reduced_coefficients("1e-20", 2, 0, 2)
    assert rel(r2["DT_star"] / r2["D0_star"], mp.mpf(8) / 13) < 1e-9
    assert rel(cc.lorentz_beta0(2, src) / cc.lorentz_beta0(2), mp.mpf(8) / 13) < 1e-35
    assert rel(cc.lorentz_beta0_exact(src) / cc.lorentz_beta0_exact(), mp.mpf(1) / 2) < 1e-35
    assert rel(cc.lorentz_beta0(40, src) / cc.lorentz_beta0(40), mp.mpf(1) / 2) < 1e-3


def test_rayleigh_limit_ratio_tends_to_one():
    """M -> ∞ (heavy intruder, Brownian limit): the first approximation is exact, ratio -> 1
    as calM^2/30 (from a01^2/(a00 a11) = 2 calM^2/(60 calM0^2 + 32 calM0 calM + 26 calM^2))."""
    for M in ("1e2", "1e4", "1e6"):
        r = cc.dilute_D0_ratio(mp.mpf(M) / (1 + mp.mpf(M)))
        calM = 1 / (1 + mp.mpf(M))
        assert r > 1 and rel(r - 1, calM**2 / 30) < 5 * calM


# --------------------------------------------------------------------------------------
# Mechanically equivalent particles and self-diffusion
# --------------------------------------------------------------------------------------
@pytest.mark.parametrize("order", [1, 2])
def test_mechanically_equivalent(order):
    """M = ω = 1 (the paper's own check, docs/THEORY.md check 1): D^T* = 0 and D0* = -D*, dilute and
    dense.  At order 2, D^T* = 0 needs the gas heat-conduction coupling with exactly its
    Enskog weight (1 + 12 φ chi/5)/chi; dropping it leaves D^T* ≠ 0."""
    for phi in PHIS:
        c = cc.reduced_coefficients(1, 1, phi, order)
        assert abs(c["DT_star"]) < mp.mpf(10) ** -30
        assert rel(c["D_star"], -c["D0_star"]) < 1e-30


def test_dropping_the_gas_coupling_breaks_mechanical_equivalence():
    """Shows the coupling test above can fail: without c_q the second-order D^T* ≠ 0 at M = ω = 1."""
    b = cc.brackets(mp.mpf(1) / 2)
    s0, s1 = cc.sources(1, 1, 0)["DT_star"]
    N0, N1 = cc.SONINE_NORMS
    beta0 = (N0 * s0 * b.a11 - b.a01 * N1 * s1) / (b.a00 * b.a11 - b.a01**2)
    assert abs(beta0) > mp.mpf("0.01")


def test_self_diffusion_second_approximation_factor():
    """Rigid-sphere self-diffusion (M = ω = 1): C&C's second-approximation Δ (ch. 9-10)
    = a01^2/(a00 a11) = 1/(4 · 59/4) = 1/59, so [D11]_2 = [D11]_1/(1 - Δ) = (59/58) [D11]_1
    = 1.01724 [D11]_1: the classical ~1.7 % second-approximation correction to rigid-sphere
    self-diffusion (higher approximations raise it further, to about 1.019).  In Enskog
    theory both orders scale as 1/chi, so the factor is the same at every density."""
    assert cc.dilute_D0_ratio(mp.mpf(1) / 2) == mp.mpf(59) / 58
    for phi in PHIS:
        r = cc.reduced_coefficients(1, 1, phi, 2)["D0_star"] / cc.reduced_coefficients(1, 1, phi, 1)["D0_star"]
        assert rel(r, mp.mpf(59) / 58) < 1e-30
    assert Fraction(59, 58) == 1 / (1 - Fraction(1, 59))


@pytest.mark.parametrize("M,w", [("0.1", "0.5"), ("3", "2"), ("30", "5")])
def test_D0_scales_as_one_over_chi0_and_D_shares_the_ratio(M, w):
    """The D0 equation has no collisional-transfer or coupling terms: chi0 D0* is independent
    of φ at every order; D has a pure S^(0) source, so D*[2]/D*[1] = D0*[2]/D0*[1]."""
    base = {o: cc.reduced_coefficients(M, w, 0, o)["D0_star"] for o in (1, 2)}
    for phi in PHIS[1:]:
        chi0 = cc.chi0_bmcsl(phi, w)
        c1, c2 = (cc.reduced_coefficients(M, w, phi, o) for o in (1, 2))
        assert rel(c1["D0_star"] * chi0, base[1]) < 1e-30
        assert rel(c2["D0_star"] * chi0, base[2]) < 1e-30
        assert rel(c2["D_star"] / c1["D_star"], c2["D0_star"] / c1["D0_star"]) < 1e-30
