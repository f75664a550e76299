"""The intruder's excess chemical potential from mixture contact values (the virial route).

The Enskog theory needs mu0, the chemical potential of the intruder at infinite dilution,
through phi d(mu0/T)/d phi in D* ((5), (a6), (a7)). The paper prints it for spheres only
(7.4). This module derives it for any closure whose *binary-mixture* contact values g_ij
are known, by one route:

1. virial (Enskog, alpha = 1) pressure of a binary mixture of hard d-spheres,
       p/T = sum_i n_i + 2^(d-1) v_d sum_ij n_i n_j sigma_ij^d g_ij,
   sigma_ij = (sigma_i + sigma_j)/2, v_d = pi^(d/2)/(2^d Gamma(d/2+1)) the volume of a
   particle of unit diameter (at one species this is p* = 1 + 2^(d-1) phi chi, (n1));
2. excess free energy per particle at fixed composition (x0 = N0/N), by integrating the
   compressibility factor Z = p/(rho T) over the total density rho,
       f(rho, x0) = F_ex/(N T) = int_0^rho (Z(rho', x0) - 1) d rho'/rho';
3. mu0_ex/T = d(N f)/d N0 at fixed V, N1 = f + rho df/d rho + (1 - x0) df/d x0,
   at x0 -> 0; the full mu0/T is ln(n0 lambda0^d) + mu0_ex/T.

Only the first order in x0 is needed, so Z is expanded to first order before the
integral, which is then the integral of a rational function of phi (poles at phi = 1 only).
Note that step 3 needs the composition derivative d g_11/d x0 of the gas-gas contact value,
which the tracer-limit values chi, chi0 alone do not fix: the mixture contact values do.

Mixture contact values, in the moments xi_k = v_d sum_i n_i sigma_i^k (xi_d = phi):
    spheres  Boublik-Grundke-Henderson-Lee-Levesque (BGHLL), whose tracer limits are
             Carnahan-Starling (7.2) and (7.3):
             g_ij = 1/(1-xi3) + 3 xi2 s_ij/(1-xi3)^2 + 2 xi2^2 s_ij^2/(1-xi3)^3,
    disks    Jenkins & Mancini (J. Appl. Mech. 54, 27 (1987)), whose tracer limits are
             Henderson's chi and the chi0 the package uses:
             g_ij = 1/(1-xi2) + (9/8) xi1 s_ij/(1-xi2)^2
             (= 1/(1-phi) + (9/16) phi/(1-phi)^2 sigma_i sigma_j M1/(sigma_ij M2),
             M_l = sum_s x_s sigma_s^l, the form usual in Enskog theories of disk mixtures),
with s_ij = sigma_i sigma_j/(sigma_i + sigma_j). For spheres the route reproduces the
printed (7.4) exactly (tests/test_chemical_potential.py), which checks the method where the
answer is known; for disks it gives the closure entry ``HARD_DISKS.mu0_excess``.
"""
from __future__ import annotations

from collections.abc import Callable, Sequence

import sympy as sp

from .symbols import omega, phi

#: Contact values of a binary mixture: (d, densities, diameters) -> 2x2 matrix g_ij.
ContactValues = Callable[[int, Sequence[sp.Expr], Sequence[sp.Expr]], list[list[sp.Expr]]]


def particle_volume(d: int) -> sp.Expr:
    """v_d: volume of a d-sphere of unit diameter, so that phi = v_d sum_i n_i sigma_i^d."""
    d_ = sp.Integer(d)
    return sp.pi ** (d_ / 2) / (2**d_ * sp.gamma(d_ / 2 + 1))


def moment(k: int, d: int, n: Sequence[sp.Expr], sigma: Sequence[sp.Expr]) -> sp.Expr:
    """xi_k = v_d sum_i n_i sigma_i^k."""
    return particle_volume(d) * sum(ni * si**k for ni, si in zip(n, sigma))


def _s(sigma, i, j):
    return sigma[i] * sigma[j] / (sigma[i] + sigma[j])


def bghll(d: int, n, sigma) -> list[list[sp.Expr]]:
    """Boublik-Grundke-Henderson-Lee-Levesque contact values of hard spheres (d = 3)."""
    if d != 3:
        raise ValueError("BGHLL contact values are for d = 3")
    x2, x3 = moment(2, d, n, sigma), moment(3, d, n, sigma)
    return [[1 / (1 - x3) + 3 * x2 * _s(sigma, i, j) / (1 - x3) ** 2
             + 2 * x2**2 * _s(sigma, i, j) ** 2 / (1 - x3) ** 3 for j in range(2)]
            for i in range(2)]


def jenkins_mancini(d: int, n, sigma) -> list[list[sp.Expr]]:
    """Jenkins-Mancini contact values of hard disks (d = 2)."""
    if d != 2:
        raise ValueError("Jenkins-Mancini contact values are for d = 2")
    x1, x2 = moment(1, d, n, sigma), moment(2, d, n, sigma)
    return [[1 / (1 - x2) + sp.Rational(9, 8) * x1 * _s(sigma, i, j) / (1 - x2) ** 2
             for j in range(2)] for i in range(2)]


def virial_pressure(d: int, n, sigma, contact: ContactValues) -> sp.Expr:
    """p/T = sum_i n_i + 2^(d-1) v_d sum_ij n_i n_j sigma_ij^d g_ij (elastic Enskog)."""
    g = contact(d, n, sigma)
    coll = sum(n[i] * n[j] * ((sigma[i] + sigma[j]) / 2) ** d * g[i][j]
               for i in range(2) for j in range(2))
    return sum(n) + 2 ** (d - 1) * particle_volume(d) * coll


def _integral_over_phi(integrand: sp.Expr, var: sp.Symbol) -> sp.Expr:
    """int_0^phi integrand(var) dvar for a rational integrand with poles only at var = 1."""
    s = sp.Symbol("s", positive=True)  # s = 1 - var in (0, 1]
    parts = sp.Add.make_args(sp.apart(sp.cancel(integrand.subs(var, 1 - s)), s))
    lower = 1 - phi  # var = phi  <->  s = 1 - phi; var = 0 <-> s = 1
    return sp.Add(*(sp.integrate(t, (s, lower, 1)) for t in parts))


def tracer_mu0_excess(d: int, contact: ContactValues) -> sp.Expr:
    """mu0_ex/T of a tracer (diameter omega sigma) in the one-component fluid, as f(phi, omega).

    Units sigma = 1. The tracer limit is taken at first order in x0 (steps 1-3 above).
    """
    rho, x0, t = sp.symbols("rho x0 t", positive=True)
    n = [(1 - x0) * rho, x0 * rho]  # gas, intruder
    sigma = [sp.Integer(1), omega]
    z_ex = virial_pressure(d, n, sigma, contact) / rho - 1
    z0 = z_ex.subs(x0, 0)
    z1 = sp.diff(z_ex, x0).subs(x0, 0)
    # at x0 = 0, phi = v_d rho; f = int_0^phi Z_ex(phi') dphi'/phi'
    to_phi = {rho: t / particle_volume(d)}
    f0 = _integral_over_phi(sp.cancel(z0.subs(to_phi) / t), t)
    f1 = _integral_over_phi(sp.cancel(z1.subs(to_phi) / t), t)
    # mu0_ex = f + rho df/drho + df/dx0 at x0 = 0, and rho df0/drho = Z0_ex
    return sp.simplify(f0 + z0.subs(rho, phi / particle_volume(d)) + f1)


def tracer_pressure_derivative(d: int, contact: ContactValues) -> sp.Expr:
    """d(p/T)/d n0 at fixed gas density n, at n0 = 0, as f(phi, omega) (units sigma = 1).

    The tracer-limit Gibbs-Duhem (Maxwell) relation says
    phi d(mu0_ex/T)/d phi = d(p/T)/d n0 - 1; it is a check of ``tracer_mu0_excess`` that
    uses the pressure only, in the (n, n0) variables instead of (rho, x0).
    """
    n_gas, n0 = sp.symbols("n n0", positive=True)
    p = virial_pressure(d, [n_gas, n0], [sp.Integer(1), omega], contact)
    return sp.simplify(sp.diff(p, n0).subs(n0, 0).subs(n_gas, phi / particle_volume(d)))
