"""A simulated number beside its theory: the theory at the default Sonine order and the
distance in standard errors, as every headline prints it ("0.716 ± 0.0009 (theory [4]
0.7150: +1.8σ)").

The homogeneous box is compared with the heated reference state: gamma with the root of
(n4.1), D0* with D0* at granseg.parameters.DEFAULT_ORDER, both at the scene's point (φ when
the scene is dense, else 0: the simulated equation). A box without the thermostat is the
cooling state, which this theory does not describe: no theory number then. The slab's
Λ is compared with Λ (4) at the default order at the bulk's φ and the measured g*
(``SlabResult.Lambda_theory``, evaluated there at every order of COMPARE_ORDERS).
"""
from __future__ import annotations

import math
from typing import Any, Mapping

from ..coefficients import coefficients
from ..parameters import DEFAULT_ORDER


def distance_sigma(value: float, err: float, theory: float) -> float:
    """(value - theory)/err; NaN when the error is missing or zero."""
    if not (math.isfinite(value) and math.isfinite(theory) and math.isfinite(err)) or err <= 0:
        return math.nan
    return (value - theory) / err


def versus(value: float, err: float, theory: float, label: str) -> str:
    """'(theory LABEL t: +1.8σ)', the distance left out where the error is missing; '' without
    a theory number."""
    if theory is None or not math.isfinite(theory):
        return ""
    s = distance_sigma(value, err, theory)
    dist = f": {s:+.1f}σ" if math.isfinite(s) else ""
    return f" (theory {label} {theory:.5g}{dist})"


def homogeneous_theory(scene: Mapping[str, Any]) -> tuple[float, float]:
    """(gamma of (n4.1), D0* at the default Sonine order) at a homogeneous scene's point
    (the scene's dict); (NaN, NaN) without the thermostat (the cooling state) or where the
    theory is not finite."""
    sy, ef = scene["system"], scene["effects"]
    if not ef.get("thermostat", True):
        return math.nan, math.nan
    phi = sy["phi"] if ef.get("dense", False) else 0.0
    alpha0 = sy.get("alpha0")
    try:
        c = coefficients(d=sy["d"], M=sy["M"], omega=sy["omega"], phi=phi, alpha=sy["alpha"],
                         alpha0=sy["alpha"] if alpha0 is None else alpha0, order=DEFAULT_ORDER)
    except ValueError:
        return math.nan, math.nan
    return float(c.gamma), float(c.D0_star)
