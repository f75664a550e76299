"""Named slots of the slab DSMC's arrays (the Layout idiom of granseg.dsmc.layout): the
template and the Python side read them here.

Particle rows (gas and intruders alike): [v_1 .. v_d, z] with v_d the component along z.
"""
from __future__ import annotations

from ..layout import Layout, scalars

#: Per-cell state: thermostat strength, NTC majorants and remainders; the contact values
#: chi, chi0 at the cell's time-averaged density and the fraction `contact` of sigma12 at
#: which an intruder of the cell reads chi0 (spatial Enskog collisions only).
CELL = scalars("xi2", "gmax", "gmax0", "rem_gg", "rem_ig", "chi", "chi0", "contact")
#: Cumulative tallies, one row per plane z = k dz (k = 0..ncell; rows 0 and ncell are the
#: walls) for eflux, one row per cell for the others.
#: pzz_coll: z-momentum carried across plane k by collisions (spatial Enskog collisions only).
TALLY = scalars("eflux", "eloss", "coll_gg", "coll_ig", "pzz_coll")
#: Global counters.
COUNTS = scalars("cand_gg", "cand_ig", "exceed_gg", "exceed_ig", "wall_bottom", "wall_top")
#: The parameter vector p.
#: Spatial Enskog collisions add the diameters sigma, sigma12 as lengths; a force on the
#: gas only, its amplitude gas_sine (F0 sin(2 pi z/L)).
PARAMS = scalars("dt", "L", "cgg", "cig", "alpha", "alpha0", "mu", "M", "T_bottom", "T_top",
                 "g", "sigma", "sigma12", "gas_sine")
#: Per-cell sums of one snapshot (sample): gas n, sum v_z, v^2, v_z^2, v^4, v^2 v_z;
#: intruders n0, sum v0_z, v0^2.
PROFILE = scalars("n", "vz", "v2", "vz2", "v4", "v2vz", "n0", "v0z", "v02")


def particle_row(d: int) -> Layout:
    """A slab particle (gas or intruder): velocity, then z."""
    return Layout((("v", d), ("z", 1)))


def template_names(d: int) -> dict[str, Layout]:
    """The layouts under the template letters, which mean the same in every kernel: P the
    parameters, C the per-unit carried state (here the cells), N the integer counters, G/I
    the gas/intruder rows; the slab adds T (tallies per plane) and F (profile sums)."""
    return {"C": CELL, "T": TALLY, "N": COUNTS, "P": PARAMS, "F": PROFILE,
            "G": particle_row(d), "I": particle_row(d)}
