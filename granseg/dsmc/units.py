"""Units and geometric factors shared by every geometry (docs/DSMC.md, "Units").

m = sigma = 1; times in 1/nu with nu = n sigma^(d-1) sqrt(2 T/m) at the thermostat's target
T* = 1/2 (so nu = 1 there).
"""
from __future__ import annotations

import math

T_TARGET = 0.5  # nu = sqrt(2 T/m) = 1 at the target temperature


GMAX_SIGMAS = 5.5  # initial majorant |g|_max in units of the per-component std of g


def solid_angle_factor(d: int) -> float:
    """B_d = int dsigma Theta(s.g) (s.g) = pi^((d-1)/2)/Gamma((d+1)/2): pi (d=3), 2 (d=2)."""
    return math.pi ** ((d - 1) / 2) / math.gamma((d + 1) / 2)


def reduced_diameter(d: int, phi: float) -> float:
    """n sigma^d = phi / v_d(1/2) with v_d(r) = pi^(d/2) r^d / Gamma(d/2 + 1)."""
    return phi * 2.0 ** d * math.gamma(d / 2 + 1) / math.pi ** (d / 2)


def full_solid_angle(d: int) -> float:
    """Omega_d = 2 pi^(d/2)/Gamma(d/2): 4 pi (d = 3), 2 pi (d = 2)."""
    return 2.0 * math.pi ** (d / 2) / math.gamma(d / 2)
