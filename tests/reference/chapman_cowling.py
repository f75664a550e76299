r"""Classical (elastic, d = 3) reference for the tracer diffusion coefficients D0*, D^T*, D*.

An *independent* computation of the elastic hard-sphere limit of the paper's first and
second Sonine coefficients, built only from classical kinetic theory:

* the Chapman–Cowling bracket integrals of a binary mixture expressed through the
  Omega integrals (Chapman & Cowling, "The Mathematical Theory of Non-Uniform Gases",
  3rd ed. (1970), ch. 9; the paper's reference for the elastic limit is Mason 1954, whose second
  approximations for mixtures are built from the same brackets), evaluated for rigid
  elastic spheres and checked here against quadrature of the bracket definitions;
* the Enskog equation for dense mixtures (Thorne's extension, Chapman & Cowling ch. 16),
  with the density-gradient force in its *revised* Enskog form (van Beijeren & Ernst,
  Physica 68, 437 (1973); López de Haro, Cohen & Kincaid, J. Chem. Phys. 78, 2746 (1983);
  tracer case: López de Haro & Cohen, J. Chem. Phys. 80, 408 (1984)), i.e. the gradient of
  the intruder's chemical potential at constant T;
* the equilibrium closures of the paper: chi (7.2) Carnahan–Starling, chi0 (7.3)
  Boublik/BMCSL in the tracer limit, mu0 (7.4), transcribed here again (not imported).

Citations of C&C are by chapter of the 3rd edition (1970); every formula used is also
re-derived or re-checked numerically here (see the self-tests), so none rests on a citation.

Nothing here imports or reads ``derivations/collision_integrals.py`` or
``derivations/second_sonine.py``; it does not import ``derivations`` at all.

Notation (species 0 = tracer/intruder, mass m0, diameter sigma0; gas: m, sigma)
--------------------------------------------------------------------------------
M = m0/m, omega = sigma0/sigma, sigma12 = (sigma+sigma0)/2, phi = pi n sigma^3/6,
calM0 = M1 = m0/(m0+m), calM = M2 = m/(m0+m)  (Chapman–Cowling's M1, M2 with 1 = tracer),
scaled peculiar velocities C0 = V (m0/2T)^(1/2), C = V (m/2T)^(1/2),
Sonine polynomials S^(0)(x) = 1, S^(1)(x) = 5/2 - x  (index 3/2).

Brackets (C&C ch. 4): for functions F, G of the tracer velocity,
    [F, G]'_01  = (1/(2 n0 n)) ∫∫∫ f0 f (F_0 - F_0')(G_0 - G_0') sigma12^2 (k·g) Θ(k·g) dk dv0 dv,
and with F on the gas, G on the tracer,
    [F, G]''_01 = (1/(2 n0 n)) ∫∫∫ f0 f (F - F')(G_0 - G_0') sigma12^2 (k·g) Θ(k·g) dk dv0 dv.
For rigid spheres (C&C ch. 9; Omega^(l)(r) = ((r+1)!/2) [1 - (1+(-1)^l)/(2(l+1))]
pi sigma12^2 (T/(2 pi mu))^(1/2), mu the reduced mass), in units of Omega^(1)(1):
    a00 = [C0, C0]'                = 8 M2 Ω11
    a01 = [S1 C0, C0]'             = -8 M2^2 (Ω12 - 5/2 Ω11)
    a11 = [S1 C0, S1 C0]'          = 8 M2 [5/4 (6 M1^2 + 5 M2^2) Ω11 - 5 M2^2 Ω12 + M2^2 Ω13 + 2 M1 M2 Ω22]
    h0  = [S1 C (gas), C0]''       = 8 M1^(3/2) M2^(1/2) (Ω12 - 5/2 Ω11)
    h1  = [S1 C (gas), S1 C0]''    = -8 (M1 M2)^(3/2) [55/4 Ω11 - 5 Ω12 + Ω13 - 2 Ω22]
(h0 is C&C's [S1(C1^2)C1, C2]''_12 with the labels 1 <-> 2 exchanged; it also follows from
a01 by momentum conservation.)  Rigid spheres: Ω11 : Ω12 : Ω13 : Ω22 = 1 : 3 : 12 : 2.

The first-order (Navier–Stokes) equation of the tracer (Enskog–Lorentz, elastic)
-------------------------------------------------------------------------------
With f0 = f0^(0) (1 + Φ0), f0^(0) the Maxwellian at the common temperature T (elastic:
gamma = 1), the vector part of the Chapman–Enskog equation is

  f0^(0) (2T/m0)^(1/2) C0 · { ∇ln n0 + [φ∂φ(μ0/T) - M β] ∇ln n
                              + [s0_T + s1_T S1(C0^2)] ∇ln T }
      = -n0 n chi0 ( I'_01(Φ0) + I''_01(Φ_gas) ),

where (my derivation of the classical Enskog/Thorne collisional-transfer terms, C&C ch. 16,
reproduced so that it can be checked):
* kinetic part: ∇ln f0^(0) gives ∇ln n0 + (C0^2 - 3/2)∇ln T; the Euler acceleration
  ∂t u = -∇p/ρ gives -(m0/(ρT))∇p = -M β ∇ln n - M p* ∇ln T, with p* = 1 + 4 φ chi
  (Carnahan–Starling Enskog pressure) and β = ∂φ(φ p*);
* collisional transfer of the gas's density at the contact point sigma12 k: in revised
  Enskog theory the kinetic ∇ln n0 and all collisional density-gradient terms combine into
  (1/T)(∇μ0)_T; in the tracer limit the ∇n0 part of the excess is O(n0) and drops, leaving
  φ∂φ(μ0/T) ∇ln n with no S1 component (the collision kernel (k·g)k integrates to (2π/3)g);
* collisional transfer of the gas's temperature: expanding f^(0)(v, r ∓ sigma12 k) in the
  gain and loss terms, with v' = v + 2 M1 (k·g) k, and the hemisphere integrals
  ∫Θ(k·ĝ)(k·ĝ) k = 2π/3 ĝ, ∫Θ(k·ĝ)(k·ĝ)^2 k k = (2π/15)(1 + 2ĝĝ), ∫Θ(k·ĝ)(k·ĝ)^3 k = 2π/5 ĝ,
  give the extra source  κ [-2 M1 + 3 M1^2 + (6/5) M1 M2 C0^2],  κ = (1+omega)^3 φ chi0
  (= (4π/3) n sigma12^3 chi0).  Hence
      s0_T = 1 - M p* + κ M1,        s1_T = -(1 + (6/5) κ M1 M2).
  For mechanically equivalent particles the total is (C^2 - 5/2)(1 + 12 φ chi/5), the
  classical Enskog heat-conduction source (C&C ch. 16, factor 1 + (3/5) b n chi, b n = 4 φ).
* coupling to the gas's own heat-conduction function (tracer limit: the gas is the pure
  Enskog gas).  First Sonine (one polynomial, C&C ch. 7 and ch. 16):
      Φ_gas = a_g S1(C^2) C·∇ln T,  a_g = (2T/m)^(1/2) (15/16) (1 + 12 φ chi/5) / (n chi Ω22_gas),
  which reproduces [λ]_1 = (75/64 sigma^2)(k T/π m)^(1/2) k for the dilute gas.
  The gas has no first-order response to ∇n (elastic) nor to ∇n0 (tracer limit).

Galerkin projection onto S^(q)(C0^2) C0 (q < N) with Φ0 = -(2T/m0)^(1/2)/(n chi0)
Σ_p β_p S^(p) C0 · X, and the Sonine norms N_q = <C0^2 S_q^2> = (3/2, 15/4), gives
    Σ_p a_pq β_p = N_q s_q + c_q,
    c_q = (15/32) (chi0/chi) (1 + 12 φ chi/5) ((1+M)/2)^(1/2) ((1+omega)/2)^2 h_q   (∇T only),
and since the mass flux is purely kinetic in Enskog theory, j0 = m0 ∫ V f0^(0) Φ0, all three
reduced coefficients of the paper (D0* = m0^2 ν D0/(ρT), D* = m0 ν D/(n0 T),
D^T* = ρ ν D^T/(n0 T), ν = n sigma^2 (2T/m)^(1/2)) come out as

    X* = 8/(√π (1+omega)^2) · (M/(1+M))^(1/2) · β_0 / chi0,

with the source s = (1, 0) for D0*, (φ∂φ(μ0/T) - M β, 0) for D*, (s0_T, s1_T) + c for D^T*.

Orders.  ``order=1``: tracer S^(0) only and no gas coupling (the paper's first Sonine
(n2), (n3) with the factor φ of erratum E2, (5)).  ``order=2``: tracer S^(0), S^(1) and the
gas's heat-conduction function with one polynomial — the "second approximation", which at
φ = 0 is C&C's/Mason's second approximation for a binary mixture in the limit x0 -> 0.

What follows from this structure (tested in tests/test_reference_chapman_cowling.py):
D0 and D need only a00, a01, a11, so D0*[2]/D0*[1] = D*[2]/D*[1] = 1/(1 - a01^2/(a00 a11)),
a function of M only (not of φ or omega), and D0* ∝ 1/chi0 at every order.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import mpmath as mp

#: Working precision (decimal digits) of every function below; the global mpmath context is
#: left untouched (each call runs under mp.workdps(max(current, DPS))).
DPS = 40


def _hp(func):
    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        with mp.workdps(max(mp.mp.dps, DPS)):
            return func(*args, **kwargs)
    return wrapper

#: Sonine norms <C^2 S^(q)(C^2)^2> over the Maxwellian e^{-C^2}/π^{3/2}, q = 0, 1.
SONINE_NORMS = (mp.mpf(3) / 2, mp.mpf(15) / 4)  # exact binary fractions


# --------------------------------------------------------------------------------------
# Omega integrals and Chapman–Cowling brackets
# --------------------------------------------------------------------------------------
@_hp
def omega_ratio(l: int, r: int) -> mp.mpf:
    """Rigid-sphere Omega^(l)(r) / Omega^(1)(1).

    C&C ch. 9-10:  phi^(l) = π sigma12^2 [1 - (1+(-1)^l)/(2(l+1))]
    and ∫_0^∞ e^{-g^2} g^{2r+3} dg = (r+1)!/2, so Omega^(l)(r) = ((r+1)!/2) phi^(l)/(π sigma12^2) Omega^(1)(1).
    """
    return mp.factorial(r + 1) / 2 * (1 - mp.mpf(1 + (-1) ** l) / (2 * (l + 1)))


@dataclass(frozen=True)
class Brackets:
    """Tracer-gas brackets in units of Omega^(1)(1)_{01} (C&C ch. 9), M1 = calM0, M2 = calM."""

    a00: mp.mpf
    a01: mp.mpf
    a11: mp.mpf
    h0: mp.mpf
    h1: mp.mpf


@_hp
def brackets(M1, M2=None, om=omega_ratio) -> Brackets:
    """C&C ch. 9 bracket expressions for a binary mixture (species 1 = tracer), general Omegas.

    ``M1`` = m0/(m0+m); ``M2`` defaults to 1 - M1 (pass both to take limits exactly).
    ``om(l, r)`` returns Omega^(l)(r)/Omega^(1)(1) (rigid spheres by default).
    """
    M1 = mp.mpf(M1)
    M2 = 1 - M1 if M2 is None else mp.mpf(M2)
    O11, O12, O13, O22 = om(1, 1), om(1, 2), om(1, 3), om(2, 2)
    a00 = 8 * M2 * O11
    a01 = -8 * M2**2 * (O12 - mp.mpf(5) / 2 * O11)
    a11 = 8 * M2 * (mp.mpf(5) / 4 * (6 * M1**2 + 5 * M2**2) * O11 - 5 * M2**2 * O12
                    + M2**2 * O13 + 2 * M1 * M2 * O22)
    h0 = 8 * M1 ** mp.mpf(1.5) * M2 ** mp.mpf(0.5) * (O12 - mp.mpf(5) / 2 * O11)
    h1 = -8 * (M1 * M2) ** mp.mpf(1.5) * (mp.mpf(55) / 4 * O11 - 5 * O12 + O13 - 2 * O22)
    return Brackets(a00, a01, a11, h0, h1)


@_hp
def dilute_D0_ratio(M1, M2=None) -> mp.mpf:
    """[D12]_2/[D12]_1 in the tracer limit: 1/(1 - a01^2/(a00 a11)) (C&C ch. 9, Mason 1954)."""
    b = brackets(M1, M2)
    return 1 / (1 - b.a01**2 / (b.a00 * b.a11))


# --------------------------------------------------------------------------------------
# Closures (7.2)-(7.4) of the paper, transcribed independently
# --------------------------------------------------------------------------------------
@_hp
def chi_cs(phi):
    """Carnahan–Starling contact value (7.2)."""
    phi = mp.mpf(phi)
    return (1 - phi / 2) / (1 - phi) ** 3


@_hp
def chi0_bmcsl(phi, omega):
    """Boublik/BMCSL intruder–gas contact value in the tracer limit (7.3)."""
    phi, w = mp.mpf(phi), mp.mpf(omega)
    return (1 / (1 - phi) + 3 * w / (1 + w) * phi / (1 - phi) ** 2
            + 2 * w**2 / (1 + w) ** 2 * phi**2 / (1 - phi) ** 3)


@_hp
def mu0_excess(phi, omega):
    """mu0/T - ln(n0 λ0^3) of (7.4)."""
    phi, w = mp.mpf(phi), mp.mpf(omega)
    L = mp.log(1 - phi)
    return (-L + 3 * w * phi / (1 - phi)
            + 3 * w**2 * (L + phi * (2 - phi) / (1 - phi) ** 2)
            - w**3 * (2 * L + phi * (1 - 6 * phi + 3 * phi**2) / (1 - phi) ** 3))


@_hp
def pressure_cs(phi):
    """p* = p/(nT) = 1 + 4 φ chi, the elastic Enskog pressure with (7.2)."""
    return 1 + 4 * mp.mpf(phi) * chi_cs(phi)


@_hp
def beta_cs(phi):
    """β = ∂φ(φ p*)."""
    return mp.diff(lambda x: x * pressure_cs(x), mp.mpf(phi))


@_hp
def dmu0(phi, omega):
    """φ ∂φ(μ0/T) at constant T, n0 (the ideal part ln n0 does not contribute)."""
    phi = mp.mpf(phi)
    if phi == 0:
        return mp.mpf(0)
    return phi * mp.diff(lambda x: mu0_excess(x, omega), phi)


@_hp
def contact_weight(phi, omega):
    """(4π/3) n sigma12^3 = (1 + ω)^3 φ: the weight of the intruder-gas contact in the
    collisional transfer and in the excess chemical potential (spheres)."""
    return (1 + mp.mpf(omega)) ** 3 * mp.mpf(phi)


@_hp
def enskog_conductivity(phi, sonine=mp.mpf("1.0252")):
    """Elastic Enskog conductivity of spheres, Chapman & Cowling 16.52, kappa/sqrt(T) in
    units k/sigma^2 sqrt(k/m): sonine (75/64) π^(-1/2) [1 + 6/5 y + 0.7575 y^2]/chi,
    y = 4 φ chi (Carnahan-Starling chi; sonine the dilute higher-Sonine factor)."""
    chi = chi_cs(phi)
    y = 4 * mp.mpf(phi) * chi
    return sonine * mp.mpf(75) / 64 / mp.sqrt(mp.pi) * (1 + mp.mpf(6) / 5 * y
                                                          + mp.mpf("0.7575") * y**2) / chi


# --------------------------------------------------------------------------------------
# The reduced coefficients
# --------------------------------------------------------------------------------------
@_hp
def sources(M, omega, phi):
    """Sonine components (s0, s1) of the driving terms of D0, D, D^T (see module docstring)."""
    M, w, phi = mp.mpf(M), mp.mpf(omega), mp.mpf(phi)
    M1, M2 = M / (1 + M), 1 / (1 + M)
    chi0 = chi0_bmcsl(phi, w)
    kappa = contact_weight(phi, w) * chi0  # (4π/3) n sigma12^3 chi0
    return {
        "D0_star": (mp.mpf(1), mp.mpf(0)),
        "D_star": (dmu0(phi, w) - M * beta_cs(phi), mp.mpf(0)),
        "DT_star": (1 - M * pressure_cs(phi) + kappa * M1, -(1 + mp.mpf(6) / 5 * kappa * M1 * M2)),
    }


@_hp
def gas_coupling(M, omega, phi) -> tuple[mp.mpf, mp.mpf]:
    """(c0, c1): the projected coupling to the gas's first-Sonine heat-conduction function."""
    M, w, phi = mp.mpf(M), mp.mpf(omega), mp.mpf(phi)
    b = brackets(M / (1 + M), 1 / (1 + M))
    chi, chi0 = chi_cs(phi), chi0_bmcsl(phi, w)
    pref = (mp.mpf(15) / 32 * chi0 / chi * (1 + mp.mpf(12) / 5 * phi * chi)
            * mp.sqrt((1 + M) / 2) * ((1 + w) / 2) ** 2)
    return pref * b.h0, pref * b.h1


@_hp
def reduced_coefficients(M, omega, phi, order: int = 2) -> dict[str, mp.mpf]:
    """{'D0_star', 'DT_star', 'D_star'} of the elastic (α = α0 = 1) hard-sphere tracer, d = 3.

    order 1: first approximation (tracer S^(0), no gas coupling) = paper (n2), (n3)+E2, (5).
    order 2: second approximation (tracer S^(0), S^(1); gas heat conduction, one polynomial).
    """
    if order not in (1, 2):
        raise ValueError("order must be 1 or 2")
    M, w, phi = mp.mpf(M), mp.mpf(omega), mp.mpf(phi)
    b = brackets(M / (1 + M), 1 / (1 + M))
    chi0 = chi0_bmcsl(phi, w)
    pref = 8 / (mp.sqrt(mp.pi) * (1 + w) ** 2) * mp.sqrt(M / (1 + M)) / chi0
    N0, N1 = SONINE_NORMS
    c0, c1 = gas_coupling(M, w, phi)
    out = {}
    for name, (s0, s1) in sources(M, w, phi).items():
        if order == 1:
            beta0 = N0 * s0 / b.a00
        else:
            r0, r1 = N0 * s0, N1 * s1
            if name == "DT_star":
                r0, r1 = r0 + c0, r1 + c1
            beta0 = (r0 * b.a11 - b.a01 * r1) / (b.a00 * b.a11 - b.a01**2)
        out[name] = pref * beta0
    return out


@_hp
def classical_D12_first(M, omega, phi=0):
    """Dimensional check: C&C (9.81,1) [D12]_1 = 3 kT/(16 n μ Ω^(1)(1)) /chi0, reduced to D0* = m0 ν D12/T.

    In units sigma = m = T = n = 1 (so ν = √2): D12 = 3/(16 μ Ω11) with
    Ω11 = (1/(2π μ))^(1/2) π sigma12^2, μ = M/(1+M).
    """
    M, w = mp.mpf(M), mp.mpf(omega)
    mu = M / (1 + M)
    s12 = (1 + w) / 2
    O11 = mp.sqrt(1 / (2 * mp.pi * mu)) * mp.pi * s12**2
    D12 = mp.mpf(3) / (16 * mu * O11) / chi0_bmcsl(phi, w)
    return M * mp.sqrt(2) * D12  # D0* = m0 ν D12 / T


# --------------------------------------------------------------------------------------
# Exact Lorentz gas (M -> 0), for the self-checks
# --------------------------------------------------------------------------------------
def _sonine_coeffs(p: int):
    """Coefficients of S^(p)_{3/2}(x) = Σ_k (-x)^k Γ(p+5/2)/(Γ(k+5/2)(p-k)! k!)."""
    return [(-1) ** k * mp.gamma(p + mp.mpf(5) / 2) / (mp.gamma(k + mp.mpf(5) / 2)
            * mp.factorial(p - k) * mp.factorial(k)) for k in range(p + 1)]


def _gauss_moment(j):
    """∫_0^∞ x^j e^{-x^2} dx = Γ((j+1)/2)/2."""
    return mp.gamma(mp.mpf(j + 1) / 2) / 2


def lorentz_beta0(N: int, source=(1,)) -> mp.mpf:
    """β_0 of the N-th Sonine approximation of the rigid-sphere Lorentz gas (M -> 0).

    Heavy, fixed scatterers: hard-sphere scattering is isotropic, so the Lorentz operator on
    h(C0) C0 is multiplication by the collision rate n π sigma12^2 v; in units of Omega^(1)(1)
    (μ -> m0) a_pq = 8 ∫_0^∞ x^5 S_p(x^2) S_q(x^2) e^{-x^2} dx (this reproduces the C&C
    brackets at M1 = 0).  ``source`` = coefficients (s_0, s_1, ...) of s(C0) = Σ_k s_k C0^(2k)
    in the equation for h: (1,) for D0, (-3/2, 1) = C0^2 - 3/2 for D^T (the M p* and transfer
    terms vanish as M -> 0).  Right-hand side <C0^2 S_q s> = (4/√π) ∫ x^4 S_q s e^{-x^2} dx.
    """
    with mp.workdps(max(mp.mp.dps, DPS + 2 * N)):  # the Sonine Gram matrix is ill-conditioned
        return +_lorentz_beta0(N, source)


def _lorentz_beta0(N, source):
    # A = C H C^T with C[p, i] the coefficients of S^(p) and H[i, j] = ∫ x^(5+2i+2j) e^{-x^2} dx
    C = mp.matrix(N, N)
    for p in range(N):
        for i, cp in enumerate(_sonine_coeffs(p)):
            C[p, i] = cp
    H = mp.matrix(N, N)
    for i in range(N):
        for j in range(N):
            H[i, j] = 8 * _gauss_moment(5 + 2 * i + 2 * j)
    A = C * H * C.T
    m = mp.matrix(N, 1)
    for i in range(N):
        m[i] = 4 / mp.sqrt(mp.pi) * sum(sk * _gauss_moment(4 + 2 * i + 2 * k) for k, sk in enumerate(source))
    rhs = C * m
    return mp.lu_solve(A, rhs)[0]


@_hp
def lorentz_beta0_exact(source=(1,)) -> mp.mpf:
    """Exact Lorentz β_0: h = s(x)/(2√π x), β_0 = <C0^2 h>/N_0 (rigid spheres)."""
    num = 4 / mp.sqrt(mp.pi) * sum(sk * _gauss_moment(3 + 2 * k) for k, sk in enumerate(source))
    return num / (2 * mp.sqrt(mp.pi)) / SONINE_NORMS[0]


@_hp
def lorentz_D0_ratio(N: int) -> mp.mpf:
    """D0 in the N-th Sonine approximation of the Lorentz gas over the first (-> 32/(9π))."""
    return lorentz_beta0(N) / lorentz_beta0(1)




# --------------------------------------------------------------------------------------
# Brackets by direct quadrature of their definition (independent of the C&C formulas)
# --------------------------------------------------------------------------------------
def _quadrature_grid(M1: float):
    """Nodes and weights for <h(v0, v, k)> = ∫∫ f0 f/(n0 n) ∫_{k·g>0} (k·g) h dk dv0 dv.

    Units T = 1, m0 + m = 1 (so m0 = M1, m = M2, μ = M1 M2), sigma12 = 1.  Centre-of-mass
    and relative velocities separate the two Maxwellians: G ~ N(0, 1) (Gauss–Hermite, exact
    for the polynomial dependence on G) and g ~ N(0, 1/μ); by rotational invariance of the
    scalar integrands used here ĝ = z and ∫dΩ_ĝ = 4π; |g| by Gauss–Legendre on
    [0, 14/√μ]; the hemisphere k·ĝ > 0 by Gauss–Legendre in cos θ and the trapezoid rule in
    the azimuth (both exact for a polynomial dependence on k).  Float64 accuracy ~1e-13.
    Returns (c0, c, c0', c', k, weight) broadcast on a (G, |g|, k) grid.  Used only by
    numerical_transfer_source, whose integrand carries k itself (not only through g'), so
    the exact rule of :func:`bracket_rule_sizes` does not apply to it.
    """
    import numpy as np
    from scipy.special import roots_hermitenorm, roots_legendre

    M1 = float(M1)
    M2 = 1.0 - M1
    mu = M1 * M2
    xh, wh = roots_hermitenorm(6)
    wh = wh / np.sqrt(2 * np.pi)
    Gx, Gy, Gz = np.meshgrid(xh, xh, xh, indexing="ij")
    WG = (wh[:, None, None] * wh[None, :, None] * wh[None, None, :]).ravel()
    G = np.stack([Gx.ravel(), Gy.ravel(), Gz.ravel()], axis=1)
    gmax = 14.0 / np.sqrt(mu)
    xl, wl = roots_legendre(60)
    gr = 0.5 * gmax * (xl + 1)
    Wg = 0.5 * gmax * wl * 4 * np.pi * gr**2 * (mu / (2 * np.pi)) ** 1.5 * np.exp(-mu * gr**2 / 2)
    xc, wc = roots_legendre(8)
    ct = 0.5 * (xc + 1)  # cos θ in (0, 1)
    Wc = 0.5 * wc
    npsi = 12
    psi = 2 * np.pi * np.arange(npsi) / npsi
    st = np.sqrt(1 - ct**2)
    K = np.stack([(st[:, None] * np.cos(psi)[None, :]).ravel(),
                  (st[:, None] * np.sin(psi)[None, :]).ravel(),
                  np.repeat(ct, npsi)], axis=1)
    Wk = np.repeat(Wc, npsi) * (2 * np.pi / npsi)
    Gb = G[:, None, None, :]
    gvec = np.zeros((1, gr.size, 1, 3))
    gvec[..., 2] = gr[None, :, None]
    Kb = K[None, None, :, :]
    kg = gr[None, :, None] * K[None, None, :, 2]  # k·g > 0 on the hemisphere
    c0 = Gb + M2 * gvec
    c = Gb - M1 * gvec
    c0p = c0 - 2 * M2 * kg[..., None] * Kb
    cp = c + 2 * M1 * kg[..., None] * Kb
    W = WG[:, None, None] * Wg[None, :, None] * Wk[None, None, :] * kg
    return c0, c, c0p, cp, Kb, W


def numerical_brackets(M1: float) -> Brackets:
    """The five brackets of :func:`brackets`, from their definition (C&C ch. 4) by the exact
    quadrature of :func:`numerical_bracket_matrices` at N = 2.

    Independent of the C&C Omega-integral expressions; in units of Omega^(1)(1) = π (2π μ)^(-1/2).
    """
    a, h = numerical_bracket_matrices(M1, 2)
    return Brackets(a[0, 0], a[0, 1], a[1, 1], h[0, 0], h[0, 1])


def numerical_transfer_source(M1: float) -> tuple[float, float]:
    """(s0, s1)/κ of the collisional transfer of the gas temperature, by quadrature.

    From the first-order Enskog operator (C&C ch. 16): expanding f(v, r ∓ sigma12 k) in the gain
    and loss terms, the ∇ln T part of the tracer source is
        sigma12^3 chi0 n f0(v0) ∫dv f(v)/n ∫_{k·g>0} (k·g) k (W'^2 + W^2 - 3) dk · ∇ln T,
    W^2 = m V^2/(2T) for the gas partner (W' after the collision).  Projected on S_q(C0^2) C0
    and divided by κ = (4π/3) n sigma12^3 chi0; :func:`sources` carries the closed form
    (M1, -(6/5) M1 M2).
    """
    import numpy as np

    M1 = float(M1)
    M2 = 1.0 - M1
    c0, c, c0p, cp, K, W = _quadrature_grid(M1)
    C0 = c0 * np.sqrt(M1 / 2)
    w = M2 / 2 * ((c * c).sum(-1) + (cp * cp).sum(-1)) - 3
    out = []
    for q in (0, 1):
        Sq = 1.0 if q == 0 else (2.5 - (C0 * C0).sum(-1))
        proj = (W * Sq * (K * C0).sum(-1) * w).sum()
        # divide by (2T/m0)^(1/2) N_q and convert sigma12^3 chi0 n = 3 κ/(4π)
        out.append(float(3 / (4 * np.pi) * proj / (np.sqrt(2 / M1) * float(SONINE_NORMS[q]))))
    return out[0], out[1]


# --------------------------------------------------------------------------------------
# Order N (elastic, dense, tracer limit) from brackets by quadrature
# --------------------------------------------------------------------------------------
def _sonine_values(p: int, x):
    """S^(p)_{3/2}(x) at float64 x (C&C ch. 7 normalisation, coefficients of _sonine_coeffs)."""
    return sum(float(c) * x**k for k, c in enumerate(_sonine_coeffs(p)))


def bracket_rule_sizes(N: int) -> tuple[int, int, int, int]:
    """(n_G, n_r, n_s, n_psi): a product rule that is *exact* for the Sonine brackets
    [S^p C_i, S^q C_j] with p, q < N (rigid spheres, d = 3).

    Degree argument (units T = 1, m0 + m = 1, sigma12 = 1; G centre-of-mass velocity,
    g = r ẑ and g' = g - 2 (k·g) k relative velocities, k = (sinθ cosψ, sinθ sinψ, t),
    t = cosθ > 0, s = t^2).  Every velocity is linear in (G, g, g'): c0 = G + M2 g,
    c0' = G + M2 g' (the gas with -M1), so the bracket integrand
    (F(c0) - F(c0'))·(F_q(c0) - F_q(c0')), F = S^p(M1 c0^2/2) c0, is a polynomial in
    (G, g, g') of total degree <= 2(p+q)+2, and in G alone of degree <= 2(p+q): the top
    G-degree term of F(G + M2 g) and F(G + M2 g') is the same and cancels in each difference.
    * G (Gaussian N(0, 1) per axis): per-axis degree <= 2(p+q) <= 4N-4; Gauss–Hermite with
      n nodes is exact to degree 2n-1, so n_G = 2N-1.
    * ψ: since the G rule is exact for every fixed k, the G sum equals the isotropic
      Gaussian average, a rotation-invariant polynomial of g, g', i.e. of g^2 = g'^2 = r^2
      and g·g' = r^2 (1 - 2 s) alone: it does not depend on ψ, so n_psi = 1.
    * s: that polynomial has degree <= p+q+1 <= 2N-1 in g·g', hence in s; the hemisphere
      with its flux factor t is ∫_0^1 t P(t^2) dt = (1/2) ∫_0^1 P(s) ds: Gauss–Legendre in
      s, exact to degree 2n-1, so n_s = N.
    * r: degree <= p+q+1 <= 2N-1 in u = r^2 as well; with the Maxwellian of g and the flux
      factor r, ∫ r^3 Q(r^2) e^{-μ r^2/2} dr = (2/μ^2) ∫ x Q(2x/μ) e^{-x} dx, x = μ r^2/2:
      generalised Gauss–Laguerre (α = 1), exact to degree 2n-1, so n_r = N.
    The only error is float64 round-off (measured ~1e-15 of the largest bracket); one node
    more on any axis changes nothing, one fewer on the G or r axis does
    (tests/test_dense_elastic.py).
    The s bound is sufficient, not tight (measured: N - 1 nodes are still exact).
    At N = 6 the rule has 11^3 · 6 · 6 = 47916 points.
    """
    return 2 * N - 1, N, N, 1


#: Quadrature points per block of the bracket sums (memory ~ 8 * 3 * (2N - 1) * 4 bytes a point).
BLOCK_POINTS = 1 << 15


@functools.lru_cache(maxsize=None)
def numerical_bracket_matrices(M1: float, N: int, sizes: tuple[int, int, int, int] | None = None):
    """(a, h) by quadrature of the bracket definitions (C&C ch. 4) for rigid spheres, in
    units of Omega^(1)(1):  a[p, q] = [S^p C0, S^q C0]'_01 (p, q < N), h[p, q] =
    [S^p C, S^q C0]''_01 (gas polynomial p = 1 ... N-1 at row p - 1, tracer q < N).
    With M1 = 1/2 the same sums give the one-component gas (see gas_bracket_matrix).

    The product rule of :func:`bracket_rule_sizes` (``sizes`` overrides it, for the
    exactness tests) is exact for every bracket here; the Gauss–Hermite G nodes are summed
    in blocks of about BLOCK_POINTS points (accumulating the Gram matrix of the 2N-1
    collision differences), so memory stays below ~50 MB for any sizes.
    """
    import numpy as np
    from scipy.special import roots_genlaguerre, roots_hermitenorm, roots_legendre

    M1 = float(M1)
    M2 = 1.0 - M1
    mu = M1 * M2
    nG, nr, ns, npsi = bracket_rule_sizes(N) if sizes is None else sizes
    # G ~ N(0, 1) per axis
    xh, wh = roots_hermitenorm(nG)
    wh = wh / np.sqrt(2 * np.pi)
    G = np.stack(np.meshgrid(xh, xh, xh, indexing="ij"), -1).reshape(-1, 3)
    WG = np.einsum("i,j,k->ijk", wh, wh, wh).ravel()
    # |g| = r: Maxwellian 4π r^2 (μ/2π)^{3/2} e^{-μ r^2/2} times the flux factor r
    xr, wr = roots_genlaguerre(nr, 1.0)
    r = np.sqrt(2 * xr / mu)
    Wr = 4 * np.pi * (mu / (2 * np.pi)) ** 1.5 * 2 / mu**2 * wr
    # hemisphere k·ĝ = t > 0 with the flux factor t (ĝ = ẑ by rotational invariance):
    # ∫ dψ ∫_0^1 t dt = ∫ dψ (1/2) ∫_0^1 ds, s = t^2 by Gauss–Legendre, ψ by the trapezoid rule
    xs, ws = roots_legendre(ns)
    t = np.sqrt(0.5 * (xs + 1))
    psi = 2 * np.pi * np.arange(npsi) / npsi
    st = np.sqrt(1 - t**2)
    K = np.stack([np.outer(st, np.cos(psi)).ravel(), np.outer(st, np.sin(psi)).ravel(),
                  np.repeat(t, npsi)], axis=1)
    Wk = np.repeat(0.25 * ws, npsi) * (2 * np.pi / npsi)
    tk = np.repeat(t, npsi)
    # the (r, k) part of the grid, shared by every block of G nodes
    gz = np.repeat(r, K.shape[0])                                   # (nr*nk,)
    rtk = (np.outer(r, tk).ravel())[:, None] * np.tile(K, (nr, 1))  # r (k·ĝ) k, (nr*nk, 3)
    Wrk = np.outer(Wr, Wk).ravel()
    ez = np.array([0.0, 0.0, 1.0])
    s0, s = np.sqrt(M1 / 2), np.sqrt(M2 / 2)

    def sdiff(X, Xp, p):
        return (_sonine_values(p, (X * X).sum(-1))[..., None] * X
                - _sonine_values(p, (Xp * Xp).sum(-1))[..., None] * Xp)

    gram = np.zeros((2 * N - 1, 2 * N - 1))
    step = max(1, BLOCK_POINTS // gz.size)
    for i in range(0, G.shape[0], step):
        Gb = G[i:i + step, None, :]
        c0 = Gb + M2 * gz[None, :, None] * ez
        c = Gb - M1 * gz[None, :, None] * ez
        C0, C0p = s0 * c0, s0 * (c0 - 2 * M2 * rtk)
        C, Cp = s * c, s * (c + 2 * M1 * rtk)
        D = np.stack([sdiff(C0, C0p, p) for p in range(N)]
                     + [sdiff(C, Cp, p) for p in range(1, N)], -1)   # (b, nr*nk, 3, 2N-1)
        W = (WG[i:i + step, None] * Wrk[None, :])[..., None, None]
        D = D.reshape(-1, 2 * N - 1)
        gram += D.T @ (D * np.broadcast_to(W, (Gb.shape[0], gz.size, 3, 1)).reshape(-1, 1))
    O11 = np.pi / np.sqrt(2 * np.pi * mu)
    gram *= 0.5 / O11
    return gram[:N, :N].copy(), gram[N:, :N].copy()


def gas_bracket_matrix(N: int):
    """[S^p C, S^q C]' + [S^p C1, S^q C2]'' of the one-component rigid-sphere gas (the
    bracket of its linearised Boltzmann operator, C&C ch. 9: 4 Omega^(2)(2) at p = q = 1),
    p, q = 1 ... N-1, in units of the gas's Omega^(1)(1); by quadrature at M1 = 1/2."""
    a, h = numerical_bracket_matrices(0.5, N)
    return a[1:, 1:] + h[:, 1:]


def sonine_norm(q: int) -> mp.mpf:
    """N_q = <C^2 S^(q)(C^2)^2> = (3/2) Γ(q+5/2)/(Γ(5/2) q!) (Maxwellian e^{-C^2}/π^{3/2})."""
    return mp.mpf(3) / 2 * mp.gamma(q + mp.mpf(5) / 2) / (mp.gamma(mp.mpf(5) / 2) * mp.factorial(q))


def reduced_coefficients_order(M, omega, phi, N: int) -> dict[str, float]:
    """D0*, D^T*, D* of the elastic (α = α0 = 1) dense rigid-sphere tracer in the N-th
    Sonine approximation (any N; brackets exact by :func:`bracket_rule_sizes`), float64,
    from brackets by quadrature.

    The structure is that of :func:`reduced_coefficients` at order 2, continued: tracer
    S^0 ... S^(N-1); the gas's heat-conduction function with S^1 ... S^(N-1), solved from
    the gas's own brackets (gas_bracket_matrix) with its Enskog source in S^1 only,
    N_1 (1 + 12 φ chi/5) (C&C ch. 16); every source of the tracer in S^0, S^1 only
    (:func:`sources`), the collisional transfer being a scalar factor on the dilute
    polynomial form (López de Haro, Cohen & Kincaid, J. Chem. Phys. 78, 2746 (1983); the
    thermal-diffusion case: Kincaid, Cohen & López de Haro, J. Chem. Phys. 86, 963 (1987));
    the Enskog collision brackets are chi0 (tracer-gas) and chi (gas-gas) times the dilute
    ones. At N = 2 this is :func:`reduced_coefficients` (tested), at N >= 3 a new check.
    """
    import numpy as np

    M, w, phi = float(M), float(omega), float(phi)
    a, h = numerical_bracket_matrices(M / (1 + M), N)
    chi, chi0 = float(chi_cs(phi)), float(chi0_bmcsl(phi, w))
    norms = np.array([float(sonine_norm(q)) for q in range(N)])
    pref = 8 / (np.sqrt(np.pi) * (1 + w) ** 2) * np.sqrt(M / (1 + M)) / chi0
    coupling = np.zeros(N)
    if N > 1:
        gsrc = np.zeros(N - 1)
        gsrc[0] = norms[1] * (1 + 12 / 5 * phi * chi)
        ghat = np.linalg.solve(gas_bracket_matrix(N), gsrc)
        coupling = chi0 / chi * np.sqrt((1 + M) / 2) * ((1 + w) / 2) ** 2 * (h.T @ ghat)
    out = {}
    for name, s in sources(M, w, phi).items():
        r = np.zeros(N)
        r[:min(N, 2)] = norms[:min(N, 2)] * np.array([float(x) for x in s])[:min(N, 2)]
        if name == "DT_star":
            r = r + coupling
        out[name] = float(pref * np.linalg.solve(a.T, r)[0])
    return out
