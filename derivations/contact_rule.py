"""Where the intruder-gas contact value is read: the standard and the revised Enskog equation.

For one component, reading χ at the midpoint of the two centres is consistent with the
equation of state at Navier-Stokes order. For the intruder-gas pair of unequal sizes it is
not, and the choice defines the kinetic equation:

* **revised** Enskog theory (the paper's: van Beijeren and Ernst; López de Haro, Cohen and
  Kincaid for mixtures; Garzó, Dufty and Hrenya for granular mixtures): the contact value
  is the local-equilibrium functional of the density fields; its ∇n part makes the
  equilibrium force on a tracer the gradient of its chemical potential, so D* carries
  φ∂φ(μ0/T) (5), (a6), (a7) (closure (7.4));
* **standard** Enskog theory: the uniform-fluid χ0 of the local density, read at the point
  a fraction c of σ12 from the intruder's centre, c = 1/2 (the midpoint of the centres).

Derivation (labels K1-K8; every step is a SymPy function below or a test in
tests/test_kinetic_equation.py).

(K1) Enskog-Lorentz operator with χ0 read at the fraction c (σ̂ from the intruder towards
     the partner, g = v1 - v2, v1'' and v2'' the restituting velocities):
         J0[f0, f](r, v1) = σ12^(d-1) ∫dv2 ∫dσ̂ Θ(σ̂·g)(σ̂·g)
             [α0^-2 χ0(r - cσ12σ̂) f0(r, v1'') f(r - σ12σ̂, v2'')
              - χ0(r + cσ12σ̂) f0(r, v1) f(r + σ12σ̂, v2)].
     The intruder's own distribution is at r: only the partner's factor is displaced.
(K2) First order in the gradients: the partner's density-like factor
         χ0(r ± cσ12σ̂) f(r ± σ12σ̂) = χ0 f ± σ12 σ̂·[χ0 ∇f + c f ∇χ0] + O(∇²),
     so the first-order operator is that of ``collision_integrals.transfer_element``
     (partner at r + σ12σ̂, f -> f + σ12σ̂·∇f) with χ0∇f replaced by H = χ0∇f + c f∇χ0.
(K3) At the local equilibrium f = fM(n, T, u): ∇f = fM[∇ln n + (x - d/2)∇ln T + ...] and
     ∇χ0 = ∂nχ0 ∇n + ∂n0χ0 ∇n0. Hard spheres: χ0 does not depend on T, so the ∇ln T part
     of H (the source of D^T) is unchanged; the tracer limit removes n0∂n0χ0, so there
     is no ∇n0 part (the source of D0 has no transfer at all). Only ∇ln n changes:
         H_n = fM ∇ln n [χ0 + c n∂nχ0] = fM ∇ln n [χ0 + c φ∂φχ0]       (φ ∝ n at fixed σ)
     (``density_factor`` derives the bracket from the product rule).
(K4) The bracket is velocity independent: it multiplies the one velocity kernel
     T_j0 = transfer_element(j, 0) in every Sonine row j, at every order N. In engine units
     (n = σ = 1, φ_u = φ at n = 1) the ∇ln n transfer of row j is
         (φ/φ_u) [χ0 + cφ∂φχ0]/χ0 · T_j0.
(K5) The package's (revised) rows carry instead, in the same place and nowhere else
     (``higher_sonine.density_transfer_factor``; first and second Sonine: the collisional
     parts of Y1* (a6) and Y2* (a7), tests/test_second_sonine_limits.py):
         φ∂φ(μ0/T) / (χ0 ((1+ω)/2)^d π^(d/2)/Γ(d/2+1)) · T_j0.
(K6) Equating (K4) and (K5) for the slot: the c-equation is the revised one with
         φ∂φ(μ0/T)  ->  X(c) = 2^d φ ((1+ω)/2)^d [χ0 + c φ ∂φχ0]
     (d = 3: (4π/3) n σ12³ [χ0 + c n∂nχ0]), exactly, in the inelastic D* of every Sonine
     order (the slot enters the 𝓒0 source linearly, and A, K, the gas distortions and the
     kinetic source do not depend on the contact rule); D0* and D^T* are unchanged.
(K7) Standard Enskog: c = STANDARD_CONTACT = 1/2. At ω = 1 X(1/2) = φ∂φ(μ0/T) for the
     closures of both dimensions (the one-component identity n∂n(μ/T) = β - 1 with
     μ0 = μ), and for φ -> 0 both are 2^d φ ((1+ω)/2)^d + O(φ²).
(K8) The consistent contact point c*, X(c*) = φ∂φ(μ0/T):
         c* = [φ∂φ(μ0/T)/(2^d φ ((1+ω)/2)^d) - χ0] / (φ∂φχ0),
     with the closures a rational function of (ω, φ) (``consistent_contact_closed``):
     1/2 at ω = 1, 0.6958 at ω = 2, φ = 0.1 (spheres).
"""
from __future__ import annotations

import sympy as sp

from . import collision_integrals as ci
from . import higher_sonine as hs
from .closures import CLOSURES
from .symbols import chi0, contact, d, dchi0, dmu0, phi

#: The standard Enskog theory's contact fraction: the midpoint of the two centres.
STANDARD_CONTACT = sp.Rational(1, 2)
#: The kinetic equations the package offers, the paper's first (its default).
KINETIC_EQUATIONS = ("revised", "standard")


def density_factor(c: sp.Expr = contact) -> sp.Expr:
    """(K2)-(K3): the coefficient of ∂z n in ∂ε[χ0(φ(z + cε)) n(z + ε)] at ε = 0, with
    φ = v n (any v): χ0 + c φ∂φχ0, in the state symbols."""
    z, eps, v = sp.symbols("z epsilon v", positive=True)
    n, g = sp.Function("n"), sp.Function("g")  # the density profile; chi0 as a function of phi
    expr = sp.diff(g(v * n(z + c * eps)) * n(z + eps), eps).subs(eps, 0).doit()
    coeff = sp.expand(expr / sp.Derivative(n(z), z))
    coeff = coeff.replace(lambda e: isinstance(e, sp.Subs), lambda e: dchi0)  # g'(phi)
    return sp.expand(coeff.subs(g(v * n(z)), chi0).subs(n(z), phi / v))


def transfer_rows_factor(d_: sp.Expr = d, c: sp.Expr = contact) -> sp.Expr:
    """(K4): the factor of T_j0 in row j of 𝓒0's source when χ0 is read at c."""
    return phi / hs.phi_units(d_) * density_factor(c) / chi0


def transfer_coefficient(c: sp.Expr = contact, d_: sp.Expr = d) -> sp.Expr:
    """(K6): X(c), the value of the slot ``dmu0`` that makes the revised rows (K5) the
    c-rows (K4); solved for, not assumed: 2^d φ ((1+ω)/2)^d [χ0 + cφ∂φχ0]."""
    s = sp.Symbol("slot")
    sol = sp.solve(sp.Eq(hs.density_transfer_factor(d_, s), transfer_rows_factor(d_, c)), s)
    if len(sol) != 1:
        raise RuntimeError(f"the slot is not fixed uniquely: {sol}")
    return sp.factor(sp.gammasimp(sol[0]))


def standard_transfer(d_: sp.Expr = d) -> sp.Expr:
    """X(1/2): what the standard Enskog equation puts in the slot of φ∂φ(μ0/T)."""
    return transfer_coefficient(STANDARD_CONTACT, d_)


def slot(enskog: str, d_: sp.Expr = d) -> sp.Expr:
    """The ∇ln n transfer coefficient each kinetic equation feeds the transport with, in
    the state symbols: the symbol dmu0 (its closure value (7.4)) or X(1/2)."""
    if enskog == "revised":
        return dmu0
    if enskog == "standard":
        return standard_transfer(d_)
    raise ValueError(f"enskog = {enskog!r}; allowed: {', '.join(KINETIC_EQUATIONS)}")


def consistent_contact(d_: sp.Expr = d) -> sp.Expr:
    """(K8): c* with X(c*) = φ∂φ(μ0/T), in the symbols phi, omega, chi0, dchi0, dmu0."""
    sol = sp.solve(sp.Eq(transfer_coefficient(contact, d_), dmu0), contact)
    if len(sol) != 1:
        raise RuntimeError(f"c* is not unique: {sol}")
    return sp.factor(sol[0])


def with_closure(expr: sp.Expr, d_: int) -> sp.Expr:
    """``expr`` with chi0, dchi0, dmu0 replaced by the closures of dimension d_."""
    cl = CLOSURES[int(d_)]
    return expr.subs({dmu0: cl.dmu0, dchi0: cl.dchi0, chi0: cl.chi0})


def consistent_contact_closed(d_: int) -> sp.Expr:
    """c*(ω, φ) of the closures of dimension d_: a rational function."""
    return sp.factor(sp.cancel(with_closure(consistent_contact(sp.Integer(d_)), d_)))


def density_source_rows(N: int, d_: sp.Expr, c: sp.Expr = contact) -> sp.Matrix:
    """𝓒0's source rows j < N of the c-equation, built directly from (K4): the kinetic part
    (the revised rows without their transfer, dmu0 = 0) plus the transfer of H_n."""
    d_ = hs._dim(d_)
    kinetic = hs.intruder_sources(N, d_)["C0"].subs(dmu0, 0)
    f = transfer_rows_factor(d_, c)
    return sp.Matrix([kinetic[j] + f * ci.transfer_element(j, 0, d_) for j in range(N)])


def coefficients_at(N: int, d_: sp.Expr, at: dict, c: sp.Expr = STANDARD_CONTACT) -> dict[str, sp.Expr]:
    """D0*, D^T*, D* of order N for the c-equation at the state values ``at`` (symbols of
    STATE except dmu0 -> numbers), solved with the rows of :func:`density_source_rows`:
    an independent route to what the package emits for ``enskog="standard"`` (c = 1/2)."""
    d_ = hs._dim(d_)
    at = {k: v for k, v in at.items() if k != dmu0}
    out = hs.coefficients_at(N, d_, {**at, dmu0: 0})  # D0*, D^T*: no dmu0 in them
    eng = dict(at)
    Mv = at[sp.Symbol("M", positive=True)]
    eng.update({ci.theta: Mv / at[hs.gamma], ci.mu: 1 / (1 + Mv), contact: c})
    A = hs.intruder_matrix(N, d_).subs(eng)
    src = density_source_rows(N, d_, c).subs(eng)
    if N > 1:
        g = hs.gas_distortions(N, d_, at)
        src = src - hs.coupling_matrix(N, d_).subs(eng) * g["B"]
    out["D_star"] = -at[hs.gamma] * A.LUsolve(src)[0]
    return out
