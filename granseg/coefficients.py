"""The public theory API: ``granseg.coefficients`` and ``granseg.thermal_diffusion_factor``.

Both are one call of :func:`granseg.chain.evaluate` (one pass of the compiled chain);
:func:`coefficients_and_lambda` returns both results of that single pass.
"""
from __future__ import annotations

from dataclasses import dataclass, fields as dc_fields

import numpy as np

from . import chain
from .parameters import DEFAULT_ENSKOG, DEFAULT_ORDER

#: Attributes of :class:`TransportCoefficients` (and keys of ``granseg coeffs --json``).
COEFFICIENT_FIELDS = (
    "gamma", "dgamma_dphi", "chi", "chi0", "p_star", "beta", "zeta_star", "zeta0_star",
    "nu_D_star", "D0_star", "D_star", "DT_star",
)


@dataclass(frozen=True)
class TransportCoefficients:
    """Reduced state and diffusion coefficients of an intruder in a heated Enskog gas.

    gamma        T0/T, root of gamma zeta0* = M zeta*                     (n4.1)
    dgamma_dphi  d gamma/d phi from implicit differentiation               (n7)
    chi, chi0    contact values                                            (7.2), (7.3)
    p_star       p/(nT)                                                    (n1)
    beta         d(phi p*)/d phi                                           (2.2)
    zeta_star, zeta0_star  cooling rates                                   (n5), (n6)
    nu_D_star    momentum-transfer frequency                               (n4)
    D0_star, D_star, DT_star  reduced D0, D, D^T in the requested Sonine order 1-6
                 (the paper's first: (n2), (5), (n3); second: (a1)-(a3); orders 3-6:
                 the order-N Galerkin problem, docs/THEORY.md)
    order        the Sonine order
    enskog       the kinetic equation: "revised" (the paper's; D* through (7.4)) or
                 "standard" (chi0 at the midpoint of the centres; only D* differs)
    Scalars for scalar input, numpy arrays of the broadcast shape otherwise.
    """

    gamma: np.ndarray | float
    dgamma_dphi: np.ndarray | float
    chi: np.ndarray | float
    chi0: np.ndarray | float
    p_star: np.ndarray | float
    beta: np.ndarray | float
    zeta_star: np.ndarray | float
    zeta0_star: np.ndarray | float
    nu_D_star: np.ndarray | float
    D0_star: np.ndarray | float
    D_star: np.ndarray | float
    DT_star: np.ndarray | float
    order: int = DEFAULT_ORDER
    enskog: str = DEFAULT_ENSKOG

    def as_dict(self) -> dict[str, float | list | int | str]:
        """Plain-Python values (floats or nested lists) keyed by attribute name, with the
        Sonine ``order`` and the kinetic equation ``enskog`` they were computed in."""
        out: dict[str, float | list | int | str] = {
            f: np.asarray(getattr(self, f)).tolist() for f in COEFFICIENT_FIELDS}
        out["order"], out["enskog"] = int(self.order), self.enskog
        return out


def _unwrap(a: np.ndarray):
    return float(a) if a.ndim == 0 else a


def coefficients(d: int = 3, M=1.0, omega=1.0, phi=0.0, alpha=1.0, alpha0=None, order: int = DEFAULT_ORDER,
                 *, dgamma: bool = True, equipartition: bool = False,
                 enskog: str = DEFAULT_ENSKOG) -> TransportCoefficients:
    """Temperature ratio and diffusion coefficients D0*, D*, D^T* of the intruder.

    d: 2 or 3; M = m0/m > 0; omega = sigma0/sigma > 0; phi in [0, 0.64) for spheres, [0, 0.82) for disks;
    alpha, alpha0 in (0, 1] (alpha0 defaults to alpha); order: Sonine order, 1 ... 6
    (default DEFAULT_ORDER = 4, converged to 1 % in Lambda over the paper's figure windows;
    1 and 2 are the paper's closed forms).
    dgamma=False drops d gamma/d phi from D* (the criterion of the paper's Ref. [G08]);
    equipartition=True imposes T0 = T. enskog: the kinetic equation, "revised" (the
    paper's, default) or "standard" (chi0 read at the midpoint of the centres; D* differs
    for sigma0 != sigma at phi > 0, D0* and D^T* do not). Arrays broadcast against each other.
    """
    return coefficients_and_lambda(d, M, omega, phi, alpha, alpha0, 0.0, order, dgamma=dgamma,
                                   equipartition=equipartition, enskog=enskog)[0]


def thermal_diffusion_factor(d: int = 3, M=1.0, omega=1.0, phi=0.0, alpha=1.0, alpha0=None,
                             gstar=0.0, order: int = DEFAULT_ORDER, *, dgamma: bool = True,
                             equipartition: bool = False, enskog: str = DEFAULT_ENSKOG) -> np.ndarray | float:
    """Lambda = [beta D^T* - (p* + g*)(D0* + D*)] / (beta D0*)              (4)

    Lambda > 0: the intruder rises relative to the gas (BNE); Lambda < 0: RBNE.
    gstar <= 0; ``gstar=float('-inf')`` is the limit |g*| -> infinity, where Lambda itself
    diverges: the value returned is then lim Lambda/|g*| = (D0* + D*)/(beta D0*), which
    has the sign of Lambda, so its zero is the criterion D0* + D* = 0.
    Other arguments as in :func:`granseg.coefficients`.
    """
    return coefficients_and_lambda(d, M, omega, phi, alpha, alpha0, gstar, order, dgamma=dgamma,
                                   equipartition=equipartition, enskog=enskog)[1]


def coefficients_and_lambda(d: int = 3, M=1.0, omega=1.0, phi=0.0, alpha=1.0, alpha0=None,
                            gstar=0.0, order: int = DEFAULT_ORDER, *, dgamma: bool = True,
                            equipartition: bool = False,
                            enskog: str = DEFAULT_ENSKOG) -> tuple[TransportCoefficients, np.ndarray | float]:
    """(coefficients, Lambda) from one pass of the chain; arguments as in
    :func:`thermal_diffusion_factor`."""
    _, v = chain.evaluate(d, M, omega, phi, alpha, alpha0, gstar, order, dgamma=dgamma,
                          equipartition=equipartition, enskog=enskog)
    c = TransportCoefficients(**{f: _unwrap(v[f]) for f in COEFFICIENT_FIELDS}, order=int(order), enskog=enskog)
    return c, _unwrap(v["Lambda"])


assert tuple(f.name for f in dc_fields(TransportCoefficients))[:-2] == COEFFICIENT_FIELDS
