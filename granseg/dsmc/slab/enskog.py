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

Where chi0 is read: at z_i + c sigma12 e_z, c the fraction of sigma12 from the intruder's
centre in the intruder's cell (cell column CELL.contact), by the scene's kinetic equation
(sections.kinetic_equation): "revised" (default) c = c*(phi, omega) at the cell's
time-averaged density, the generated consistent_contact (granseg.gas_transport), for which
the tracer's equilibrium force is the gradient of its excess chemical potential (7.4);
"standard" c = 1/2 (the midpoint of the centres); or a fixed enskog.contact0. To first order
in the gradients the force is -T X(c) grad ln n with X(c) = K (chi0 + c phi dchi0/dphi),
X(c*) = phi d(mu0/T)/dphi: see docs/DSMC.md, "Enskog slab", and docs/THEORY.md section 6.
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from ...gas_transport import closures, consistent_contact, contact_distance, enskog_conductivity
from ..units import full_solid_angle, reduced_diameter
from .layout import CELL, PARAMS
from .sections import kinetic_equation


#: Time constant (1/nu) of the moving average of the cell densities that chi is read at.
CHI_WINDOW = 5.0


#: Cap of the cell solid fraction the closures are evaluated at (transients only: a cell
#: this dense is far outside any scene's state).
PHI_CAP = 0.6


#: Floor of the cell solid fraction at which c* is evaluated (c* is smooth down to phi -> 0,
#: where its formula is 0/0; an empty cell in a transient only).
PHI_FLOOR = 1e-6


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
    """c*(phi, omega): the fraction of sigma12 at which chi0 must be read for the tracer's
    equilibrium force to be the gradient of its excess chemical potential (7.4), i.e. the
    revised Enskog equation (granseg.gas_transport.consistent_contact; 1/2 for omega = 1)."""
    return consistent_contact(d, phi, omega)


def contact_fractions(scene: Any, phi: np.ndarray) -> np.ndarray:
    """The fraction c of sigma12 at which an intruder of each cell reads chi0, at the cells'
    solid fractions phi: c*(phi, omega) per cell for the revised equation, else the constant
    of the rule (1/2 for the standard equation, or enskog.contact0)."""
    sy = scene.system()
    eq = kinetic_equation(scene.spec)
    c0 = scene.spec.get("enskog", {}).get("contact0")
    if c0 is not None or eq == "standard":
        return np.full(np.shape(phi), 0.5 if c0 is None else float(c0))
    ph = np.clip(np.asarray(phi, float), PHI_FLOOR, PHI_CAP)
    return np.array([consistent_contact(int(sy["d"]), x, sy["omega"]) for x in ph])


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


def chunk_count(scene: Any, ncell: int, L: float) -> int:
    """How many chunks of cells the chunked sampler cuts the slab into: each at least
    2 reach + 1 cells wide (reach: the cells a partner or a contact point can lie away,
    sigma12 and sigma in cells, the contact fraction being <= 1), so that the chunks of one
    colour never touch the same rows or planes; an even number (needed in the periodic box,
    where chunks 0 and C - 1 are neighbours, and the two colours then hold as many chunks:
    no idle thread on an even thread count). A function of the scene only: the numbers do
    not depend on the thread count."""
    sy = scene.system()
    sig = reduced_diameter(int(sy["d"]), float(sy["phi"]))
    reach = int(max(sig, contact_distance(float(sy["omega"])) * sig) * ncell / L) + 1
    nch = max(1, ncell // (2 * reach + 1))
    if nch % 2:
        nch = max(1, nch - 1)
    return nch


def start(st: dict[str, np.ndarray], n_rel: np.ndarray, scene: Any) -> None:
    """Initial moving-average density (relative to n_ref) and the contact values (and
    contact fractions) from it."""
    st["enskog_n"] = np.asarray(n_rel, float).copy()
    _tabulate(st, scene)


def _tabulate(st: dict[str, np.ndarray], scene: Any) -> None:
    sy = scene.system()
    phi = sy["phi"] * st["enskog_n"]
    chi, chi0 = contact_values(int(sy["d"]), phi, sy["omega"])
    st["cells"][:, CELL.chi] = chi
    st["cells"][:, CELL.chi0] = chi0
    st["cells"][:, CELL.contact] = contact_fractions(scene, phi)


def update(st: dict[str, np.ndarray], n_snapshot: np.ndarray, vcell: float, tblock: float,
           scene: Any) -> None:
    """Fold one snapshot's cell counts (n_snapshot particles per cell) into the moving
    average of the density and re-tabulate chi, chi0 and the contact fractions."""
    w = 1.0 - math.exp(-tblock / CHI_WINDOW)
    st["enskog_n"] += w * (n_snapshot / vcell - st["enskog_n"])
    _tabulate(st, scene)
