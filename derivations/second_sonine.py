"""Second Sonine approximation to D0*, D^T*, D* (appendix A, (a1)-(a12)).

The collision frequencies the paper takes from its Ref. [GF09] (ν1*, ν2*, ν4*, ν5*, and
C, D inside ν6*) are derived here from ``collision_integrals``; ν3* (a11) is derived too
and checked equal to the printed form. The sources X1*, X2*, Y1*, Y2*, a*, c*, ν_κ* are
used as printed, up to the errata below (their collisional parts are checked, see below).

Integral equations (heated steady state, so no ζ-derivative terms): each coefficient
X of f0^(1) = 𝓐0·∇lnT + 𝓑0·∇ln n0 + 𝓒0·∇ln n obeys
    (F + L0) X = source_X - K X_gas,
with X = f0M V Σ_k b_k S^(k)(m0V²/2T0), the gas distortions 𝓐 = (a*/ν) fM V S^(1)(mV²/2T)
and 𝓑 = (c*/ν) fM V S^(1) (the kinetic part of a* is 1/ν_κ*, which fixes this
normalization: ``collision_integrals.gas_thermal_frequency`` equals (a10)), and
D0* = -(m0ν/(n0Td)) ∫V·𝓑0 = -νγ b0 (the same for D^T* with 𝓐0 and D* with 𝓒0).

Normalization map (engine units of ``collision_integrals``: m0/T0 = 2θ, n0 = ν = 1).
Galerkin rows j = 0, 1 (ψ = V S^(j)) are multiplied by ρ_j, unknowns b_k = σ_k x_k:
    ρ0 = -γ m0/(n0 d T0)          fixed by ν1* = ν_D* (n4); equivalently 𝓑0's source -> γ
    ρ1 = 2γ m0/(n0 d (d+2) T0)    fixed by the kinetic part γ^-1 of X2* (a5): row 1 of 𝓐0's
                                  kinetic source, -f0M V (x - d/2), projects to γ = γ²·γ^-1
    σ0 = -1/(νγ)                  so that x0 = D0* (resp. D^T*, D*)
    σ1 = +1/(νγ)                  free (it cancels from every coefficient); chosen so ν4* > 0
giving, with L_jk = lorentz_element(j, k), K_jk = coupling_element(j, k):
    ν1* = ρ0 σ0 L00,  ν2* = ρ0 σ1 L01,  ν5* = ρ1 σ0 L10,  ν4* = ρ1 σ1 L11,
    ν3* = ρ0 K01/γ²,  ν6* = ρ1 K11/γ²  (the coupling enters as -a*γ²ν3*, -a*γ²ν6*),
and the thermostat F, whose only element in the 2×2 block is F10, contributes
ρ1 σ0 F10 = -θζ* to the (1,0) entry. Checks that pin the map (tests/test_collision_integrals.py,
tests/test_second_sonine_limits.py): ν1* = ν_D*; the kinetic parts of X1*, Y1* come out as printed; ν3* = (a11) exactly. With
the same map, the collisional-transfer rows derived by the engine equal the collisional parts
of X1* and γ²X2* exactly. The 𝓒0 rows equal those of Y1* and γ²Y2* up to one common
factor, namely the replacement χ0 n σ12^d π^(d/2)/Γ(d/2+1) -> φ∂φ(μ0/T) (the revised-Enskog
μ0 prescription, not derived here). See ``collisional_source_rows``.
Then C and D are defined by writing ν6* in the printed form (a12), with
(d+2)(1+θ)D the part of ν6* coming from the constant (d+2)/2 of the gas's S^(1) and C
the part from its -mV²/2T.

The derived closed forms, with P = π^((d-1)/2)/Γ(d/2) ((1+ω)/2)^(d-1) χ0 μ (1+α0),
μ = m/(m+m0), θ = M/γ, x = μ(1+α0)(1+θ) (``tests/test_second_sonine_limits.py`` checks
these against the engine):
    ν1* = 2P (1+θ)^(1/2) / (d θ^(1/2))                                           (= ν_D*)
    ν2* = P / (d θ^(1/2) (1+θ)^(1/2))
    ν4* = P [12x² - (3d(1+θ) + 24θ + 33)x + 2d(1+θ)(3θ+4) + 12θ² + 40θ + 25]
            / (d(d+2) θ^(1/2) (1+θ)^(3/2))
    ν5* = 2P [4x² - (d(1+θ) + 2θ + 11)x + 2d(1+θ) + 4θ + 7] / (d(d+2) θ^(1/2) (1+θ)^(1/2))
    ν3* = -P θ^(3/2) / (d γ (1+θ)^(1/2))                                          (= (a11))
    ν6* = -3P θ^(3/2) (x-1)(4x+1) / (d(d+2) γ (1+θ)^(3/2))
    C   = 4[(d+5)θ + d+2] x² - 9[(d+3)θ + d+2] x + 3[(d+1)θ + d+2],   D = -4x² + 9x - 3
    (1,0) thermostat entry: -θζ*.

Errata (ERRATA.md):
    E6  (a1)-(a3): the determinant carries θζ* = Mζ*/γ (= ζ0* on (n4.1)), not ζ*;
    E7  (a7): Y2* lacks the kinetic term φ(∂γ/∂φ)/γ².
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from . import collision_integrals as ci
from .cooling_rates import zeta_star
from .equation_of_state import beta, pressure
from .first_sonine import X1_star, Y1_star
from .symbols import (
    alpha, alpha0, chi, chi0, d, dchi, dgamma, dmu0, gamma, mass_fractions, omega, phi,
    sphere_prefactor, theta,
)


def _dim(d_) -> sp.Expr:
    """Exact dimension: 3.0 -> 3, so that caches and Gamma functions stay exact."""
    d_ = sp.sympify(d_)
    if d_.is_Float and d_ == int(d_):
        return sp.Integer(int(d_))
    return d_


def _row_factors(d_: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """(ρ0, ρ1) in engine units (m0/T0 = 2θ, n0 = 1), θ = ci.theta."""
    th = ci.theta
    return -2 * th * gamma / d_, 4 * th * gamma / (d_ * (d_ + 2))


@lru_cache(maxsize=None)
def _frequencies_engine(d_: sp.Expr) -> dict[str, sp.Expr]:
    """ν1*..ν6*, the thermostat entry, C, D in engine variables (θ, μ) and γ."""
    r0, r1 = _row_factors(d_)
    s0, s1 = -1 / gamma, 1 / gamma
    L = {(j, k): ci.lorentz_element(j, k, d_) for j in (0, 1) for k in (0, 1)}
    K01, K10, K11 = (ci.coupling_element(j, k, d_) for j, k in ((0, 1), (1, 0), (1, 1)))
    zs = sp.Symbol("zeta_star", positive=True)
    out = {
        "nu1_star": r0 * s0 * L[0, 0],
        "nu2_star": r0 * s1 * L[0, 1],
        "nu5_star": r1 * s0 * L[1, 0],
        "nu4_star": r1 * s1 * L[1, 1],
        "nu3_star": r0 * K01 / gamma**2,
        "nu6_star": r1 * K11 / gamma**2,
        # (1,0) entry of the thermostat, per unit zeta*: -theta (erratum E6)
        "thermostat_10": (r1 * s0 * ci.thermostat_element(1, 0, d_, zs)).diff(zs),
    }
    # C, D of (a12): nu6* = pre (theta/(1+theta))^(3/2) [C + (d+2)(1+theta) D]
    th, mu = ci.theta, ci.mu
    pre = (-sphere_prefactor(d_) / (d_ * (d_ + 2)) * ((1 + omega) / 2) ** (d_ - 1) * chi0
           * (mu / (th * gamma)) * (1 + alpha0) * (th / (1 + th)) ** sp.Rational(3, 2))
    # calM^2/calM0 = mu/M = mu/(theta gamma)
    d_part = r1 * (d_ + 2) / 2 * K10 / gamma**2
    out["D"] = sp.expand(sp.cancel(d_part / (pre * (d_ + 2) * (1 + th))))
    out["C"] = sp.expand(sp.cancel((out["nu6_star"] - d_part) / pre))
    return {k: v if k in ("C", "D") else sp.factor(v) for k, v in out.items()}


def collision_frequencies(d_: sp.Expr = d) -> dict[str, sp.Expr]:
    """{'nu1_star', ..., 'nu6_star', 'C', 'D', 'thermostat_10'} in the state symbols.

    'thermostat_10' is the coefficient of ζ* in the (1,0) entry of the reduced 2×2 matrix:
    -θ = -M/γ (the printed (a1)-(a3) have -1; erratum E6).
    """
    d_ = _dim(d_)
    return {k: ci.to_state(v) for k, v in _frequencies_engine(d_).items()}


def X2_star(d_: sp.Expr = d) -> sp.Expr:
    """(a5) as printed."""
    cM, cM0 = mass_fractions()
    bracket = (cM * gamma / cM0 * ((d_ + 2) * (cM0**2 - 1) + (2 * d_ - 5 - 9 * alpha0) * cM0 * cM
                                   + (d_ - 1 + 3 * alpha0 + 6 * alpha0**2) * cM**2)
               + 6 * cM**2 * (1 + alpha0) ** 2)
    return (1 / gamma + 1 / (2 * (d_ + 2)) * cM0**2 / cM * (1 + omega) ** d_ * gamma**-3
            * chi0 * phi * (1 + alpha0) * bracket)  # (a5)


def Y2_star(d_: sp.Expr = d, printed: bool = False) -> sp.Expr:
    """(a7), plus the kinetic term φ(∂γ/∂φ)/γ² that the print lacks (E7) unless printed=True."""
    cM, cM0 = mass_fractions()
    th = theta()
    brace = (((d_ + 8) * cM0**2 + (7 + 2 * d_ - 9 * alpha0) * cM0 * cM
              + (2 + d_ + 3 * alpha0**2 - 3 * alpha0) * cM**2) * th
             + 3 * cM**2 * (1 + alpha0) ** 2 * th**3
             + ((d_ + 2) * cM0**2 + (2 * d_ - 5 - 9 * alpha0) * cM0 * cM
                + (d_ - 1 + 3 * alpha0 + 6 * alpha0**2) * cM**2) * th**2
             - (d_ + 2) * th * (1 + th))
    y2 = 1 / (2 * (d_ + 2)) * cM**2 / cM0 * (1 + alpha0) * dmu0 * brace  # (a7), dmu0 = φ∂φ(μ0/T)
    if printed:
        return y2
    return y2 + phi * dgamma / gamma**2  # E7: kinetic part, row 1 of -f0M V (x-d/2) φ∂φlnγ


def nu_kappa_star(d_: sp.Expr = d) -> sp.Expr:
    """(a10)"""
    return (8 / (d_ * (d_ + 2)) * sphere_prefactor(d_) / sp.sqrt(2) * chi * (1 + alpha)
            * ((d_ - 1) / 2 + sp.Rational(3, 16) * (d_ + 8) * (1 - alpha)))  # (a10)


def a_star(d_: sp.Expr = d) -> sp.Expr:
    """(a8)"""
    return (1 + 3 * 2 ** (d_ - 3) / (d_ + 2) * phi * chi * (1 + alpha) ** 2 * (2 * alpha - 1)) / nu_kappa_star(d_)


def c_star(d_: sp.Expr = d) -> sp.Expr:
    """(a9)"""
    return (-3 / nu_kappa_star(d_) * 2 ** (d_ - 3) / (d_ + 2) * phi * (2 * chi + phi * dchi)
            * alpha * (1 - alpha**2))  # (a9)


def determinant(d_: sp.Expr = d, printed: bool = False) -> sp.Expr:
    """ν1*ν4* - ν2*(ν5* - θζ*)  (denominator of (a1)-(a3), with E6); printed=True: ζ*."""
    d_ = _dim(d_)
    nu = collision_frequencies(d_)
    zf = zeta_star(d_) if printed else -nu["thermostat_10"] * zeta_star(d_)
    return nu["nu1_star"] * nu["nu4_star"] - nu["nu2_star"] * (nu["nu5_star"] - zf)


def coefficients(d_: sp.Expr = d) -> dict[str, sp.Expr]:
    """{'D0_star', 'DT_star', 'D_star'} in the second Sonine approximation, (a1)-(a3),
    in the symbols of derivations.symbols.STATE only."""
    d_ = _dim(d_)
    nu = collision_frequencies(d_)
    n2, n3, n4, n6 = (nu[k] for k in ("nu2_star", "nu3_star", "nu4_star", "nu6_star"))
    det = determinant(d_)
    a, c = a_star(d_), c_star(d_)
    return {
        "D0_star": n4 * gamma / det,                                                     # (a1)
        "DT_star": (n4 * (X1_star(d_) - a * gamma**2 * n3)
                    - gamma**2 * n2 * (X2_star(d_) - a * n6)) / det,                   # (a2)
        "D_star": (n4 * (Y1_star(d_) - c * gamma**2 * n3)
                   - gamma**2 * n2 * (Y2_star(d_) - c * n6)) / det,                    # (a3)
    }


def kinetic_source_rows(d_: sp.Expr = d) -> dict[str, tuple[sp.Expr, sp.Expr]]:
    """Rows 0, 1 (scaled by ρ0, ρ1) of the kinetic sources of 𝓑0, 𝓐0, 𝓒0:
        -f0M V,  -f0M V[(x - d/2) - θp*],  -f0M V[(x - d/2) φ∂φlnγ - θβ],  x = m0V²/2T0,
    from -(V·∇ + ∇p/ρ·∂_V) f0M with T0 = γ(φ)T (gravity cancels against ∂t u).
    Printed counterparts: (γ, 0), (kinetic X1*, γ²·γ^-1), (kinetic Y1*, γ²·[kinetic Y2*])."""
    d_ = _dim(d_)
    x = sp.Symbol("x")
    th = ci.theta
    rows = _row_factors(d_)

    def project(h: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
        # ∫ f0M V² S^j(x) h(x) = d/(2θ) <S^j h>
        return tuple(sp.simplify(ci.to_state(r * d_ / (2 * th)
                                             * ci._weight_moment(ci.sonine(j, x, d_) * h, x, d_)))
                     for j, r in enumerate(rows))

    dlng = phi * dgamma / gamma
    return {
        "B0": project(-sp.Integer(1)),
        "A0": project(-((x - d_ / 2) - th * pressure(d_))),
        "C0": project(-((x - d_ / 2) * dlng - th * beta(d_))),
    }


def collisional_source_rows(d_: sp.Expr = d) -> dict[str, tuple[sp.Expr, sp.Expr]]:
    """Rows 0, 1 (scaled by ρ0, ρ1) of the collisional-transfer sources, derived:
    'A0': the gas's ∇lnT gradient, ∇fM = fM (x2 - d/2)∇lnT = fM (S^0 - S^1)∇lnT; to be
          compared with the collisional parts of X1* (a4) and γ²X2* (a5);
    'n':  the gas's ∇ln n gradient, ∇fM = fM ∇ln n, without the ∇χ0 terms and the μ0
          prescription of the revised Enskog theory; (a6), (a7) carry it with
          χ0 n σ12^d π^(d/2)/Γ(d/2+1) replaced by φ∂φ(μ0/T)."""
    d_ = _dim(d_)
    r0, r1 = _row_factors(d_)
    T = ci.transfer_element
    return {
        "A0": tuple(ci.to_state(r * (T(j, 0, d_) - T(j, 1, d_))) for j, r in enumerate((r0, r1))),
        "n": tuple(ci.to_state(r * T(j, 0, d_)) for j, r in enumerate((r0, r1))),
    }


@lru_cache(maxsize=None)
def _galerkin_B0(N: int, d_: sp.Expr) -> tuple[sp.Matrix, sp.Matrix]:
    """(F + L0) block and source of the 𝓑0 problem with N Sonine polynomials, in the
    state symbols: rows ψ = V S^(j), columns f0M V S^(k), source -∫ V·V f0M δ_j0."""
    A = sp.Matrix(N, N, lambda j, k: ci.to_state(
        ci.lorentz_element(j, k, d_) + ci.thermostat_element(j, k, d_, zeta_star(d_))))
    src = sp.Matrix(N, 1, lambda j, _: -ci.to_state(ci.norm(0, d_)) if j == 0 else 0)
    return A, src


def D0_star_sonine(N: int, d_: sp.Expr = d, at: dict | None = None) -> sp.Expr:
    """D0* in the N-th Sonine approximation: Galerkin solution of (F + L0)𝓑0 = -V f0M with
    N Sonine polynomials (needs only collision integrals and F), D0* = -νγ b0.
    N=1 is (n2), N=2 is (a1) (with E6). Returned in the state symbols (unsimplified for
    N > 2); with ``at`` (state symbol -> value) the values are substituted into the
    matrix before solving, which is much faster for N >= 4."""
    if N < 1:
        raise ValueError("N >= 1")
    A, src = _galerkin_B0(int(N), _dim(d_))
    if at is not None:
        A, src = A.subs(at), src.subs(at)
    b = A.LUsolve(src)
    D0 = -gamma * b[0]
    return D0.subs(at) if at is not None else D0
