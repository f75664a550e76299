"""Dense disks: gamma and D0* of an intruder in a heated hard-disk gas (d = 2, omega = 2,
alpha0 = alpha) at phi in {0.2, 0.4}, M in {1/8, 2}, alpha in {1, 0.9, 0.5} (alpha = 1
normalises D0*(alpha)/D0*(1)); 5e4 gas particles and 5e4 intruders at the paper's time step.
Seeds 201, 202, ... in the order of the points.
"""
from __future__ import annotations

from typing import Any

from ..dsmc.campaign import Campaign, six_digits, vary
from . import homogeneous

D, OMEGA = 2, 2.0
PHIS = (0.2, 0.4)
MASSES = (0.125, 2.0)
ALPHAS = (1.0, 0.9, 0.5)
#: MSD windows (msd_fit_from, msd_segment) in 1/nu per (phi, M): the fit starts after
#: >= 8 velocity relaxation times 1/(nu nu_D*) at the smallest nu_D* of the alpha range
#: (nu_D* from (n4): 9.4, 2.6 at phi = 0.2 and 15.9, 4.3 at phi = 0.4 for M = 1/8, 2).
WINDOWS = {(0.2, 0.125): (1.0, 3.0), (0.2, 2.0): (3.5, 10.0),
           (0.4, 0.125): (0.6, 2.0), (0.4, 2.0): (2.0, 6.0)}
BASE: dict[str, Any] = {
    "system": {"d": D, "omega": OMEGA},
    "effects": {"thermostat": True, "dense": True},
    "observables": {"gamma": True, "D0": True, "cooling_rate": True, "a2": True,
                    "subensembles": 10},
    "budget": {"particles": 50000, "intruders": 50000, "dt": 2.5e-4, "sample_every": 0.25,
               "batches": 10, "checkpoint_every": 60.0},
}
DESCRIPTION = ("DSMC (granseg.dsmc) of the homogeneous Enskog-Lorentz equation for hard disks "
               "(d=2), heated by a white-noise thermostat; omega=2, alpha0=alpha. Errors: one "
               "standard error. D0_ratio = D0*(alpha)/D0*(1) at the same phi and M.")


def scene_for(phi: float, M: float, alpha: float, seed: int) -> dict:
    """One dense-disk point: BASE at (phi, M, alpha) with its MSD windows."""
    fit_from, segment = WINDOWS[(phi, M)]
    return vary(BASE, {
        "name": f"disks_phi{phi:g}_M{M:g}_alpha{alpha:g}",
        "description": f"d=2, omega={OMEGA:g}, phi={phi:g}, alpha0=alpha (dense disks)",
        "system": {"M": M, "phi": phi, "alpha": alpha},
        "observables": {"msd_segment": segment, "msd_fit_from": fit_from},
        "budget": {"equilibration": 10.0 if M >= 1 else 5.0, "duration": 8 * segment,
                   "seed": seed}})


def scenes() -> list[dict]:
    pts = [(p, m, a) for p in PHIS for m in MASSES for a in ALPHAS]
    return [scene_for(*pt, 201 + i) for i, pt in enumerate(pts)]


def row(sc: dict, r: Any) -> dict:
    sy = sc["system"]
    return {"d": D, "omega": OMEGA, "phi": sy["phi"], "M": sy["M"], "alpha": sy["alpha"],
            "alpha0": sy["alpha"], **homogeneous.measured(r, sc["budget"]["seed"]),
            **homogeneous.theory(d=D, M=sy["M"], omega=OMEGA, phi=sy["phi"],
                                 alpha=sy["alpha"])}


def campaign() -> Campaign:
    return Campaign("dsmc_disk_points", DESCRIPTION, scenes(), row,
                    columns=homogeneous.columns("d", "omega", "phi", "M"), cell=six_digits,
                    arrange=homogeneous.with_ratios(lambda r: (r["phi"], r["M"])))
