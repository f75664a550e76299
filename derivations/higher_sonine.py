"""Sonine approximation of any order N to D0*, D^T*, D* (the Galerkin problem behind (a1)-(a3)).

The integral equations of ``second_sonine`` (heated steady state, no ζ-derivative terms)

    (F + L0) X = source_X - K X_gas,          X ∈ {𝓑0, 𝓐0, 𝓒0},

are projected with N intruder polynomials, X = f0M V Σ_{k<N} b_k S^(k)(θV²), onto the rows
ψ = V S^(j)(θV²), j < N (engine units of ``collision_integrals``: n = n0 = σ = T = ν = 1,
m = 2, m0 = 2M, θ = M/γ). D0* = -γ b0 for 𝓑0, D^T* = -γ b0 for 𝓐0, D* = -γ b0 for 𝓒0
(the same map as ``second_sonine.D0_star_sonine``; unscaled rows, so no ρ_j, σ_k here).

Every piece is derived from the collision-integral engine:

* L0 + F: ``lorentz_element`` + ``thermostat_element`` (F = -(ξ²/2)∇²_v, ξ² = ζ*/2; the
  intruder feels the gas's acceleration, which gives θζ* in the (1, 0) entry, erratum E6).
* Kinetic sources, from -(V·∇ + ∇p/ρ·∂_V) f0M with T0 = γ(φ)T (``second_sonine.kinetic_source_rows``):
  𝓑0: -f0M V;  𝓐0: -f0M V[(x - d/2) - θp*];  𝓒0: -f0M V[(x - d/2)φ∂φlnγ - θβ],  x = θV².
  They live in S^(0), S^(1): rows j ≥ 2 vanish by orthogonality.
* Collisional transfer (first-order Enskog-Lorentz operator, the partner at r + σ12σ):
  ``transfer_element``. The gas's ∇lnT gives ∇fM = fM (S^0 - S^1)(V²)∇lnT; its ∇ln n gives
  fM ∇ln n, and every other density-like factor of the partner (∇χ0 in revised Enskog theory)
  multiplies the *same* velocity kernel, because it only rescales the partner's Maxwellian.
  The revised-Enskog μ0 prescription (the combination that makes the ∇ln n force the
  gradient of μ0 at constant T) is therefore one velocity-independent factor, the same in
  every row j: χ0 n σ12^d π^(d/2)/Γ(d/2+1) -> φ∂φ(μ0/T). At N = 2 this reproduces
  (a6), (a7) (``tests/test_second_sonine_limits.py`` checks rows 0 and 1 share the factor).
* Gas coupling K_jk = ``coupling_element`` (gas Sonine variable V²), fed by the gas's own
  first-order distribution X_gas = fM V Σ_{k=1}^{N-1} g_k S^(k)(V²), solved here from the
  gas's own Galerkin problem with the same engine at gas values (θ = 1, μ = 1/2, α0 -> α,
  χ0 -> χ, ω -> 1): (F + L) X_gas = gas source, L X = -χ(J[X, fM] + J[fM, X]) =
  Lorentz + coupling elements. The rows are j = 1 ... N-1: the S^(0) component of X_gas is
  zero (the first-order distribution carries no momentum), and its row is the solvability
  condition (momentum conservation), which the gas sources satisfy identically.
  Gas sources: ∇lnT: -fM V[(V² - d/2) - p*] + transfer (S^0 - S^1); ∇ln n: -fM V(1 - β) +
  transfer of fM ∇ln n with the standard Enskog midpoint factor χ -> χ + φ∂φχ/2.
  At N = 2 this is one polynomial and g_1 = a* (a8) for ∇lnT, g_1 = c* (a9) for ∇ln n.

The intruder uses N polynomials S^0 ... S^(N-1), the gas N - 1 (S^1 ... S^(N-1)): then for
mechanically equivalent particles X = (0, g_1, ..., g_(N-1)) solves the intruder's system
(its rows j ≥ 1 are the gas's rows, its row 0 is momentum conservation), so D^T*[N] = 0 and
D0*[N] = -D*[N] hold at every N, not only in the limit.

N = 1 is (n2), (n3), (5); N = 2 is (a1)-(a12) with errata E6, E7 (tests/test_higher_sonine.py).
Nothing in the paper's framework is missing at N > 2: every dense term is derived.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from . import collision_integrals as ci
from .cooling_rates import zeta_star
from .equation_of_state import beta, pressure
from .symbols import STATE, alpha, chi, chi0, d, dchi, dgamma, dmu0, gamma, omega, phi

#: Highest Sonine order the package emits.
N_MAX = 8

th, mu = ci.theta, ci.mu


def _dim(d_) -> sp.Expr:
    d_ = sp.sympify(d_)
    if d_.is_Float and d_ == int(d_):
        return sp.Integer(int(d_))
    return d_


def phi_units(d_: sp.Expr) -> sp.Expr:
    """φ in engine units n = σ = 1: π^(d/2)/(2^(d-1) d Γ(d/2)). Transfer terms are ∝ n σ^d."""
    return sp.pi ** (d_ / 2) / (2 ** (d_ - 1) * d_ * sp.gamma(d_ / 2))


def density_transfer_factor(d_: sp.Expr, slot: sp.Expr = dmu0) -> sp.Expr:
    """The one velocity-independent factor of the ∇ln n collisional transfer in every row of
    𝓒0's source (multiplying ``transfer_element(j, 0)``, engine units n = σ = 1):
    slot/(χ0 ((1+ω)/2)^d π^(d/2)/Γ(d/2+1)), slot = φ∂φ(μ0/T) in the revised Enskog theory.
    ``derivations.contact_rule`` derives what the slot holds when χ0 is read at a point."""
    return slot / (chi0 * ((1 + omega) / 2) ** d_ * sp.pi ** (d_ / 2) / sp.gamma(d_ / 2 + 1))


def _project(j: int, h: sp.Expr, x: sp.Symbol, d_: sp.Expr, theta_value: sp.Expr = th) -> sp.Expr:
    """∫ f0M V·V S^(j)(x) h(x) = d/(2θ) <S^j h>  (x = θV², f0M normalized to 1)."""
    return d_ / (2 * theta_value) * ci._weight_moment(ci.sonine(j, x, d_) * h, x, d_)


# --------------------------------------------------------------------------------------
# The intruder's N x N problem (engine variables θ, μ; state symbols otherwise)
# --------------------------------------------------------------------------------------
@lru_cache(maxsize=None)
def intruder_matrix(N: int, d_: sp.Expr, horner: bool = False) -> sp.Matrix:
    """(L0 + F)_jk, j, k < N."""
    zs = zeta_star(d_)
    return sp.Matrix(N, N, lambda j, k: ci.lorentz_element(j, k, d_, horner) + ci.thermostat_element(j, k, d_, zs))


@lru_cache(maxsize=None)
def coupling_matrix(N: int, d_: sp.Expr, horner: bool = False) -> sp.Matrix:
    """K_jk, j < N, k = 1 ... N-1 (column k-1): row j fed by the gas's fM V S^(k)(V²)."""
    return sp.Matrix(N, N - 1, lambda j, k: ci.coupling_element(j, k + 1, d_, horner))


@lru_cache(maxsize=None)
def intruder_sources(N: int, d_: sp.Expr, horner: bool = False) -> dict[str, sp.Matrix]:
    """Kinetic + collisional-transfer sources of 𝓑0, 𝓐0, 𝓒0, rows j < N (no gas coupling)."""
    x = sp.Symbol("x")
    def T(j, k, d_):
        return ci.transfer_element(j, k, d_, horner)

    to_phi = phi / phi_units(d_)
    mu0_factor = density_transfer_factor(d_)
    h_A = -((x - d_ / 2) - th * pressure(d_))
    h_C = -((x - d_ / 2) * phi * dgamma / gamma - th * beta(d_))
    kin = {k: [_project(j, h, x, d_) if j < 2 else 0 for j in range(N)]
           for k, h in (("B0", -sp.Integer(1)), ("A0", h_A), ("C0", h_C))}
    return {
        "B0": sp.Matrix(kin["B0"]),
        "A0": sp.Matrix([kin["A0"][j] + to_phi * (T(j, 0, d_) - T(j, 1, d_)) for j in range(N)]),
        "C0": sp.Matrix([kin["C0"][j] + mu0_factor * T(j, 0, d_) for j in range(N)]),
    }


# --------------------------------------------------------------------------------------
# The gas's own (N-1) x (N-1) problem: its first-order distribution
# --------------------------------------------------------------------------------------
def _at_gas(moment, j: int, k: int, theta_powers, d_: sp.Expr) -> sp.Expr:
    """Rational part of an engine element at θ = 1, κ = (1+α)/2 (gas-gas collisions), exact,
    as a Horner sum in (1+α)/2 (faster and better conditioned than substituting)."""
    w = ci._combine(moment, ci.sonine_coefficients(j, d_), ci.sonine_coefficients(k, d_), theta_powers, d_)
    coeffs: dict[int, sp.Expr] = {}
    for (_, p), c in w.num.items():
        coeffs[p] = coeffs.get(p, 0) + w.num.ring.domain.to_sympy(c)
    x, e = (1 + alpha) / 2, sp.Integer(0)
    for p in range(max(coeffs, default=0), -1, -1):
        e = e * x + coeffs.get(p, 0)
    return e / 2**w.b


@lru_cache(maxsize=None)
def gas_matrix(N: int, d_: sp.Expr) -> sp.Matrix:
    """(L + F)_jk of the gas, j, k = 1 ... N-1 (index j-1): ``lorentz_element`` +
    ``coupling_element`` + ``thermostat_element`` at gas values; functions of α, χ only."""
    zs = zeta_star(d_)
    pre = -chi * ci.sphere_prefactor(d_) * sp.sqrt(2)  # -χ σ^(d-1) π^((d-1)/2)/Γ(d/2) sqrt((1+θ)/θ)

    def element(j, k):
        w = (_at_gas(ci._self_moment, j, k, lambda p, q: p + q, d_)
             + _at_gas(ci._coupling_moment, j, k, lambda p, q: p, d_))
        return pre * w + ci.thermostat_element(j, k, d_, zs).subs(th, 1)

    return sp.Matrix(N - 1, N - 1, lambda j, k: element(j + 1, k + 1))


@lru_cache(maxsize=None)
def gas_sources(N: int, d_: sp.Expr, rows: tuple[int, ...] | None = None) -> dict[str, sp.Matrix]:
    """Gas sources of its ∇lnT ('A') and ∇ln n ('B') distortions, rows 1 ... N-1
    (``rows=(0,)`` gives the solvability row instead)."""
    x = sp.Symbol("x")
    rows = tuple(range(1, N)) if rows is None else rows
    to_phi = phi / phi_units(d_)
    midpoint = (chi + phi * dchi / 2) / chi
    pre = chi * ci._common_odd(d_)  # transfer_element's χ0 ((1+ω)/2)^d π^(d/2)/Γ(d/2) at ω = 1

    def T(j, k):
        return pre * _at_gas(ci._transfer_moment, j, k, lambda p, q: p, d_)

    A = [_project(j, -((x - d_ / 2) - pressure(d_)), x, d_, 1) + to_phi * (T(j, 0) - T(j, 1)) for j in rows]
    B = [_project(j, -(1 - beta(d_)), x, d_, 1) + to_phi * midpoint * T(j, 0) for j in rows]
    return {"A": sp.Matrix(A), "B": sp.Matrix(B)}


# --------------------------------------------------------------------------------------
# Solutions
# --------------------------------------------------------------------------------------
def _solve(A: sp.Matrix, b: sp.Matrix) -> sp.Matrix:
    return A.LUsolve(b)


def gas_distortions(N: int, d_: sp.Expr = d, at: dict | None = None) -> dict[str, sp.Matrix]:
    """(g_1 ... g_(N-1)) of the gas's ∇lnT and ∇ln n distortions; at N = 2, (a*) and (c*)."""
    d_ = _dim(d_)
    G, s = gas_matrix(N, d_), gas_sources(N, d_)
    if at is not None:
        G, s = G.subs(at), {k: v.subs(at) for k, v in s.items()}
    return {k: _solve(G, v) for k, v in s.items()}


def coefficients_at(N: int, d_: sp.Expr, at: dict) -> dict[str, sp.Expr]:
    """{'D0_star', 'DT_star', 'D_star'} of order N with the state values ``at`` substituted
    (state symbols -> numbers; θ, μ follow from M, γ) before solving: exact for rational
    input, fast enough for N = 8."""
    d_ = _dim(d_)
    eng = dict(at)
    eng.update({th: at[sp.Symbol("M", positive=True)] / at[gamma],
                mu: 1 / (1 + at[sp.Symbol("M", positive=True)])})
    A = intruder_matrix(N, d_).subs(eng)
    src = {k: v.subs(eng) for k, v in intruder_sources(N, d_).items()}
    if N > 1:
        g = gas_distortions(N, d_, at)
        K = coupling_matrix(N, d_).subs(eng)
        src["A0"] = src["A0"] - K * g["A"]
        src["C0"] = src["C0"] - K * g["B"]
    g0 = eng[gamma]
    return {"D0_star": -g0 * _solve(A, src["B0"])[0],
            "DT_star": -g0 * _solve(A, src["A0"])[0],
            "D_star": -g0 * _solve(A, src["C0"])[0]}


def coefficients(N: int, d_: sp.Expr = d) -> dict[str, sp.Expr]:
    """Closed forms of order N in the state symbols (practical for N <= 2; the package emits
    the matrix elements instead and solves the N x N system in the kernel)."""
    d_ = _dim(d_)
    A = intruder_matrix(N, d_)
    src = dict(intruder_sources(N, d_))
    if N > 1:
        g = gas_distortions(N, d_)
        K = coupling_matrix(N, d_)
        src["A0"] = src["A0"] - K * g["A"]
        src["C0"] = src["C0"] - K * g["B"]
    return {"D0_star": ci.to_state(-gamma * _solve(A, src["B0"])[0]),
            "DT_star": ci.to_state(-gamma * _solve(A, src["A0"])[0]),
            "D_star": ci.to_state(-gamma * _solve(A, src["C0"])[0])}


# --------------------------------------------------------------------------------------
# The whole order-N problem as named pieces (for the generator and the mpmath checks)
# --------------------------------------------------------------------------------------
@lru_cache(maxsize=None)
def system(N: int, d_: sp.Expr) -> dict[str, sp.Matrix]:
    """Every piece of the order-N problem in the state symbols plus θ = M/γ and
    κ = (1+α0)/(1+M) (``collision_integrals.theta``, ``.kappa``), the engine's numerators in
    Horner form: 'A' (N x N, L0 + F), 'K' (N x N-1), sources 'sB', 'sA',
    'sC' (N x 1), the gas's 'G' (N-1 x N-1) and its sources 'gA', 'gB' (N-1 x 1). Then
        g_A = G⁻¹ gA,  g_B = G⁻¹ gB,
        b^X = A⁻¹ (s_X - K g),  D0* = -γ b0^B,  D^T* = -γ b0^A (g_A),  D* = -γ b0^C (g_B)."""
    d_ = _dim(d_)
    src = intruder_sources(N, d_, True)
    out = {"A": intruder_matrix(N, d_, True), "sB": src["B0"], "sA": src["A0"], "sC": src["C0"]}
    if N > 1:
        gs = gas_sources(N, d_)
        out.update({"K": coupling_matrix(N, d_, True), "G": gas_matrix(N, d_), "gA": gs["A"], "gB": gs["B"]})
    return out


#: Arguments of the functions built from :func:`system`.
SYSTEM_ARGS = (*STATE, ci.theta, ci.kappa)


def solve_system(values: dict, N: int, gamma_value, solve, matmul=lambda a, b: a * b) -> dict:
    """D0*, D^T*, D* from numeric pieces of :func:`system` (any number type, any ``solve(A, b)``)."""
    sA, sC = values["sA"], values["sC"]
    if N > 1:
        G, K = values["G"], values["K"]
        sA = sA - matmul(K, solve(G, values["gA"]))
        sC = sC - matmul(K, solve(G, values["gB"]))
    A = values["A"]
    return {"D0_star": -gamma_value * solve(A, values["sB"])[0],
            "DT_star": -gamma_value * solve(A, sA)[0],
            "D_star": -gamma_value * solve(A, sC)[0]}


@lru_cache(maxsize=None)
def _lambdified(N: int, d_: sp.Expr, modules: str):
    pieces = system(N, d_)
    names = list(pieces)
    f = sp.lambdify(SYSTEM_ARGS, [pieces[k] for k in names], modules=modules)
    return names, f


def evaluate_mp(N: int, d_: sp.Expr, state: tuple, dps: int = 50) -> dict[str, "object"]:
    """D0*, D^T*, D* of order N at one state point (values in the order of symbols.STATE),
    the same expressions as the generated kernel, evaluated in ``dps``-digit mpmath."""
    import mpmath as mp

    names, f = _lambdified(N, _dim(d_), "mpmath")
    with mp.workdps(dps):
        vals = [mp.mpf(v) for v in state]
        Mv, gv, a0 = vals[0], vals[5], vals[4]
        pieces = {k: mp.matrix(v) for k, v in zip(names, f(*vals, Mv / gv, (1 + a0) / (1 + Mv)))}
        return solve_system(pieces, N, vals[5], mp.lu_solve)
