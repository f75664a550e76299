"""Checks of a scene before it runs: what cannot finish is refused with a one-line reason,
and a long run says first how long it will take.

Packing (a walled dense slab). At a steady state without gravity the pressure is uniform,
p = n T p*(phi), with p* of the closures ((n1), granseg.coefficients), and the temperature
between the walls is taken as the Fourier profile of a conductivity ~ sqrt(T), T^(3/2)
linear in z. phi(z) then follows from phi p*(phi) T = const, the constant fixed by the
scene's mean phi (dilute: n ~ 1/T). At the cold wall the density is higher still: the wall
bears the kinetic pressure only, n_wall T = p (the hard-wall contact theorem), so the wall
cell holds phi_wall = phi_cold p*(phi_cold). A scene whose phi_wall reaches the packing limit
PHI_MAX[d] is warned of before it runs: the wall cells average the contact peak over their
width, and one that leaves the closures' range fails the analysis after the run has cost its
time (phi = 0.2 between walls at 0.8 and 0.25, L = 50 lambda in 250 cells: predicted
phi_cold = 0.28, phi_wall = 0.97; measured 0.23 next to the wall and 0.61 in the wall cell,
and a longer run failed at a local phi of 0.64). A scene whose phi_cold itself reaches the
limit cannot exist and is refused.

Time. steps = (equilibration + duration)/dt, particle-steps = steps (particles +
intruders); the estimate is particle-steps / RATES[geometry], particle-steps per second of
one core measured on the project's 2-core machine (docs/DSMC.md, "Cost before a run").
A run estimated above LONG_RUN seconds prints these numbers on stderr before it starts; one
above MAX_RUN seconds cannot be waited for and is refused.
"""
from __future__ import annotations

import math
import sys
from typing import NamedTuple, TextIO

import numpy as np

from ..parameters import PHI_MAX
from .scene import Scene

#: Particle-steps per second on one core (NUMBA_NUM_THREADS=1), measured with
#: granseg.dsmc.simulate on the project's machine (docs/DSMC.md, "Cost before a run"):
#: homogeneous dense box 4000 particles 1.7e7; dilute slab 8000 particles 2.4e7 and 50 000
#: particles 1.7e7; Enskog slab (phi = 0.1) 8000 particles 2.6e6. Each constant is below
#: its measurements: an estimate that errs long.
RATES = {"homogeneous": 1.0e7, "slab": 1.0e7, "periodic": 1.0e7, "enskog": 2.5e6}
#: Runs estimated longer than this (seconds) print their cost first.
LONG_RUN = 60.0
#: Runs estimated longer than this (a week on one core) are refused.
MAX_RUN = 7 * 24 * 3600.0


class Cost(NamedTuple):
    """What a run will take: steps, particle-steps, the estimated seconds on one core."""

    steps: int
    particle_steps: float
    seconds: float


def cost(sc: Scene) -> Cost:
    """The steps, particle-steps and estimated seconds of a single-point scene."""
    b = sc["budget"]
    steps = int(round((b["equilibration"] + b["duration"]) / b["dt"]))
    ps = float(steps) * (b["particles"] + b["intruders"])
    kind = "enskog" if sc.geometry != "homogeneous" and sc.dense else sc.geometry
    return Cost(steps, ps, ps / RATES[kind])


def _p_star(d: int, phi: np.ndarray, alpha: float) -> np.ndarray:
    from ..coefficients import coefficients

    return np.asarray(coefficients(d=d, M=1.0, omega=1.0, phi=phi, alpha=alpha, order=1).p_star)


def wall_packing(sc: Scene) -> tuple[float, float]:
    """(phi at the cold wall, phi at its contact) predicted for a walled slab at uniform
    pressure; (phi, phi) for a scene without walls or spatial collisions."""
    sy = sc.system()
    phi = float(sy["phi"])
    if sc.geometry != "slab" or not sc.dense or phi == 0.0:
        return phi, phi
    d, w = int(sy["d"]), sc["walls"]
    grid = np.linspace(0.0, PHI_MAX[d], 401)[:-1]
    pstar = _p_star(d, grid, float(sy["alpha"]))
    load = grid * pstar  # phi p*(phi): increasing, phi(z) = its inverse at const/T(z)
    u = np.linspace(w["T_bottom"] ** 1.5, w["T_top"] ** 1.5, 201)
    T = u ** (2.0 / 3.0)

    def mean_phi(c: float) -> float:
        return float(np.mean(np.interp(c / T, load, grid, right=np.inf)))

    lo, hi = 0.0, float(load[-1] * T.min())
    if mean_phi(hi) < phi:  # even the densest admissible cold side leaves the mean short
        return math.inf, math.inf
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if mean_phi(mid) < phi else (lo, mid)
    cold = float(np.interp(hi / T.min(), load, grid))
    return cold, cold * float(np.interp(cold, grid, pstar))


def check(sc: Scene, *, announce: bool = True, stream: TextIO | None = None) -> Cost:
    """Refuse (ValueError, one line) a scene that cannot finish; print the cost of a long
    one on stderr when announce. Returns the cost."""
    sy = sc.system()
    cold, wall = wall_packing(sc)
    pmax = PHI_MAX[int(sy["d"])]
    w = sc.spec.get("walls", {})
    where = (f"system.phi = {sy['phi']:g} between walls at T = {w.get('T_bottom', 0):g} and "
             f"{w.get('T_top', 0):g}")
    if cold >= pmax:
        raise ValueError(f"{where} would pack the gas beyond the limit {pmax:g} at the cold wall "
                         "(uniform pressure n T p*): lower system.phi or bring walls.T_top "
                         "closer to walls.T_bottom")
    if announce and wall >= pmax:
        print(f"{sc.name}: warning: {where} packs the cold wall's cells towards phi = "
              f"{cold:.2g} x p* = {wall:.2g} (contact theorem; the limit is {pmax:g}); the run "
              "may fail in its analysis at a local phi beyond the limit: lower system.phi or "
              "bring the wall temperatures closer", file=stream or sys.stderr)
    c = cost(sc)
    if c.seconds > MAX_RUN:
        raise ValueError(f"{sc.name}: {c.steps:.3g} steps x {sc['budget']['particles'] + sc['budget']['intruders']} "
                         f"particles = {c.particle_steps:.2g} particle-steps, about "
                         f"{c.seconds / 86400:.0f} days on one core (limit {MAX_RUN / 86400:.0f}): "
                         "lower budget.duration or budget.particles")
    if announce and c.seconds > LONG_RUN:
        print(f"{sc.name}: {c.steps} steps, {c.particle_steps:.3g} particle-steps, about "
              f"{_duration(c.seconds)} on one core (estimate)", file=stream or sys.stderr)
    return c


def _duration(seconds: float) -> str:
    if seconds < 120:
        return f"{seconds:.0f} s"
    if seconds < 7200:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"
