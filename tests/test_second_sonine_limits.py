"""Second Sonine approximation (derivations/second_sonine.py): limits, the normalization
map, and the errata E6, E7. Each test names the source of its reference.
"""
from fractions import Fraction
from math import factorial

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from derivations import closures, collision_integrals as ci, first_sonine, second_sonine as ss
from derivations.cooling_rates import zeta_star
from derivations.equation_of_state import beta, pressure
from derivations.symbols import (
    M, STATE, alpha, alpha0, chi, chi0, d, dchi, dchi0, dgamma, dmu0, gamma, omega, phi,
    sphere_prefactor,
)

D3 = sp.Integer(3)


# --------------------------------------------------------------------------------------
# Mechanically equivalent particles (the paper, text after (a3) and Sec. V)
# --------------------------------------------------------------------------------------
def _mechanically_equivalent(expr, cl):
    expr = expr.subs({M: 1, omega: 1, alpha0: alpha, gamma: 1, dgamma: 0})
    sub = {chi: cl.chi, dchi: cl.dchi, chi0: cl.chi0.subs(omega, 1), dchi0: cl.dchi0.subs(omega, 1)}
    if cl.dmu0 is not None:
        sub[dmu0] = cl.dmu0.subs(omega, 1)
    return expr.subs(sub)


def test_mechanically_equivalent_d3():
    """M = 1, ω = 1, α0 = α, γ = 1 with the hard-sphere closures: D^T*[2] = 0 and
    D0*[2] = -D*[2] identically in φ and α (symbolic)."""
    c = ss.coefficients(D3)
    cl = closures.HARD_SPHERES
    assert sp.simplify(_mechanically_equivalent(c["DT_star"], cl)) == 0
    assert sp.simplify(_mechanically_equivalent(c["D0_star"] + c["D_star"], cl)) == 0
    # and D0* itself is not zero there, so the second identity is not 0 = 0
    assert _mechanically_equivalent(c["D0_star"], cl).subs({phi: 0.2, alpha: 0.5}) > 0


def test_mechanically_equivalent_d2_thermal_diffusion():
    """Disks: D^T*[2] = 0 (D0*[2] = -D*[2], which involves μ0, is in test_chemical_potential.py)."""
    c = ss.coefficients(sp.Integer(2))
    assert sp.simplify(_mechanically_equivalent(c["DT_star"], closures.HARD_DISKS)) == 0


# --------------------------------------------------------------------------------------
# D0* at any Sonine order
# --------------------------------------------------------------------------------------
def test_first_order_is_n2():
    assert sp.simplify(ss.D0_star_sonine(1, D3) - first_sonine.coefficients(D3)["D0_star"]) == 0


def _random_states(n, seed):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield {M: rng.uniform(0.05, 20), omega: rng.uniform(0.3, 4), alpha: rng.uniform(0.2, 1),
               alpha0: rng.uniform(0.2, 1), gamma: rng.uniform(0.1, 5), chi: rng.uniform(1, 4),
               chi0: rng.uniform(1, 4)}


def test_second_order_is_a1():
    """Direct 2×2 Galerkin solve of the 𝓑0 problem = (a1) in the map of second_sonine
    (with E6), ≤ 1e-12 relative at 200 seeded random states (mpmath, 30 digits)."""
    args = (M, omega, alpha, alpha0, gamma, chi, chi0)
    galerkin = sp.lambdify(args, ss.D0_star_sonine(2, D3), "mpmath")
    a1 = sp.lambdify(args, ss.coefficients(D3)["D0_star"], "mpmath")
    with mp.workdps(30):
        for s in _random_states(200, seed=3):
            v = [mp.mpf(s[a]) for a in args]
            assert abs(galerkin(*v) / a1(*v) - 1) < 1e-12


# --------------------------------------------------------------------------------------
# Elastic dilute Lorentz gas (M -> 0)
# --------------------------------------------------------------------------------------
def _lorentz_operator_ratios(n_max):
    """D0[N]/D0[1] for the exact M -> 0 elastic operator, d = 3, in exact arithmetic.

    With infinitely heavy scatterers |v1'| = |v1|, so L0 (f0M V φ(v)) = ν_m(v) f0M V φ(v)
    with a momentum-transfer frequency ν_m ∝ |v|: the Galerkin matrix is
    A_jk = ∫ x^(3/2) e^(-x) x^(1/2) S^j S^k dx = Σ c_ji c_kl (i+l+2)!  (S = L^(3/2)),
    the source is δ_j0, and D0[N] ∝ (A^-1)_00."""
    def laguerre(k):
        a, out = Fraction(3, 2), []
        for i in range(k + 1):
            b = Fraction(1)
            for r in range(1, k - i + 1):
                b *= (a + i + r) / r
            out.append((-1) ** i * b / factorial(i))
        return out

    def inv00(A):
        n = len(A)
        R = [row[:] + [Fraction(int(i == 0))] for i, row in enumerate(A)]
        for c in range(n):
            for r in range(n):
                if r != c and R[r][c]:
                    f = R[r][c] / R[c][c]
                    R[r] = [x - f * y for x, y in zip(R[r], R[c])]
        return R[0][n] / R[0][0]

    out = []
    for N in range(1, n_max + 1):
        C = [laguerre(k) for k in range(N)]
        A = [[sum(a * b * factorial(i + l + 2) for i, a in enumerate(C[j]) for l, b in enumerate(C[k]))
              for k in range(N)] for j in range(N)]
        out.append(inv00(A) * A[0][0])
    return out


def test_lorentz_reference_value():
    """The exact hard-sphere Lorentz gas: D_self = λ<v>/3, λ = 1/(n π σ12²),
    <v> = sqrt(8T/(π m0)); with D0* = (m0² ν/ρT) D0 and D_self = m0 D0/ρ (number flux of the
    mass flux (2)) this is D0* = m0 ν D_self/T. Its ratio to (n2) for M -> 0 (elastic,
    γ = 1, dilute) is 32/(9π). Engine units: n = σ = 1, T = 1, m = 2, m0 = 2M, ν = 1."""
    s12 = (1 + omega) / 2
    D_self = 1 / (sp.pi * s12**2) * sp.sqrt(8 / (sp.pi * 2 * M)) / 3
    exact = 2 * M * D_self
    first = first_sonine.coefficients(D3)["D0_star"].subs({gamma: 1, alpha0: 1, chi0: 1})
    assert sp.limit(sp.simplify(exact / first), M, 0) == 32 / (9 * sp.pi)
    # the exact-operator Galerkin sequence converges to it from below
    r = _lorentz_operator_ratios(20)
    gaps = [32 / (9 * np.pi) - float(x) for x in r]
    assert all(g > 0 for g in gaps)
    assert all(a > b for a, b in zip(gaps, gaps[1:]))
    assert gaps[-1] < gaps[0] / 100


def test_lorentz_convergence_of_the_engine():
    """Engine at M = 1e-6, α0 = α = 1, γ = 1, φ = 0: D0*[N]/D0*[1], N = 1..5, increases
    toward 32/(9π), stays below it (the Galerkin solution of a symmetric positive problem is a
    variational lower bound), and equals the exact M -> 0 operator's sequence up to O(M)."""
    at = {M: sp.Rational(1, 10**6), gamma: 1, alpha0: 1, alpha: 1, omega: 1, chi0: 1, chi: 1}
    vals = [ss.D0_star_sonine(N, D3, at=at) for N in range(1, 6)]
    ratios = [float(v / vals[0]) for v in vals]
    assert all(a < b for a, b in zip(ratios, ratios[1:]))
    assert ratios[-1] < 32 / (9 * np.pi)
    exact = [float(x) for x in _lorentz_operator_ratios(5)]
    assert exact[1] == 13 / 12
    assert np.allclose(ratios, exact, rtol=1e-5, atol=0)


# --------------------------------------------------------------------------------------
# Heavy intruder (Brownian limit)
# --------------------------------------------------------------------------------------
def test_heavy_intruder_brownian_limit():
    """Elastic (γ = 1 is then the root of (n4.1)), M -> ∞: θ = M/γ -> ∞ and L0 tends to a
    Fokker-Planck operator, of which f0M V is an exact eigenfunction (Rayleigh gas), so
    D0*[2]/D0*[1] -> 1."""
    devs = []
    for Mv in (10, 100, 1000):
        at = {M: Mv, gamma: 1, alpha0: 1, alpha: 1, omega: 2, chi0: 1, chi: 1}
        devs.append(abs(float(ss.D0_star_sonine(2, D3, at=at) / ss.D0_star_sonine(1, D3, at=at)) - 1))
    assert devs[0] > devs[1] > devs[2]
    assert devs[2] < 1e-6


# --------------------------------------------------------------------------------------
# Normalization map: kinetic sources, closed forms
# --------------------------------------------------------------------------------------
def test_kinetic_sources_fix_the_row_factors():
    """Rows of -f0M V, -f0M V[(x-d/2) - θp*], -f0M V[(x-d/2)φ∂φlnγ - θβ] in the map:
    𝓑0 -> (γ, 0) (the source of (a1)); 𝓐0 -> (γ - Mp*, γ): the kinetic parts of X1* (a4) and
    of γ²X2* (a5); 𝓒0 -> (φ∂φγ - Mβ, φ∂φγ): row 0 is the kinetic part of Y1* (a6)."""
    for d_ in (D3, sp.Integer(2)):
        rows = ss.kinetic_source_rows(d_)
        assert rows["B0"] == (gamma, 0)
        assert sp.simplify(rows["A0"][0] - (gamma - M * pressure(d_))) == 0
        assert sp.simplify(rows["A0"][1] - gamma**2 * (1 / gamma)) == 0
        assert sp.simplify(rows["C0"][0] - (phi * dgamma - M * beta(d_))) == 0
        assert sp.simplify(rows["C0"][1] - phi * dgamma) == 0


def test_closed_forms_in_the_docstring():
    """The d-general closed forms written in second_sonine's docstring are the engine's."""
    th, mu = ci.theta, ci.mu
    x = mu * (1 + alpha0) * (1 + th)
    P = sphere_prefactor(d) * ((1 + omega) / 2) ** (d - 1) * chi0 * mu * (1 + alpha0)
    doc = {
        "nu1_star": 2 * P * sp.sqrt(1 + th) / (d * sp.sqrt(th)),
        "nu2_star": P / (d * sp.sqrt(th) * sp.sqrt(1 + th)),
        "nu4_star": P * (12 * x**2 - (3 * d * (1 + th) + 24 * th + 33) * x
                         + 2 * d * (1 + th) * (3 * th + 4) + 12 * th**2 + 40 * th + 25)
        / (d * (d + 2) * sp.sqrt(th) * (1 + th) ** sp.Rational(3, 2)),
        "nu5_star": 2 * P * (4 * x**2 - (d * (1 + th) + 2 * th + 11) * x + 2 * d * (1 + th) + 4 * th + 7)
        / (d * (d + 2) * sp.sqrt(th) * sp.sqrt(1 + th)),
        "nu3_star": -P * th ** sp.Rational(3, 2) / (d * gamma * sp.sqrt(1 + th)),
        "nu6_star": -3 * P * th ** sp.Rational(3, 2) * (x - 1) * (4 * x + 1)
        / (d * (d + 2) * gamma * (1 + th) ** sp.Rational(3, 2)),
        "C": 4 * ((d + 5) * th + d + 2) * x**2 - 9 * ((d + 3) * th + d + 2) * x + 3 * ((d + 1) * th + d + 2),
        "D": -4 * x**2 + 9 * x - 3,
        "thermostat_10": -th,
    }
    eng = ss._frequencies_engine(d)
    for key, form in doc.items():
        assert sp.simplify(eng[key] - form) == 0, key


def test_coefficients_use_only_state_symbols():
    for d_ in (D3, sp.Integer(2)):
        c = ss.coefficients(d_)
        assert set(c) == {"D0_star", "DT_star", "D_star"}
        for e in c.values():
            assert e.free_symbols <= set(STATE)
        assert set(ss.collision_frequencies(d_)) >= {f"nu{i}_star" for i in range(1, 7)}


# --------------------------------------------------------------------------------------
# Errata (ERRATA.md, "Second Sonine (appendix A)")
# --------------------------------------------------------------------------------------
def test_E6_printed_zeta_in_the_determinant_fails():
    """With the printed ν1ν4 - ν2(ν5 - ζ*), (a1) differs from the Galerkin D0*[2] whenever
    θ = M/γ ≠ 1 (and ζ* ≠ 0); with θζ* it agrees (test_second_order_is_a1). Independent of
    the map: the Galilean identity θ(L10 + F10) + K10 = 0 (test_collision_integrals) fails
    if F10 is scaled to give ζ* instead of θζ*."""
    args = (M, omega, alpha, alpha0, gamma, chi, chi0)
    nu = ss.collision_frequencies(D3)
    printed = sp.lambdify(args, nu["nu4_star"] * gamma / ss.determinant(D3, printed=True))
    galerkin = sp.lambdify(args, ss.D0_star_sonine(2, D3))
    tested = 0
    for s in _random_states(50, seed=11):
        if abs(s[M] / s[gamma] - 1) < 0.2 or s[alpha] > 0.95:
            continue
        v = [s[a] for a in args]
        assert abs(printed(*v) / galerkin(*v) - 1) > 1e-4
        tested += 1
    assert tested >= 30
    # the Galilean identity with F10 scaled to give the printed zeta*
    th, zs = ci.theta, sp.Symbol("zeta_star", positive=True)
    F10_printed = ci.thermostat_element(1, 0, D3, zs).subs(zs, ci.intruder_cooling_rate(D3) / th) / th
    residual = th * (ci.lorentz_element(1, 0, D3) + F10_printed) + ci.coupling_element(1, 0, D3)
    assert sp.simplify(residual.subs({th: 2, ci.mu: sp.Rational(1, 3), alpha0: sp.Rational(1, 2)})) != 0


def test_E7_printed_Y2_lacks_the_kinetic_dgamma_term():
    """Row 1 of 𝓒0's kinetic source is φ∂φγ (test_kinetic_sources_fix_the_row_factors), so
    γ²Y2* must contain φ∂φγ; printed (a7) has no ∂φγ at all."""
    rows = ss.kinetic_source_rows(D3)
    assert sp.diff(ss.Y2_star(D3, printed=True), dgamma) == 0
    assert sp.diff(rows["C0"][1], dgamma) != 0
    assert sp.simplify(gamma**2 * sp.diff(ss.Y2_star(D3), dgamma) - sp.diff(rows["C0"][1], dgamma)) == 0


def test_E6_against_dsmc():
    """Independent data: granseg/data/dsmc_paper_points.csv (DSMC of the heated
    Enskog-Lorentz equation, d = 3, ω = 2, φ = 0.2, α0 = α < 1). At the measured γ, D0* of the
    Galerkin solution with N = 4 Sonine polynomials (converged to ~1e-4) is closer to the
    DSMC D0* with the derived thermostat (F10 ∝ θζ*) than with F scaled by 1/θ (the printed
    ζ*), at every inelastic point."""
    import csv
    from pathlib import Path

    path = Path(__file__).resolve().parent.parent / "granseg" / "data" / "dsmc_paper_points.csv"
    if not path.exists():
        pytest.skip("no DSMC data")
    cl = closures.HARD_SPHERES
    phi_v = sp.Rational(1, 5)
    N = 4
    L = sp.Matrix(N, N, lambda j, k: ci.to_state(ci.lorentz_element(j, k, D3)))
    F = sp.Matrix(N, N, lambda j, k: ci.to_state(ci.thermostat_element(j, k, D3, zeta_star(D3))))
    src = sp.Matrix(N, 1, lambda j, _: -ci.to_state(ci.norm(0, D3)) if j == 0 else 0)
    fL, fF, fs = (sp.lambdify((M, omega, alpha, alpha0, gamma, chi, chi0), m) for m in (L, F, src))
    n_points = 0
    for row in csv.DictReader(path.open()):
        a = float(row["alpha"])
        if a == 1:
            continue
        args = (float(row["M"]), 2.0, a, a, float(row["gamma"]),
                float(cl.chi.subs(phi, phi_v)), float(cl.chi0.subs({phi: phi_v, omega: 2})))
        theta_v = args[0] / args[4]
        dsmc = float(row["D0_star"])
        derived = -args[4] * np.linalg.solve(fL(*args) + fF(*args), fs(*args))[0, 0]
        printed = -args[4] * np.linalg.solve(fL(*args) + fF(*args) / theta_v, fs(*args))[0, 0]
        assert abs(derived - dsmc) < abs(printed - dsmc), row
        n_points += 1
    assert n_points >= 12


@pytest.mark.parametrize("d_", [D3, sp.Integer(2), d], ids=str)
def test_collisional_parts_of_X1_X2_are_derived(d_):
    """Collisional transfer of the gas's ∇T (collision_integrals.transfer_element), in the
    map: row 0 = collisional part of X1* (a4) (with its factor φ, cf. E2), row 1 = γ²× the
    collisional part of X2* (a5). Units n = σ = 1: φ = π^(d/2)/(2^(d-1) d Γ(d/2))."""
    rows = ss.collisional_source_rows(d_)["A0"]
    phi_units = sp.pi ** (d_ / 2) / (2 ** (d_ - 1) * d_ * sp.gamma(d_ / 2))
    x1 = (first_sonine.X1_star(d_) + M * pressure(d_) - gamma).subs(phi, phi_units)
    x2 = (ss.X2_star(d_) - 1 / gamma).subs(phi, phi_units)
    assert sp.simplify(rows[0] / x1 - 1) == 0
    assert sp.simplify(rows[1] / (gamma**2 * x2) - 1) == 0


@pytest.mark.parametrize("d_", [D3, sp.Integer(2), d], ids=str)
def test_collisional_parts_of_Y1_Y2_share_one_factor(d_):
    """The derived ∇ln n transfer rows and the collisional parts of Y1* (a6), γ²Y2* (a7) are
    proportional with the same (θ-independent) factor in both rows. That factor is
    dmu0/(χ0 n σ12^d π^(d/2)/Γ(d/2+1)). Its denominator is the low-density excess of
    n ∂n(μ0/T), the excluded volume, so the factor → 1 for φ → 0."""
    r0, r1 = ss.collisional_source_rows(d_)["n"]
    y1 = (gamma + M) / (2 * (1 + M)) * dmu0 * (1 + alpha0)
    y2 = gamma**2 * ss.Y2_star(d_, printed=True)
    factor = dmu0 / (chi0 * ((1 + omega) / 2) ** d_ * sp.pi ** (d_ / 2) / sp.gamma(d_ / 2 + 1))
    assert sp.simplify(y1 / r0 - factor) == 0
    assert sp.simplify(y2 / r1 - factor) == 0
    if d_ in (2, 3):  # χ0 n σ12^d π^(d/2)/Γ(d/2+1) = χ0 (1+ω)^d φ; with the closures
        cl = closures.CLOSURES[int(d_)]  # ((7.3), (7.4); disks: derived μ0) the factor -> 1
        assert sp.simplify(sp.limit(cl.dmu0 / (cl.chi0 * (1 + omega) ** d_ * phi), phi, 0)) == 1
