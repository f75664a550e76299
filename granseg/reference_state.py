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

from . import chain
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
    values = chain.reference(p)
    if not np.all(np.isfinite(values)):
        raise ValueError(f"the reference state is not finite at d={d}, M={M}, omega={omega}, phi={phi}")
    return ReferenceState(**{k: float(v) for k, v in zip(chain.REFERENCE_FIELDS, values)})
