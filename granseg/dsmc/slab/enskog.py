"""Spatial Enskog collisions in the slab (Enskog simulation Monte Carlo, Montanero & Santos).

A slab scene asks for them with ``effects.dense = true`` and ``system.phi > 0`` (phi is the
solid fraction at the mean density n_ref); the kernel fragment is
``templates/enskog_collide.j2``. This module holds the Python side: the diameters as
lengths of the slab's units, the candidate constants, and the contact values per cell.

Units (as in the dilute slab): lengths in ell = 1/(n_ref sigma^(d-1)), so the rates keep the
dilute form (n sigma^(d-1) = n/n_ref) and lambda_ref = ell/(sqrt(2) B_d); in these units the
gas diameter is sigma = n_ref sigma^d = phi 2^d Gamma(d/2 + 1)/pi^(d/2) (6 phi/pi for
spheres, 4 phi/pi for disks), the intruder-gas distance sigma12 = sigma (1 + omega)/2.

Contact values: chi (7.2) and chi0 (7.3) of the cell's *time-averaged* density (an
exponential moving average of the snapshots over CHI_WINDOW), from the generated closures
the theory uses (granseg.gas_transport.closures). Time-averaged, not instantaneous:
the Enskog chi is a functional of the one-particle density, i.e. of an ensemble average,
which the time average estimates; an instantaneous cell (~100 particles) fluctuates by ~10 %
and, chi being convex in the density, would bias the rate upward.

Where chi0 is read: at z_i + c0 sigma12 e_z, c0 = ``enskog.contact0`` (default 1/2, the
midpoint of the two centres). For a tracer, the equilibrium force this gives on the
intruder is consistent with the chemical potential (7.4) of the theory only at
c0 = c0*(phi, omega) (``contact0_consistent``; 1/2 for omega = 1, ~0.7 at omega = 2,
~0.79 at omega = 3): see docs/DSMC.md, "Enskog slab".
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from ...gas_transport import closures, contact_coupling, contact_distance, enskog_conductivity
from ..units import full_solid_angle, reduced_diameter
from .layout import CELL, PARAMS


#: Time constant (1/nu) of the moving average of the cell densities that chi is read at.
CHI_WINDOW = 5.0


#: Cap of the cell solid fraction the closures are evaluated at (transients only: a cell
#: this dense is far outside any scene's state).
PHI_CAP = 0.6


#: Allowed values of enskog.contact0 besides a number in [0, 1].
CONTACT_CONSISTENT = "consistent"


def contact_values(d: int, phi: np.ndarray, omega: float) -> tuple[np.ndarray, np.ndarray]:
    """chi (7.2), chi0 (7.3) at the solid fractions phi (capped at PHI_CAP), from the
    generated closures."""
    ph = np.clip(np.asarray(phi, float), 0.0, PHI_CAP)
    chi = np.empty_like(ph)
    chi0 = np.empty_like(ph)
    for k, x in enumerate(ph):
        cl = closures(d, x, omega)
        chi[k], chi0[k] = cl.chi, cl.chi0
    return chi, chi0


def contact0_consistent(d: int, phi: float, omega: float) -> float:
    """The fraction c0 of sigma12 at which chi0 must be read for the equilibrium force on a
    tracer to be the gradient of its excess chemical potential (7.4).

    Gradient expansion of the intruder-gas loss term at uniform T: the force per intruder is
    -T n sigma12^(d-1) (Omega_d/d) [sigma12 chi0 grad ln n + c0 sigma12 grad chi0], i.e.
    -T grad(mu0/T) requires phi d(mu0/T)/dphi = K (chi0 + c0 phi dchi0/dphi) with
    K = Omega_d sigma12^d n/d = 2^d phi ((1 + omega)/2)^d. (For omega = 1 this gives c0 = 1/2,
    the one-component Enskog result.)"""
    if d != 3:
        raise ValueError(f"enskog.contact0 = {CONTACT_CONSISTENT!r} needs system.d = 3 "
                         "(the closures give the chemical potential (7.4) for spheres only)")
    cl = closures(d, phi, omega)
    K = contact_coupling(d, phi, omega)
    return float((cl.dmu0 / K - cl.chi0) / (phi * cl.dchi0))


def conductivity_ratio(phi_ref: float, pr: dict[str, np.ndarray], bulk: np.ndarray,
                       planes: np.ndarray, dz: float) -> float:
    """Measured over Enskog conductivity in a steady elastic Fourier flow (check 3).

    The flux q (the mean over the bulk planes of the energy crossing them, collisional
    transfer included) is uniform, so integrating -q = r kappa_E(phi(z)) sqrt(T) dT/dz over
    the bulk cells gives r = -q (z_last - z_first) / sum_i kappa_E(phi_{i+1/2})
    (2/3) (T_{i+1}^(3/2) - T_i^(3/2)), phi_{i+1/2} at the mean density of the two cells
    (phi_ref n/n_ref): the local phi and chi enter, not the slab's mean."""
    idx = np.flatnonzero(bulk)
    n, T = pr["n"][idx], pr["T"][idx]
    kap = enskog_conductivity(phi_ref * 0.5 * (n[1:] + n[:-1]))
    drive = float(np.sum(kap * (2.0 / 3.0) * np.diff(T ** 1.5)))
    return float(-pr["q_planes"][planes].mean() * (idx[-1] - idx[0]) * dz / drive)


def configure(p: np.ndarray, scene: Any, vcell: float) -> None:
    """Fill the Enskog slots of the kernel parameters p (and replace the candidate constants:
    e is drawn on the whole sphere, so the factor is Omega_d, not B_d).

    Gas-gas: 1/2 Omega_d dt/V_c per (particle of c) x (gas of the partner cell majorant)
    x chi_max x g_max (1/2: a pair is sought from both ends); intruder-gas: Omega_d
    ((1 + omega)/2)^(d-1) dt/V_c x ... x chi0_max x g0_max."""
    sy = scene.system()
    d, phi, om = int(sy["d"]), float(sy["phi"]), float(sy["omega"])
    sig = reduced_diameter(d, phi)
    Od = full_solid_angle(d)
    dt = scene["budget"]["dt"]
    p[PARAMS.cgg] = 0.5 * Od * dt / vcell
    p[PARAMS.cig] = Od * contact_distance(om) ** (d - 1) * dt / vcell
    p[PARAMS.sigma] = sig
    p[PARAMS.sigma12] = contact_distance(om) * sig
    c0 = scene.spec.get("enskog", {}).get("contact0", 0.5)
    p[PARAMS.contact0] = contact0_consistent(d, phi, om) if c0 == CONTACT_CONSISTENT \
        else float(c0)


def start(st: dict[str, np.ndarray], n_rel: np.ndarray, scene: Any) -> None:
    """Initial moving-average density (relative to n_ref) and the contact values from it."""
    st["enskog_n"] = np.asarray(n_rel, float).copy()
    _tabulate(st, scene)


def _tabulate(st: dict[str, np.ndarray], scene: Any) -> None:
    sy = scene.system()
    chi, chi0 = contact_values(int(sy["d"]), sy["phi"] * st["enskog_n"], sy["omega"])
    st["cells"][:, CELL.chi] = chi
    st["cells"][:, CELL.chi0] = chi0


def update(st: dict[str, np.ndarray], n_snapshot: np.ndarray, vcell: float, tblock: float,
           scene: Any) -> None:
    """Fold one snapshot's cell counts (n_snapshot particles per cell) into the moving
    average of the density and re-tabulate chi, chi0."""
    w = 1.0 - math.exp(-tblock / CHI_WINDOW)
    st["enskog_n"] += w * (n_snapshot / vcell - st["enskog_n"])
    _tabulate(st, scene)
