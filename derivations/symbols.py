"""The SymPy symbols every derivation shares.

One place defines the parameters of the paper (Garzó & Vega Reyes, "Segregation of an
intruder in a heated granular dense gas") so that expressions from different modules
combine, and so that the code generator knows the argument names of every kernel.

Physical parameters
    d        spatial dimension (kept symbolic where the paper is general)
    M        mass ratio m0/m
    omega    size ratio sigma0/sigma
    phi      solid volume fraction
    alpha    gas-gas coefficient of normal restitution
    alpha0   intruder-gas coefficient of normal restitution
    gstar    reduced gravity g* = rho g / (n dT/dz)  (<= 0)

State quantities that the transport kernels take as *inputs* (so that closures and the
temperature-ratio solver stay separate, swappable modules):
    gamma    temperature ratio T0/T, root of (n4.1)
    dgamma   d gamma / d phi, from (n7)
    chi, dchi      gas-gas contact value chi(phi) and d chi/d phi            (7.2)
    chi0, dchi0    intruder-gas contact value chi0(phi, omega) and d/d phi   (7.3)
    dmu0     phi * d(mu0/T)/d phi at constant T, n0                          (7.4)
             (the slot of the grad-n collisional transfer: the revised Enskog theory's
             value; the standard theory puts X(1/2) there, derivations/contact_rule.py)
    contact  c, the fraction of sigma12 from the intruder's centre where the standard
             Enskog equation reads chi0 (1/2: the midpoint)
"""
from __future__ import annotations

import sympy as sp

d = sp.Symbol("d", positive=True)
M = sp.Symbol("M", positive=True)
omega = sp.Symbol("omega", positive=True)
phi = sp.Symbol("phi", nonnegative=True)
alpha = sp.Symbol("alpha", positive=True)
alpha0 = sp.Symbol("alpha0", positive=True)
gstar = sp.Symbol("gstar", real=True)

gamma = sp.Symbol("gamma", positive=True)
dgamma = sp.Symbol("dgamma", real=True)
chi = sp.Symbol("chi", positive=True)
dchi = sp.Symbol("dchi", real=True)
chi0 = sp.Symbol("chi0", positive=True)
dchi0 = sp.Symbol("dchi0", real=True)
dmu0 = sp.Symbol("dmu0", real=True)
contact = sp.Symbol("c", nonnegative=True)

#: The physical parameters in the one order every argument list uses: the generated
#: ``evaluate`` driver, its calls of the kernels, and the package side
#: (``granseg.parameters.PARAMETERS`` is the run-time twin of these names; a test checks).
PARAMETERS = (M, omega, phi, alpha, alpha0, gstar)
#: Arguments of every generated transport kernel, in order: the point, then the state.
STATE = PARAMETERS[:5] + (gamma, dgamma, chi, dchi, chi0, dchi0, dmu0)


def mass_fractions(mass_ratio: sp.Expr = M) -> tuple[sp.Expr, sp.Expr]:
    """(calM, calM0) = (m/(m+m0), m0/(m+m0)), the paper's script-M of appendix A."""
    return 1 / (1 + mass_ratio), mass_ratio / (1 + mass_ratio)


def theta(gamma_: sp.Expr = gamma, mass_ratio: sp.Expr = M) -> sp.Expr:
    """theta = m0 T/(m T0) = M/gamma: gas mean-square velocity relative to the intruder's."""
    return mass_ratio / gamma_


def sphere_prefactor(d_: sp.Expr = d) -> sp.Expr:
    """pi^((d-1)/2) / Gamma(d/2): the solid-angle factor recurring in (n4)-(n6), (a10)-(a12)."""
    d_ = sp.sympify(d_)  # a Python int would turn (d-1)/2 and d/2 into floats
    return sp.pi ** ((d_ - 1) / 2) / sp.gamma(d_ / 2)
