"""The intruder flux as an observable ([flux], heated periodic box): D0*, the combination
K = -(D0* + D*) d ln n/d ln T - ... that drives the tracers, and Lambda, without waiting for
the intruder profile's slowest mode.

Reduced form of the tracer's mass flux (docs/DSMC.md, "Units and reductions"; D0* =
(m0^2 nu/rho T) D0, D* = (m0 nu/n0 T) D, D^T* = (rho nu/n0 T) D^T, nu = n sigma^(d-1)
sqrt(2T/m)): j0 = m0 n0 u0 = -(T/nu)[D0* grad n0 + n0 D* grad ln n + n0 D^T* grad ln T], so

    y = m0 nu u0/T = -D0* grad ln x0 - (D0* + D*) grad ln n - D^T* grad ln T,   x0 = n0/n.

In production the intruders restart every reset_every (at gas particles' places, their
velocities scaled to T0 = gamma T), alternately with x0 uniform (lambda0 = 0) and x0 ~
T^(-tilt) (lambda0 = tilt), i.e. grad ln x0 = -lambda0 grad ln T. Over each window after
`skip` (the velocity relaxation, a few 1/nu_D) the mean intruder velocity per cell is
projected on grad ln T: s(lambda0) = D0* lambda0 - K, K = (D0* + D*) r + D^T* with r =
d ln n/d ln T of the box (-1 when the pressure is uniform and ideal). Hence D0* = (s1 -
s0)/tilt, K = -s0 and Lambda = K/D0* = -tilt s0/(s1 - s0): the lambda0 at which the flux
vanishes, which is (1) at the steady state.

While a window runs, grad ln x0 relaxes toward -Lambda grad ln T with the profile's slowest
mode tau (slow_modes.intruder_mode_time, periodic): both slopes carry the same factor
c = <exp(-t/tau)> over the window, so Lambda is unbiased at linear order and D0*, K are
divided by c (reported as window_factor; keep reset_every << tau so that c is near 1).
Errors: delete-one-batch jackknife over the production batches (each a whole number of
reset pairs, ideally), correlated-series error with two reset intervals as floor.
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..statistics import correlated_mean_error
from .layout import PROFILE
from .setup import SlabSetup
from .thermostat import reposition_intruders

#: accumulated columns per cell: gas count, intruder count, intruder sum of v_z
COLUMNS = 3


def start(batches: int, ncell: int) -> dict[str, np.ndarray]:
    """Empty flux accumulators: per batch, per reset kind (0: x0 uniform, 1: tilted)."""
    return {"acc_flux": np.zeros((batches, 2, ncell, COLUMNS)),
            "acc_flux_n": np.zeros((batches, 2))}


def _blocks(sc, su: SlabSetup) -> tuple[int, int]:
    se = su.steps_per_block * su.params[0]
    f = sc["flux"]
    R = max(2, round(f["reset_every"] / se))
    return R, min(R - 1, round(f["skip"] / se))


def record(sc, su: SlabSetup, st: dict[str, np.ndarray], blk: int, prof: np.ndarray) -> None:
    """After block blk (sampled into prof): accumulate the window's flux sample (production,
    past the skip) and restart the intruders when the next block opens a window."""
    if "acc_flux" not in st:  # created at the run's first block (setup stays flux-free)
        st.update(start(sc["budget"]["batches"], su.ncell))
    R, skip = _blocks(sc, su)
    if blk >= su.n_equil:
        ph = blk - su.n_equil
        if ph % R >= skip:
            k = ph * sc["budget"]["batches"] // su.n_prod
            kind = (ph // R) % 2
            F = PROFILE
            st["acc_flux"][k, kind] += prof[:, [F.n, F.n0, F.v0z]]
            st["acc_flux_n"][k, kind] += 1.0
    nxt = blk + 1 - su.n_equil
    if nxt >= 0 and nxt % R == 0 and blk + 1 < su.n_equil + su.n_prod:
        r = nxt // R
        tilt = sc["flux"]["tilt"] if r % 2 else 0.0
        # x0 ~ T^(-tilt) with T of the production so far (window 0 is always uniform)
        pooled = st["acc_prof"].sum(0) if tilt else prof
        weight = None if tilt else np.ones(su.ncell)
        reposition_intruders(st, su, sc["budget"]["seed"] * 1_000_003 + r + 2, pooled,
                             tilt, weight)


def _grad(f: np.ndarray, dz: float) -> np.ndarray:
    """Periodic central difference."""
    return (np.roll(f, -1) - np.roll(f, 1)) / (2.0 * dz)


def _slopes(acc: np.ndarray, n: np.ndarray, T: np.ndarray, su: SlabSetup) -> np.ndarray:
    """s(lambda0) of both reset kinds: the weighted projection of y = M nu u0/T on grad ln T
    (weights: the intruder samples of each cell)."""
    g = _grad(np.log(T), su.dz)
    nu = n * np.sqrt(2.0 * T)
    out = np.empty(2)
    for kind in range(2):
        N0, S = acc[kind, :, 1], acc[kind, :, 2]
        ok = N0 > 0
        y = su.M * nu[ok] * (S[ok] / N0[ok]) / T[ok]
        out[kind] = np.sum(N0[ok] * y * g[ok]) / np.sum(N0[ok] * g[ok] ** 2)
    return out


def _estimates(s: np.ndarray, tilt: float, c: float) -> np.ndarray:
    """(Lambda, D0*, K) from the two slopes; c: the window factor."""
    d0 = (s[1] - s[0]) / tilt
    return np.array([-s[0] / d0, d0 / c, -s[0] / c])


def window_factor(tau: float, skip: float, reset_every: float) -> float:
    """<exp(-t/tau)> over t in [skip, reset_every]."""
    if not np.isfinite(tau) or tau <= 0:
        return 1.0
    w = reset_every - skip
    return tau / w * (math.exp(-skip / tau) - math.exp(-reset_every / tau))


def measure(res: Any, st: dict[str, np.ndarray], pooled: dict[str, np.ndarray],
            su: SlabSetup, sc) -> None:
    """Fill res.flux_* from the windows' accumulators (batches that hold both kinds)."""
    if "acc_flux" not in st:
        return
    acc, cnt = st["acc_flux"], st["acc_flux_n"]
    used = np.all(cnt > 0, axis=1)
    if used.sum() < 2:
        return
    acc = acc[used] / cnt[used][:, :, None, None]
    n, T = np.asarray(pooled["n"]), np.asarray(pooled["T"])
    f = sc["flux"]
    c = window_factor(res.Lambda_tau_mode, f["skip"], f["reset_every"])
    tilt = float(f["tilt"])
    full = _estimates(_slopes(acc.mean(0), n, T, su), tilt, c)
    k = acc.shape[0]
    tot = acc.sum(0)
    loo = np.array([_estimates(_slopes((tot - acc[i]) / (k - 1), n, T, su), tilt, c)
                    for i in range(k)])
    pv = k * full - (k - 1) * loo
    an = st["acc_n"]
    tb = float(an[an[:, 0] > 0, 1].mean())  # batch length (1/nu)
    floor = 2.0 * f["reset_every"] / tb
    errs = [correlated_mean_error(pv[:, j], floor) for j in range(3)]
    res.flux_Lambda, res.flux_D0, res.flux_K = (float(x) for x in full)
    res.flux_Lambda_err, res.flux_D0_err, res.flux_K_err = (float(e.error) for e in errs)
    res.flux_blocks = float(errs[0].blocks)
    res.flux_error_flag = errs[0].flag
    res.flux_window_factor = float(c)
    lnT, lnn = np.log(T), np.log(n)
    res.flux_r = float(np.polyfit(lnT - lnT.mean(), lnn, 1)[0])
