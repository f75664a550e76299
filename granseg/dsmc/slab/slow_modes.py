"""The slowest relaxation mode of the intruder profile: the floor of Lambda's correlation time."""
from __future__ import annotations

import math

import numpy as np
import scipy.linalg

from ... import coefficients
from .setup import SlabSetup

#: Sonine order of the D0* in the mode time: an estimate of a time scale, not a comparison
#: with the theory (second Sonine: within a few % of the converged D0* in the shipped slabs).
MODE_TIME_ORDER = 2


def intruder_mode_time(pr, sy, su: SlabSetup, periodic: bool = False) -> float:
    """Slowest relaxation time (1/nu) of the intruder density profile between the walls
    (periodic: in the periodic box, the last cell coupled to the first).

    The tracers diffuse in the measured steady state: dn0/dt = d/dz[D n0_eq d/dz(n0/n0_eq)]
    with zero flux at the walls, n0_eq the measured mean profile (wall layers included) and
    D = D_self = D0* T/(m0 nu) at each cell (E4), nu = n sigma^(d-1) sqrt(2T/m), D0* of the
    theory (second Sonine) at the cell's solid fraction. The time is the inverse of the
    smallest nonzero eigenvalue of that operator on the cells. It bounds the correlation
    time of anything read from the profile (a sum of decaying modes), and is what a
    profile-based error needs when the batches are shorter (F18): L^2/(pi^2 D) for a flat
    profile; at phi = 0.2 the intruders pile up at the walls and it is ~4x that (F24)."""
    n, T = np.asarray(pr["n"], float), np.asarray(pr["T"], float)
    n0 = np.asarray(pr["n0"], float)
    if not (np.all(np.isfinite(n)) and np.all(np.isfinite(T)) and np.all(n > 0)):
        return math.nan
    phis = su.phi * n
    nodes = np.linspace(phis.min(), phis.max(), 7) if su.phi > 0 else np.zeros(1)
    d0 = np.array([float(coefficients(d=su.d, M=su.M, omega=sy["omega"], phi=float(ph),
                                      alpha=sy["alpha"], alpha0=sy["alpha0"], order=MODE_TIME_ORDER).D0_star)
                   for ph in nodes])
    D = np.interp(phis, nodes, d0) * T / (su.M * n * np.sqrt(2.0 * T))
    w = np.clip(np.where(np.isfinite(n0), n0, 0.0), 1e-3 * np.nanmax(n0), None)
    w = w / w.mean()
    c = 0.5 * (D[1:] + D[:-1]) * np.sqrt(w[1:] * w[:-1]) / su.dz ** 2
    A = np.diag(np.concatenate([c, [0.0]]) + np.concatenate([[0.0], c]))
    A -= np.diag(c, 1) + np.diag(c, -1)
    if periodic:
        cw = 0.5 * (D[0] + D[-1]) * math.sqrt(w[0] * w[-1]) / su.dz ** 2
        A[0, 0] += cw
        A[-1, -1] += cw
        A[0, -1] -= cw
        A[-1, 0] -= cw
    ev = scipy.linalg.eigh(A, np.diag(w), eigvals_only=True, subset_by_index=[1, 1])
    return float(1.0 / ev[0])
