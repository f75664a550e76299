"""What the slab does to its particles besides the kernel: the local thermostat's strength,
the periodic box's drift removal, and the intruders' repositioning half-way through the
equilibration."""
from __future__ import annotations

import math

import numpy as np

from ..scene import Scene
from .layout import CELL, PROFILE
from .setup import SlabSetup


def update_thermostat(scene: Scene, su: SlabSetup, st, blk: int, loss: np.ndarray,
                       nsum: np.ndarray, tblock: float) -> None:
    """Local energy balance (slab, equilibration only): xi^2(z) = 2 P(z)/(d N(z) m) from the
    *measured* collisional loss P of each cell over the current window, so that heating
    equals cooling cell by cell and the steady heat flux is uniform. The window restarts at
    1/4 and 1/2 of the equilibration (forgetting the transient); xi^2 is frozen in
    production. The periodic box keeps xi^2 = zeta*(n5) nu T at n = 1, T = 1/2, as the
    homogeneous DSMC does (there the local balance would leave T free to wander)."""
    if scene.geometry != "slab":
        return
    if blk in (su.n_equil // 4, su.n_equil // 2):
        st["win_loss"][:] = 0.0
        st["win_n"][:] = 0.0
        st["win"][:] = 0.0
    st["win_loss"] += loss
    st["win_n"] += nsum
    st["win"] += (1.0, tblock)
    nbar = st["win_n"] / st["win"][0]
    ok = nbar > 0.5
    xi2 = st["cells"][:, CELL.xi2]
    xi2[ok] = 2.0 * st["win_loss"][ok] / st["win"][1] / (su.d * nbar[ok])


def remove_drift(st, d: int) -> None:
    """Periodic box with thermostat: the kicks do not conserve momentum, so the gas mean
    velocity u random-walks (Var u = xi^2 t/N) and would read as heat; subtract it from both
    species (a Galilean shift: relative velocities, hence collisions, unchanged), as the
    homogeneous DSMC does. Between walls the walls hold the frame and nothing is removed."""
    u = st["gas"][:, :d].mean(axis=0)
    st["gas"][:, :d] -= u
    st["intr"][:, :d] -= u


def reposition_intruders(st, su: SlabSetup, seed: int, prof: np.ndarray,
                          lam0: float, cell_weight: np.ndarray | None = None) -> None:
    """Half-way through the equilibration, put every intruder at the place of a gas
    particle (velocity: that particle's, scaled to T0 = gamma T), drawn with weight
    T(z)^(-lam0) (T of the current snapshot's cell), so that n0 ~ n T^(-lam0). The gas
    relaxes to its steady profile by sound and conduction, the tracers only by diffusion,
    over ~L^2/(pi^2 D) (~50-150/nu for heavy intruders in the shipped slab): starting them
    from the relaxed gas profile tilted by a guess lam0 of Lambda leaves only the error of
    the guess to relax. Whether it has relaxed is tested on the production run (the
    Lambda of its first and last thirds, see _fit_lambda)."""
    d = su.d
    gen = np.random.default_rng([seed, 1])
    F = PROFILE
    with np.errstate(invalid="ignore", divide="ignore"):
        Tc = (prof[:, F.v2] - prof[:, F.vz] ** 2 / prof[:, F.n]) / (d * prof[:, F.n])
    Tc = np.where(np.isfinite(Tc) & (Tc > 0), Tc, np.nanmean(Tc[Tc > 0]))
    cell = np.minimum((st["gas"][:, d] / su.dz).astype(np.int64), su.ncell - 1)
    w = Tc[cell] ** (-lam0) if cell_weight is None else cell_weight[cell]
    pick = gen.choice(st["gas"].shape[0], st["intr"].shape[0], p=w / w.sum())
    st["intr"][:, d] = st["gas"][pick, d]
    st["intr"][:, :d] = st["gas"][pick, :d] * math.sqrt(su.gamma_ref / su.M)
