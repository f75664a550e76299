"""The homogeneous reference state: contact values, cooling rates and gamma.

This is the part of the theory chain that needs no chemical potential mu0 (so it exists
for disks at phi > 0 too): closures chi (7.2), chi0 (7.3), the pressure p* (n1), the
cooling rates zeta* (n5), zeta0* (n6) and the temperature ratio gamma = T0/T, root of
gamma zeta0* = M zeta* (n4.1). The simulator takes every theory number it needs from
here, so that the formulas it uses are the derived, generated ones.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import kernels
from .parameters import prepare


@dataclass(frozen=True)
class ReferenceState:
    """Homogeneous heated state at one parameter point (floats)."""

    chi: float         # gas-gas contact value (7.2)
    chi0: float        # intruder-gas contact value, tracer limit (7.3)
    p_star: float      # p/(nT) (n1)
    zeta_star: float   # gas cooling rate / nu (n5)
    zeta0_star: float  # intruder cooling rate / nu at gamma (n6)
    gamma: float       # T0/T (n4.1)


def reference_state(d: int, M: float, omega: float, phi: float, alpha: float,
                    alpha0: float | None = None) -> ReferenceState:
    """Reference state of the heated Enskog gas with a tracer intruder at one point.

    Validates the input like every public entry point (ValueError naming the parameter).
    """
    p = prepare(d, M, omega, phi, alpha, alpha0)
    if p.shape != ():
        raise ValueError("reference_state takes scalar parameters")
    mod = kernels.module(p.d)
    M_, om, ph, a, a0 = (float(x) for x in (p.M, p.omega, p.phi, p.alpha, p.alpha0))
    chi, dchi, chi0, _dchi0, _dmu0 = mod.closures(ph, om)
    gamma, _ = mod.solve_gamma(M_, om, a, a0, chi, chi0)
    p_star, _beta, zeta_star, zeta0_star, _nu = mod.state(M_, om, ph, a, a0, gamma, chi, dchi, chi0)
    values = (chi, chi0, p_star, zeta_star, zeta0_star, gamma)
    if not np.all(np.isfinite(values)):
        raise ValueError(f"the reference state is not finite at d={d}, M={M}, omega={omega}, phi={phi}")
    return ReferenceState(*(float(v) for v in values))
