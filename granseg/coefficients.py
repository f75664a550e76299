"""The diffusion transport coefficients of the intruder: ``granseg.coefficients``."""
from __future__ import annotations

from dataclasses import dataclass, fields as dc_fields

import numpy as np

from . import kernels
from .parameters import Parameters, check_order, prepare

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
    D0_star, D_star, DT_star  reduced D0, D, D^T in the requested Sonine order
                 (first: (n2), (5), (n3); second: (a1)-(a3))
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
    order: int = 1

    def as_dict(self) -> dict[str, float | list]:
        """Plain-Python values (floats or nested lists) keyed by attribute name."""
        return {f: np.asarray(getattr(self, f)).tolist() for f in COEFFICIENT_FIELDS}


def check_closure(p: Parameters) -> None:
    """Refuse phi > 0 where the dimension's closure lacks mu0 (D* needs d(mu0/T)/d phi)."""
    mod = kernels.module(p.d)
    if not mod.HAS_MU0 and np.any(p.phi > 0):
        raise ValueError(f"phi > 0 is not available for d = {p.d}: no chemical-potential closure "
                         f"(7.4) for this dimension; allowed phi = 0")


def _finite(values: dict[str, np.ndarray], names, p: Parameters) -> None:
    for name in names:
        bad = ~np.isfinite(values[name])
        if np.any(bad):
            i = int(np.flatnonzero(np.ravel(bad))[0])
            point = {k: float(np.ravel(getattr(p, k))[i]) for k in ("M", "omega", "phi", "alpha", "alpha0")}
            raise FloatingPointError(f"{name} is not finite at {point}")


def evaluate(d, M, omega, phi, alpha, alpha0=None, gstar=0.0, order=1, dgamma=True,
             equipartition=False) -> tuple[Parameters, dict[str, np.ndarray]]:
    """Validated, finite-checked run of the generated chain (shared by the public API)."""
    p = prepare(d, M, omega, phi, alpha, alpha0, gstar)
    order = check_order(order, kernels.orders(p.d))
    check_closure(p)
    values = kernels.evaluate(p, order, dgamma=dgamma, equipartition=equipartition)
    _finite(values, COEFFICIENT_FIELDS + ("Lambda",), p)
    return p, values


def _unwrap(a: np.ndarray):
    return float(a) if a.ndim == 0 else a


def coefficients(d: int = 3, M=1.0, omega=1.0, phi=0.0, alpha=1.0, alpha0=None, order: int = 1,
                 *, dgamma: bool = True, equipartition: bool = False) -> TransportCoefficients:
    """Temperature ratio and diffusion coefficients D0*, D*, D^T* of the intruder.

    d: 2 or 3; M = m0/m > 0; omega = sigma0/sigma > 0; phi in [0, 0.64) for spheres, [0, 0.82) for disks;
    alpha, alpha0 in (0, 1] (alpha0 defaults to alpha); order: Sonine order (1 or 2).
    dgamma=False drops d gamma/d phi from D* (the criterion of the paper's Ref. [G08]);
    equipartition=True imposes T0 = T. Arrays broadcast against each other.
    """
    _, v = evaluate(d, M, omega, phi, alpha, alpha0, 0.0, order, dgamma, equipartition)
    return TransportCoefficients(**{f: _unwrap(v[f]) for f in COEFFICIENT_FIELDS}, order=order)


assert tuple(f.name for f in dc_fields(TransportCoefficients))[:-1] == COEFFICIENT_FIELDS
