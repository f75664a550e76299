"""What a slab (or periodic-z) scene implies before the first step: constants, initial state.

Units (docs/DSMC.md, "Slab"): m = sigma = 1, mean number density n_ref = 1, so the mean free
path of the mean density is lambda_ref = 1/(sqrt(2) B_d); times in 1/nu at (n, T) = (1, 1/2).
The cross-section A of the slab is fixed by n_ref: A = N/L, a cell's volume A dz.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...gas_transport import contact_distance, mass_ratio
from ...reference_state import reference_state
from ..rng import rng_state, streams
from ..scene import Scene
from ..units import GMAX_SIGMAS, T_TARGET, solid_angle_factor
from . import enskog
from .heating import heating_factor
from .layout import CELL, COUNTS, PARAMS, PROFILE, TALLY
from .sections import gas_force
from .spec import SlabSpec


@dataclass(frozen=True)
class SlabSetup:
    """The numbers a slab scene implies."""

    d: int
    M: float
    ncell: int
    L: float
    dz: float
    area: float
    lam_ref: float
    params: np.ndarray
    steps_per_block: int
    n_equil: int
    n_prod: int
    zeta_star: float  # (n5) of the reference state
    gamma_ref: float  # (n4.1)
    phi: float = 0.0  # solid fraction at n_ref (> 0: spatial Enskog collisions)
    vcell: float = 1.0  # a cell's volume (n_ref = 1)


def setup(scene: Scene) -> SlabSetup:
    """Constants of a single-point slab scene."""
    sy, b, geo, w = scene.system(), scene["budget"], scene["geometry"], scene["walls"]
    d, M, om = int(sy["d"]), sy["M"], sy["omega"]
    dense = scene.dense
    phi = float(sy["phi"]) if dense else 0.0
    ref = reference_state(d, M, om, phi, sy["alpha"], sy["alpha0"])
    Bd = solid_angle_factor(d)
    lam = 1.0 / (math.sqrt(2.0) * Bd)
    L = geo["length"] * lam
    ncell = geo["cells"]
    dz = L / ncell
    N = b["particles"]
    area = N / L  # n_ref = 1
    vcell = area * dz
    dt = b["dt"]
    sigma12 = contact_distance(om)
    p = np.zeros(PARAMS.width)
    p[PARAMS.dt] = dt
    p[PARAMS.L] = L
    p[PARAMS.cgg] = 0.5 * Bd * dt / vcell
    p[PARAMS.cig] = Bd * sigma12 ** (d - 1) * dt / vcell
    p[PARAMS.alpha] = sy["alpha"]
    p[PARAMS.alpha0] = sy["alpha0"]
    p[PARAMS.mu] = mass_ratio(M)
    p[PARAMS.M] = M
    p[PARAMS.T_bottom] = w["T_bottom"]
    p[PARAMS.T_top] = w["T_top"]
    p[PARAMS.g] = scene["field"]["g"]
    p[PARAMS.gas_sine] = gas_force(scene.spec)
    if dense:
        enskog.configure(p, scene, vcell)
    spb = max(1, round(b["sample_every"] / dt))
    se = spb * dt
    return SlabSetup(d=d, M=M, ncell=ncell, L=L, dz=dz, area=area, lam_ref=lam, params=p,
                     steps_per_block=spb, n_equil=round(b["equilibration"] / se),
                     n_prod=max(b["batches"], round(b["duration"] / se)),
                     zeta_star=ref.zeta_star, gamma_ref=ref.gamma, phi=phi, vcell=vcell)


def _initial_profile(scene: Scene, su: SlabSetup) -> tuple[np.ndarray, np.ndarray]:
    """Cell centres' T and relative density of the starting state: T of the elastic
    walls' conduction profile and n T uniform (periodic: T = 1/2, n uniform)."""
    zc = (np.arange(su.ncell) + 0.5) * su.dz
    if scene.geometry == "periodic":
        return np.full(su.ncell, T_TARGET), np.ones(su.ncell)
    w = scene["walls"]
    # conduction with kappa ~ sqrt(T) and a uniform flux: T^(3/2) linear in z
    tb, tt = w["T_bottom"] ** 1.5, w["T_top"] ** 1.5
    T = (tb + (tt - tb) * zc / su.L) ** (2.0 / 3.0)
    n = 1.0 / T
    return T, n / n.mean()


def initial_state(scene: Scene, su: SlabSetup, spec: SlabSpec) -> dict[str, np.ndarray]:
    """Particles placed by the starting profile (_initial_profile), Maxwellian per cell; the
    cells' majorants, the thermostat at (n5), empty tallies and batch accumulators."""
    b = scene["budget"]
    d, N = su.d, b["particles"]
    N0 = b["intruders"] if spec.intruders else 0
    gen = np.random.default_rng(b["seed"])
    Tc, nc = _initial_profile(scene, su)
    cdf = np.concatenate([[0.0], np.cumsum(nc)])
    cdf /= cdf[-1]

    def place(n: int, m: float, tfac: float) -> np.ndarray:
        u = gen.random(n)
        c = np.clip(np.searchsorted(cdf, u, side="right") - 1, 0, su.ncell - 1)
        z = (c + gen.random(n)) * su.dz
        rows = np.empty((n, d + 1))
        rows[:, :d] = gen.standard_normal((n, d)) * np.sqrt(tfac * Tc[c] / m)[:, None]
        rows[:, d] = z
        return rows

    gas = place(N, 1.0, 1.0)
    intr = place(N0, su.M, su.gamma_ref)
    cells = np.zeros((su.ncell, CELL.width))
    cells[:, CELL.gmax] = GMAX_SIGMAS * np.sqrt(2.0 * Tc)
    cells[:, CELL.gmax0] = GMAX_SIGMAS * np.sqrt(Tc * (1.0 + su.gamma_ref / su.M))
    if spec.thermostat:  # start from (n5) at the initial profile; see _update_thermostat
        cells[:, CELL.xi2] = _xi2_n5(su, nc, Tc) * heating_factor(
            scene.spec, (np.arange(su.ncell) + 0.5) * su.dz, su.L)
    nb = b["batches"]
    st = {
        "gas": gas, "intr": intr, "rng": rng_state(b["seed"]), "cells": cells,
        "tally": np.zeros((su.ncell + 1, TALLY.width)),
        "counts": np.zeros(COUNTS.width, np.int64),
        "step": np.int64(0), "block": np.int64(0),
        # production accumulators per batch: snapshot sums, tally increments, samples, time
        "acc_prof": np.zeros((nb, su.ncell, PROFILE.width)),
        "acc_tally": np.zeros((nb, su.ncell + 1, TALLY.width)),
        "acc_n": np.zeros((nb, 2)),  # [samples, time]
        # the thermostat's measuring window: energy loss, density samples, samples, time
        "win_loss": np.zeros(su.ncell), "win_n": np.zeros(su.ncell), "win": np.zeros(2),
    }
    if spec.chunked:  # row 0: the walls' stream, row k + 1: chunk k's
        st["rng"] = streams(b["seed"], 1 + enskog.chunk_count(scene, su.ncell, su.L))
    if spec.enskog:
        enskog.start(st, nc, scene)
    return st


def _xi2_n5(su: SlabSetup, n: np.ndarray, T: np.ndarray) -> np.ndarray:
    """xi^2 = zeta T/m with zeta = zeta*(n5) nu, nu = n sigma^(d-1) sqrt(2T/m)."""
    return su.zeta_star * n * np.sqrt(2.0 * T) * T


def work_arrays(su: SlabSetup, st: dict[str, np.ndarray]) -> tuple[tuple[np.ndarray, ...], ...]:
    """Scratch arrays of the kernel: (cell index, cell offsets) per species, row buffers."""
    N, N0 = st["gas"].shape[0], st["intr"].shape[0]
    i = np.int64
    return ((np.zeros(N, i), np.zeros(su.ncell + 1, i), np.zeros(N0, i),
             np.zeros(su.ncell + 1, i)), (np.empty_like(st["gas"]), np.empty_like(st["intr"])))
