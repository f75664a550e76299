"""The thermal diffusion factor Lambda: the BNE/RBNE segregation criterion."""
from __future__ import annotations

import numpy as np

from .coefficients import _unwrap, evaluate


def thermal_diffusion_factor(d: int = 3, M=1.0, omega=1.0, phi=0.0, alpha=1.0, alpha0=None,
                             gstar=0.0, order: int = 1, *, dgamma: bool = True,
                             equipartition: bool = False) -> np.ndarray | float:
    """Lambda = [beta D^T* - (p* + g*)(D0* + D*)] / (beta D0*)              (4)

    Lambda > 0: the intruder rises relative to the gas (BNE); Lambda < 0: RBNE.
    gstar <= 0; ``gstar=float('-inf')`` is the limit |g*| -> infinity, where Lambda itself
    diverges: the value returned is then lim Lambda/|g*| = (D0* + D*)/(beta D0*), which
    has the sign of Lambda, so its zero is the criterion D0* + D* = 0.
    Other arguments as in :func:`granseg.coefficients`.
    """
    _, v = evaluate(d, M, omega, phi, alpha, alpha0, gstar, order, dgamma, equipartition)
    return _unwrap(v["Lambda"])
