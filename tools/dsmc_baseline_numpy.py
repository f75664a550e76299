"""A straightforward vectorized-NumPy DSMC of the same scene, as the benchmark's baseline.

Per time step, exactly the paper's scheme: Gaussian kicks of variance xi^2 dt for every
particle of both species, streaming of the intruders' positions (if D0 is observed), then
gas-gas and intruder-gas collisions with the same majorant-frequency (NTC) selection as
the kernel, all candidates of a step processed as arrays (np.add.at for the updates; the
rare repeated particle within one step is treated as simultaneous, which the sequential
kernel does not do). Same units, parameters and initial state as granseg.dsmc.
"""
from __future__ import annotations

import math
import time

import numpy as np

from granseg.dsmc.homogeneous.layout import CARRY, PARAMS
from granseg.dsmc.homogeneous.spec import spec_for
from granseg.dsmc.scene import load_scene
from granseg.dsmc.homogeneous.setup import initial_state, setup, velocities


def _directions(rng: np.random.Generator, gvec: np.ndarray, gn: np.ndarray) -> np.ndarray:
    """(sigma.g) sigma with sigma ~ Theta(sigma.g)(sigma.g), for an array of g."""
    d = gvec.shape[1]
    if d == 3:
        e = rng.standard_normal(gvec.shape)
        e /= np.linalg.norm(e, axis=1)[:, None]
        return 0.5 * (gvec - gn[:, None] * e)
    s = rng.uniform(-1.0, 1.0, gn.size)
    c = np.sqrt(1.0 - s * s)
    return (c[:, None] * np.stack([c * gvec[:, 0] - s * gvec[:, 1],
                                   c * gvec[:, 1] + s * gvec[:, 0]], axis=1))


def run(scene, n_steps: int, seed: int = 0) -> tuple[int, float]:
    """Advance the scene n_steps; returns (collisions, CPU seconds)."""
    sc = load_scene(scene)
    su, spec = setup(sc), spec_for(sc)
    st = initial_state(sc, su)
    d = su.d
    v, v0 = (x.copy() for x in velocities(st, d))
    r0 = np.zeros_like(v0)
    dt, s2, cgg, cig, alpha, alpha0, mu, chi, chi0 = (su.params[getattr(PARAMS, k)] for k in (
        "dt", "s2", "cgg", "cig", "alpha", "alpha0", "mu", "chi", "chi0"))
    if not spec.dense:
        chi = chi0 = 1.0
    gmax, gmax0 = st["carry"][0, CARRY.gmax], st["carry"][0, CARRY.gmax0]
    rem_gg = rem_ig = 0.0
    sd = math.sqrt(s2)
    rng = np.random.default_rng(seed)
    N, N0 = v.shape[0], v0.shape[0]
    cgg, cig = cgg * N, cig * N0  # candidates per step and unit majorant (one group)
    coll = 0
    t0 = time.process_time()
    for _ in range(n_steps):
        if spec.thermostat:
            v += sd * rng.standard_normal(v.shape)
            if N0:
                v0 += sd * rng.standard_normal(v0.shape)
        if spec.positions:
            r0 += v0 * dt
        rem_gg += cgg * chi * gmax
        nc = int(rem_gg)
        rem_gg -= nc
        if nc:
            i = rng.integers(0, N, nc)
            j = rng.integers(0, N - 1, nc)
            j += j >= i
            g = v[i] - v[j]
            gn = np.linalg.norm(g, axis=1)
            gmax = max(gmax, gn.max())
            acc = gn > gmax * rng.random(nc)
            if acc.any():
                imp = 0.5 * (1 + alpha) * _directions(rng, g[acc], gn[acc])
                np.add.at(v, i[acc], -imp)
                np.add.at(v, j[acc], imp)
                coll += int(acc.sum())
        if N0:
            rem_ig += cig * chi0 * gmax0
            nc = int(rem_ig)
            rem_ig -= nc
            if nc:
                i = rng.integers(0, N0, nc)
                j = rng.integers(0, N, nc)
                g = v0[i] - v[j]
                gn = np.linalg.norm(g, axis=1)
                gmax0 = max(gmax0, gn.max())
                acc = gn > gmax0 * rng.random(nc)
                if acc.any():
                    np.add.at(v0, i[acc], -mu * (1 + alpha0) * _directions(rng, g[acc], gn[acc]))
                    coll += int(acc.sum())
    return coll, time.process_time() - t0


if __name__ == "__main__":
    c, s = run("mu2", 200)
    print(f"{c} collisions in {s:.2f} s: {c / s:.3g} collisions/s")
