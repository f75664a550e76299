"""The paper's comparison figures fign2, mu2 (M = 1/8, 2) and mu15 (M = 1/5, 1/2): gamma and
D0*(alpha)/D0*(1) of the homogeneous DSMC at (d, omega, phi) = (3, 2, 0.2), alpha0 = alpha.

MSD windows scale with the intruder's velocity relaxation time 1/(nu nu_D*) (about 0.14/nu
for M = 2, 0.02/nu for M = 1/8). Seeds 101, 102, ... in the order of the points.
"""
from __future__ import annotations

from typing import Any

from ..dsmc.campaign import Campaign, six_digits, vary
from . import homogeneous

ALPHAS = (1.0, 0.9, 0.7, 0.5)
MAIN_M = (0.125, 2.0)
EXTRA_M = (0.2, 0.5)
#: Particles (and intruders) per point for each budget.
PARTICLES = {"long": 50000, "paper": 2_000_000}
BASE: dict[str, Any] = {
    "description": "d=3, omega=2, phi=0.2, alpha0=alpha (figs fign2, mu2, mu15)",
    "system": {"d": 3, "omega": 2.0, "phi": 0.2},
    "effects": {"thermostat": True, "dense": True},
    "observables": {"gamma": True, "D0": True, "cooling_rate": True, "a2": True,
                    "subensembles": 10},
    "budget": {"dt": 2.5e-4, "sample_every": 0.25, "equilibration": 5.0, "batches": 10,
               "checkpoint_every": 60.0},
}
#: MSD windows and production by intruder class: heavy (M >= 1) and light.
WINDOWS = {True: ({"msd_segment": 4.0, "msd_fit_from": 1.5}, 80.0),
           False: ({"msd_segment": 1.5, "msd_fit_from": 0.5}, 45.0)}
DESCRIPTION = ("DSMC (granseg.dsmc) of the homogeneous Enskog-Lorentz equation, heated by a "
               "white-noise thermostat; d=3, omega=2, phi=0.2, alpha0=alpha. Errors: one "
               "standard error. D0_ratio = D0*(alpha)/D0*(1) at the same M.")


def scene_for(M: float, alpha: float, seed: int, particles: int = PARTICLES["long"]) -> dict:
    """One point: BASE at (M, alpha) with the windows of its class and the budget's size."""
    windows, duration = WINDOWS[M >= 1.0]
    return vary(BASE, {"name": f"paper_M{M:g}_alpha{alpha:g}",
                       "system": {"M": M, "alpha": alpha}, "observables": windows,
                       "budget": {"particles": particles, "intruders": particles,
                                  "duration": duration, "seed": seed}})


def scenes(budget: str = "long", extra: bool = False) -> list[dict]:
    """The points in seed order (M slowest)."""
    masses = MAIN_M + (EXTRA_M if extra else ())
    pts = [(M, a) for M in masses for a in ALPHAS]
    return [scene_for(M, a, 101 + i, PARTICLES[budget]) for i, (M, a) in enumerate(pts)]


def row(sc: dict, r: Any) -> dict:
    sy = sc["system"]
    return {"M": sy["M"], "alpha": sy["alpha"], "alpha0": sy["alpha"],
            **homogeneous.measured(r, sc["budget"]["seed"]),
            **homogeneous.theory(d=3, M=sy["M"], omega=2.0, phi=0.2, alpha=sy["alpha"])}


def campaign(budget: str = "long", extra: bool = False) -> Campaign:
    return Campaign("dsmc_paper_points", DESCRIPTION, scenes(budget, extra), row,
                    columns=homogeneous.columns("M"), cell=six_digits,
                    arrange=homogeneous.with_ratios(lambda r: r["M"]))
