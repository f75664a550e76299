"""The theory chain, one entry point for every caller in the package.

    closures chi, chi0, mu0 (7.2)-(7.4) -> gamma (n4.1) -> d gamma/d phi (n7)
    -> p*, beta, zeta*, zeta0*, nu_D* (n1), (2.2), (n5), (n6), (n4)
    -> D0*, D^T*, D* in Sonine order N -> Lambda (4)

for one of two kinetic equations, ``enskog="revised"`` (the paper's, default) or
``"standard"`` (chi0 at the midpoint of the centres), which differ only in the grad-n
transfer coefficient that feeds D* (derivations/contact_rule.py)

runs in one compiled loop, ``evaluate`` of the generated module for the dimension
(generated/kernels_d<d>.py, installed as ``granseg._generated``; docs/THEORY.md says why
the loop is emitted there). This module is the only one that touches those modules:

    evaluate(d, M, ...)   validated run: every field, Lambda included, in one pass
    run(p, order, ...)    the same on already validated Parameters (no finite check)
    PointLambda           Lambda at one (omega, M) with the rest fixed (root finding)
    reference(p)          the mu0-free part (chi, chi0, p*, zeta*, zeta0*, gamma) at a point
    orders(d)             the Sonine orders the kernels provide

A new Sonine order plugs in at tools/regenerate.py (SONINE_ORDERS); the dispatch on
``order`` is emitted into ``evaluate``, and ``orders(d)`` reports it here.
"""
from __future__ import annotations

import importlib
from functools import lru_cache
from types import ModuleType

import numpy as np

from .parameters import DEFAULT_ENSKOG, PARAMETERS, Parameters, check_enskog, check_order, prepare


@lru_cache(maxsize=None)
def kernels(d: int) -> ModuleType:
    """The generated kernel module for dimension d (single kernels: tests, and the Enskog
    slab DSMC, which calls the generated closures inside its own kernel)."""
    return importlib.import_module(f"granseg._generated.kernels_d{d}")


def orders(d: int) -> tuple[int, ...]:
    """The Sonine orders of (D0*, D^T*, D*) emitted for dimension d."""
    return kernels(d).ORDERS


def fields(d: int) -> tuple[str, ...]:
    """Names of the columns ``evaluate`` fills, in order (gamma ... Lambda, iterations)."""
    return kernels(d).FIELDS


def validate(d, M, omega, phi, alpha, alpha0=None, gstar=0.0, order=1) -> tuple[Parameters, int]:
    """Validated, broadcast parameters and Sonine order; ValueError naming what is wrong.

    Besides the ranges (granseg.parameters.prepare) this refuses phi > 0 where the
    dimension's closure has no chemical potential mu0: D* needs d(mu0/T)/d phi (5).
    """
    p = prepare(d, M, omega, phi, alpha, alpha0, gstar)
    order = check_order(order, orders(p.d))
    if not kernels(p.d).HAS_MU0 and np.any(p.phi > 0):
        raise ValueError(f"phi > 0 is not available for d = {p.d}: no chemical-potential closure "
                         f"(7.4) for this dimension; allowed phi = 0")
    return p, order


def standard_flag(enskog: str) -> bool:
    """The generated drivers' switch: True for the standard Enskog equation (validated)."""
    return check_enskog(enskog) == "standard"


def _table(p: Parameters, order: int, dgamma: bool, equipartition: bool,
           enskog: str = DEFAULT_ENSKOG) -> np.ndarray:
    """The compiled chain's output array out[point, field] (columns FIELDS)."""
    mod = kernels(p.d)
    flat = p.flat()
    out = np.empty((flat[0].size, len(mod.FIELDS)))
    mod.evaluate(*flat, order, bool(dgamma), bool(equipartition), out, standard_flag(enskog))
    return out


def _columns(out: np.ndarray, p: Parameters) -> dict[str, np.ndarray]:
    return {name: out[:, i].reshape(p.shape) for i, name in enumerate(fields(p.d))}


def run(p: Parameters, order: int, *, dgamma: bool = True, equipartition: bool = False,
        enskog: str = DEFAULT_ENSKOG) -> dict[str, np.ndarray]:
    """The compiled chain on validated parameters: {field: array of p.shape}.

    dgamma=False drops d gamma/d phi from D* (the criterion of the paper's Ref. [G08]);
    equipartition=True imposes T0 = T; enskog: "revised" (the paper's) or "standard".
    """
    return _columns(_table(p, order, dgamma, equipartition, enskog), p)


def require_finite(values: dict[str, np.ndarray], names, p: Parameters) -> None:
    """FloatingPointError naming the first field and point where a value is not finite."""
    for name in names:
        bad = ~np.isfinite(values[name])
        if np.any(bad):
            i = int(np.flatnonzero(np.ravel(bad))[0])
            point = {k: float(np.ravel(getattr(p, k))[i]) for k in PARAMETERS}
            raise FloatingPointError(f"{name} is not finite at {point}")


def evaluate(d, M, omega, phi, alpha, alpha0=None, gstar=0.0, order=1, *, dgamma=True,
             equipartition=False, enskog: str = DEFAULT_ENSKOG) -> tuple[Parameters, dict[str, np.ndarray]]:
    """Validate, run the chain once and check that every field is finite.

    Returns the validated parameters and {field: array}: gamma, dgamma_dphi, chi, chi0,
    p_star, beta, zeta_star, zeta0_star, nu_D_star, D0_star, D_star, DT_star, Lambda
    (at gstar; lim Lambda/|g*| for gstar = -inf) and the solver's iterations, of the
    kinetic equation ``enskog`` ("revised", the paper's, or "standard").
    """
    standard_flag(enskog)  # the name first: a wrong one fails before any work
    p, order = validate(d, M, omega, phi, alpha, alpha0, gstar, order)
    out = _table(p, order, dgamma, equipartition, enskog)
    values = _columns(out, p)
    # One pass over the whole table (the iteration count is always finite); per-field
    # column passes cost about a third of the time of order 1 on large arrays.
    if not np.isfinite(out).all():
        require_finite(values, [f for f in fields(p.d) if f != "iterations"], p)
    return p, values


class PointLambda:
    """Lambda(omega, M) at one point through the compiled chain, no per-call validation.

    The parameters other than (omega, M) come from validated (scalar-valued) ``p``;
    omega, M inside the validated window is the caller's invariant. Counts calls.
    """

    def __init__(self, p: Parameters, order: int, dgamma: bool = True, equipartition: bool = False,
                 enskog: str = DEFAULT_ENSKOG):
        self._evaluate = kernels(p.d).evaluate
        self._args = [np.array([float(np.ravel(a)[0])]) for a in p.flat()]
        self._M, self._omega = (self._args[PARAMETERS.index(k)] for k in ("M", "omega"))
        self._flags = (order, bool(dgamma), bool(equipartition))
        self._standard = standard_flag(enskog)
        self._out = np.empty((1, len(fields(p.d))))
        self._col = fields(p.d).index("Lambda")
        self.calls = 0

    def __call__(self, omega: float, M: float) -> float:
        self._M[0] = M
        self._omega[0] = omega
        self._evaluate(*self._args, *self._flags, self._out, self._standard)
        self.calls += 1
        return float(self._out[0, self._col])


#: What :func:`reference` returns, in order.
REFERENCE_FIELDS = ("chi", "chi0", "p_star", "zeta_star", "zeta0_star", "gamma")


def reference(p: Parameters) -> tuple[float, ...]:
    """(chi, chi0, p*, zeta*, zeta0*, gamma) at one validated point: the part of the chain
    without mu0 and without transport, so it exists wherever the closures do (disks at
    phi > 0 included)."""
    mod = kernels(p.d)
    M, omega, phi, alpha, alpha0, _ = (float(x[0]) for x in p.flat())
    chi, dchi, chi0, _dchi0, _dmu0 = mod.closures(phi, omega)
    gamma, _ = mod.solve_gamma(M, omega, alpha, alpha0, chi, chi0)
    p_star, _beta, zeta_star, zeta0_star, _nu = mod.state(M, omega, phi, alpha, alpha0, gamma, chi, dchi, chi0)
    return chi, chi0, p_star, zeta_star, zeta0_star, gamma
