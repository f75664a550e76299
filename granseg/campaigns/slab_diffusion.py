"""D* and D^T* at phi = 0 from the slab's Lambda(g*) (the slab_fig2 campaign and its gravity
series) and D0* of the homogeneous DSMC at the same point: the homogeneous scenes and their
rows. The line through (g*, Lambda) and (4) are made by tools/slab_diffusion (derived rows).
"""
from __future__ import annotations

from typing import Any

from ..dsmc.campaign import vary

BASE: dict[str, Any] = {
    "system": {"d": 3, "phi": 0.0},
    "effects": {"thermostat": True, "dense": False},
    "observables": {"gamma": True, "D0": True, "subensembles": 10},
    "budget": {"particles": 20000, "intruders": 20000, "dt": 2.5e-3, "equilibration": 10.0,
               "batches": 10},
}
DESCRIPTION = ("D* and D^T* from Lambda(g*) of the slab DSMC (granseg/data/slab_fig2*.json) "
               "and D0* of the homogeneous DSMC (the run rows, one per point), by (4) at "
               "phi=0; the derived rows (one per point and fitting method) against the Sonine "
               "orders of COMPARE_ORDERS.")


#: The seeds of the stored runs, made under earlier seed rules, by (omega, alpha, alpha0).
STORED_SEEDS = {(1.6, 0.7, 0.7): 9100, (3.0, 0.7, 0.7): 9106}


def d0_scene(omega: float, alpha: float, alpha0: float) -> dict:
    """Homogeneous dilute heated gas at the slab point (M = omega^3); MSD windows in units of
    the intruder's velocity relaxation time 1/(nu nu_D*) (nu_D* of the theory, used only for
    the windows); seed 9100 + 100 omega (STORED_SEEDS where they apply)."""
    import granseg

    M = omega ** 3
    tv = 1.0 / float(granseg.coefficients(d=3, M=M, omega=omega, phi=0.0, alpha=alpha,
                                          alpha0=alpha0).nu_D_star)
    return vary(BASE, {"name": f"D0_w{omega:g}_a{alpha:g}_a0{alpha0:g}",
                       "system": {"M": M, "omega": omega, "alpha": alpha, "alpha0": alpha0},
                       "observables": {"msd_segment": 12 * tv, "msd_fit_from": 5 * tv},
                       "budget": {"sample_every": tv / 4, "duration": 120 * tv,
                                  "seed": STORED_SEEDS.get((omega, alpha, alpha0),
                                                           9100 + int(round(100 * omega)))}})


def d0_row(sc: dict, r: Any) -> dict:
    sy = sc["system"]
    return {"omega": sy["omega"], "M": sy["M"], "alpha": sy["alpha"], "alpha0": sy["alpha0"],
            "D0_star": r.D0_star, "D0_star_err": r.D0_star_err, "gamma": r.gamma}
