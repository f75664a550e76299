"""The periodic box's imposed heating profile ([heating]): a thermostat strength that varies
along z, so that the gas holds a steady temperature gradient without walls.

xi^2(z) = xi^2_(n5) (1 + a sin(2 pi z/L)) with xi^2_(n5) the homogeneous box's strength at
(n, T) = (1, 1/2). In the steady state heating minus cooling is the divergence of the heat
flux, second order in the gradients, so the Navier-Stokes transport (Lambda, D, D^T) of the
box is the theory's; there are no wall layers and no adsorption, and the slowest mode of
the intruder profile is L^2/(4 pi^2 D) (a walled slab's: L^2/(pi^2 D)).
"""
from __future__ import annotations

from typing import Any, Mapping

import numpy as np

#: Heating profiles: the factor on xi^2 as a function of the phase 2 pi z/L.
PROFILES = ("sine",)
#: Largest amplitude: xi^2 stays positive and T(z) within a factor ~(1.8/0.2)^2.
MAX_AMPLITUDE = 0.8


def heated(spec: Mapping[str, Mapping[str, Any]]) -> bool:
    """Whether the scene imposes a heating profile with a nonzero amplitude."""
    return float(spec.get("heating", {}).get("amplitude", 0.0)) != 0.0


def heating_factor(spec: Mapping[str, Mapping[str, Any]], z: np.ndarray, L: float) -> np.ndarray:
    """The factor on the thermostat strength xi^2 at the heights z (1 without [heating])."""
    a = float(spec.get("heating", {}).get("amplitude", 0.0))
    return 1.0 + a * np.sin(2.0 * np.pi * np.asarray(z, float) / L)


def rising(z: np.ndarray, L: float) -> np.ndarray:
    """The cells on the half period where the imposed heating (hence T) rises with z; the
    rest is the falling half. Lambda is also read on each half alone (a lag of the intruder
    profile behind the gas would make the two differ)."""
    return np.cos(2.0 * np.pi * np.asarray(z, float) / L) > 0.0


def gradient_measures(lnT: np.ndarray, lam: np.ndarray, dz: float) -> tuple[float, float]:
    """(Delta ln T, max lambda |d ln T/dz|) of the box from the fundamental Fourier mode of
    the measured ln T (the cell-to-cell noise of a difference quotient would dominate the
    maximum); lam: the local mean free path per cell."""
    n = lnT.size
    c = np.fft.rfft(lnT - lnT.mean())[1] * 2.0 / n
    k = 2.0 * np.pi / (n * dz)
    z = (np.arange(n) + 0.5) * dz
    grad = np.real(1j * k * c * np.exp(1j * k * z))
    return float(2.0 * abs(c)), float(np.max(lam * np.abs(grad)))
