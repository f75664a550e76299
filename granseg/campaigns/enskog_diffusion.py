"""D* and D^T* in the Enskog slab at phi = 0.1 and 0.2: the scenes (a homogeneous D0* run and
three slab runs under gravity per phi). The rows (the slab runs re-analysed over the last
ANALYSED of their production, the line through (g*, Lambda) and (4)) are made by
tools/enskog_diffusion.

d = 3, sigma0/sigma = 2, m0/m = 1, alpha = alpha0 = 0.8 (the fig3 point whose Lambda the slab
resolves best). The slab scenes are the fig3 ones (granseg.campaigns.enskog_fig3, walls
0.65/0.4) shortened to L = 20 lambda_ref in 80 cells with 4000 + 4000 particles, so that the
intruder profile relaxes, under the gravity g (g* = g/dT/dz ~ 0, -0.2, -0.4).
"""
from __future__ import annotations

import numpy as np

from ..dsmc.campaign import vary
from .enskog_fig3 import scene_for

OMEGA, M, ALPHA = 2.0, 1.0, 0.8
GRAVITY = (0.0, 0.01, 0.02)
DT = {0.1: 0.02, 0.2: 0.015}
#: Equilibration (1/nu; intruders restart half-way): the intruder profile's slowest mode
#: relaxes over L^2/(pi^2 D) = 41/nu (phi = 0.1) and 59/nu (phi = 0.2) in this slab (D from
#: D0* = (m0 nu/T) D_self); half the equilibration is ~3 of those.
EQUILIBRATION = {0.1: 240.0, 0.2: 360.0}
#: Production (1/nu) in BATCHES batches: with 4000 tracers Lambda fluctuates by ~0.11 over
#: windows of 50/nu (the slowest mode's shot noise, correlated over ~tau), so a point needs
#: ~10 tau for |error| ~ 0.04 (docs/findings/F19.md, F18.md). phi = 0.2: the first 600/nu (40
#: batches) were run first and did not relax (F19); at this density the intruders adsorb at
#: the walls and the slowest mode of the profile is ~200/nu, not L^2/(pi^2 D) = 59/nu
#: (docs/findings/F24.md), so the production was extended (bit-identically, the batch
#: length kept) to 1800/nu and only its last ANALYSED[phi] is used.
PRODUCTION = {0.1: 400.0, 0.2: 1800.0}
BATCHES = {0.1: 40, 0.2: 120}
#: Length of production (1/nu, at its end) that enters the analysis; the rest of the
#: production counts as equilibration (its relaxation shows in Lambda_trace).
ANALYSED = {0.1: 400.0, 0.2: 1200.0}
#: Seeds 9300 + 3 * PHI_INDEX[phi] + (0, 1, 2), whichever phis a call runs.
PHI_INDEX = {0.1: 0, 0.2: 1}
DESCRIPTION = ("D* and D^T* of the Enskog slab DSMC at phi = 0.1, 0.2 (d=3, omega=2, M=1, "
               "alpha=alpha0=0.8): run rows of the homogeneous D0* runs and of the slab's "
               "Lambda(g) runs (their statistics over the analysed last part of the "
               "production, with per-batch traces); derived rows (one per phi, the CSV): the "
               "line through (g*, Lambda) and (4), against the Sonine orders.")


def slab_scene(phi: float, g: float) -> dict:
    """The fig3 slab at solid fraction phi under gravity g (intruders restart from the mean
    of Lambda[1], Lambda[2] at the g* this g is expected to give)."""
    import granseg

    gstar_guess = -g / 0.052  # dT/dz ~ -0.052 in the bulk of this slab
    guess = np.mean([float(granseg.thermal_diffusion_factor(
        d=3, M=M, omega=OMEGA, phi=phi, alpha=ALPHA, gstar=gstar_guess, order=o))
        for o in (1, 2)])
    index = 3 * PHI_INDEX[phi] + GRAVITY.index(g)
    return vary(scene_for(OMEGA, M, "long", 0), {
        "name": f"enskog_diffusion_phi{phi:g}_g{g:g}",
        "description": "d=3, sigma0/sigma=2, m0/m=1, alpha=alpha0=0.8: Lambda(g*) in an "
                       "Enskog slab with local energy balance, for D*, D^T*",
        "system": {"phi": phi}, "field": {"g": g},
        "geometry": {"length": 20.0, "cells": 80, "intruder_start_lambda": round(float(guess), 4)},
        "budget": {"dt": DT[phi], "equilibration": EQUILIBRATION[phi],
                   "duration": PRODUCTION[phi], "batches": BATCHES[phi], "particles": 4000,
                   "intruders": 4000, "seed": 9300 + index}})


def d0_scene(phi: float) -> dict:
    """Homogeneous heated Enskog gas at the slab point; MSD windows in units of the
    intruder's velocity relaxation time 1/(nu nu_D*) (nu_D* of the theory, for the windows)."""
    import granseg

    tv = 1.0 / float(granseg.coefficients(d=3, M=M, omega=OMEGA, phi=phi, alpha=ALPHA).nu_D_star)
    return {"name": f"enskog_diffusion_D0_phi{phi:g}",
            "system": {"d": 3, "M": M, "omega": OMEGA, "phi": phi, "alpha": ALPHA},
            "effects": {"thermostat": True, "dense": True},
            "observables": {"gamma": True, "D0": True, "msd_segment": 12 * tv,
                            "msd_fit_from": 5 * tv, "subensembles": 10},
            "budget": {"particles": 20000, "intruders": 20000, "dt": DT[phi] / 4,
                       "sample_every": tv / 4, "equilibration": 10.0,
                       "duration": 120 * tv, "seed": 9400 + PHI_INDEX[phi], "batches": 10}}


def scenes(phi: float) -> list[dict]:
    """The D0* run and the slab runs at phi."""
    return [d0_scene(phi)] + [slab_scene(phi, g) for g in GRAVITY]
