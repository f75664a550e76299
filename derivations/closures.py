"""Equilibrium closures: contact values chi, chi0 and the intruder chemical potential.

A closure is the set of functions of (phi, omega) the Enskog theory needs but does not
derive. Each dimension registers one :class:`Closure`; a new closure (another
equation of state, another dimension) is one more entry in ``CLOSURES`` and the code
generator picks it up.

Hard spheres (d = 3), the paper's choice:
    chi   Carnahan-Starling                                    (7.2)
    chi0  Boublik / Mansoori-Carnahan-Starling-Leland, tracer  (7.3)
    mu0   the chemical potential consistent with (7.3)         (7.4)

Hard disks (d = 2): Henderson's chi and the Jenkins-Mancini chi0 in the tracer limit.
The paper gives no mu0 for disks, so ``mu0_excess`` is None and the dense D* (which
needs d(mu0/T)/d phi) is available for disks only at phi = 0.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .symbols import omega, phi


@dataclass(frozen=True)
class Closure:
    """Contact values and excess chemical potential as functions of phi and omega."""

    name: str
    chi: sp.Expr
    chi0: sp.Expr
    #: mu0/T minus its ideal part ln(n0 lambda0^d); None where the closure lacks it.
    mu0_excess: sp.Expr | None

    @property
    def dchi(self) -> sp.Expr:
        return sp.diff(self.chi, phi)

    @property
    def dchi0(self) -> sp.Expr:
        return sp.diff(self.chi0, phi)

    @property
    def dmu0(self) -> sp.Expr | None:
        """phi * d(mu0/T)/d phi at constant T and n0 (the combination in (5), (a6), (a7))."""
        if self.mu0_excess is None:
            return None
        return sp.factor(phi * sp.diff(self.mu0_excess, phi))


_L = sp.log(1 - phi)

HARD_SPHERES = Closure(
    name="hard spheres: Carnahan-Starling (7.2), BMCSL (7.3), (7.4)",
    chi=(1 - phi / 2) / (1 - phi) ** 3,  # (7.2)
    chi0=(  # (7.3)
        1 / (1 - phi)
        + 3 * omega / (1 + omega) * phi / (1 - phi) ** 2
        + 2 * omega**2 / (1 + omega) ** 2 * phi**2 / (1 - phi) ** 3
    ),
    mu0_excess=(  # (7.4) without ln(n0 lambda0^3)
        -_L
        + 3 * omega * phi / (1 - phi)
        + 3 * omega**2 * (_L + phi * (2 - phi) / (1 - phi) ** 2)
        - omega**3 * (2 * _L + phi * (1 - 6 * phi + 3 * phi**2) / (1 - phi) ** 3)
    ),
)

HARD_DISKS = Closure(
    name="hard disks: Henderson chi, Jenkins-Mancini chi0 (no mu0)",
    chi=(1 - sp.Rational(7, 16) * phi) / (1 - phi) ** 2,
    chi0=1 / (1 - phi) + sp.Rational(9, 8) * omega / (1 + omega) * phi / (1 - phi) ** 2,
    mu0_excess=None,
)

#: The closure used for each dimension.
CLOSURES: dict[int, Closure] = {3: HARD_SPHERES, 2: HARD_DISKS}
