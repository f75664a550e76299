"""The error of a correlated mean (statistics.correlated_mean_error) against series whose
variance of the mean is known exactly, and the slab's slowest-mode time against its
analytic limits. Synthetic Gaussian series only (no DSMC): ~3 CPU-s."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.signal import lfilter

from granseg.dsmc.statistics import MIN_EFFECTIVE_BLOCKS, correlated_mean_error


def _series(n: int, tau: float, s2: float, white: float, replicas: int, seed: int):
    """`replicas` stationary series: white noise (variance `white`) plus an Ornstein-
    Uhlenbeck mode sampled at unit spacing (variance s2, C(t) = s2 exp(-|t|/tau)); and the
    exact variance of their mean."""
    rng = np.random.default_rng(seed)
    rho = math.exp(-1.0 / tau)
    e = rng.standard_normal((replicas, n)) * math.sqrt(s2 * (1 - rho ** 2))
    e[:, 0] = rng.standard_normal(replicas) * math.sqrt(s2)  # stationary start
    x = lfilter([1.0], [1.0, -rho], e, axis=1)
    x += rng.standard_normal((replicas, n)) * math.sqrt(white)
    k = np.arange(1, n)
    var_mean = (white * n + s2 * (n + 2 * np.sum((n - k) * rho ** k))) / n ** 2
    return x, var_mean


def _old_reblocked_jackknife(x: np.ndarray, batches: int) -> float:
    """The estimator the slab used before: batch means of `batches` batches, delete-one
    jackknife, pairs merged while >= 8 blocks remain, the largest error of the levels."""
    b = np.array([p.mean() for p in np.array_split(x, batches)])
    errs = []
    while b.size >= 8 or not errs:
        m = b.size
        jk = (b.sum() - b) / (m - 1)
        errs.append(math.sqrt((m - 1) / m * np.sum((jk - jk.mean()) ** 2)))
        if m < 16:
            break
        h = m // 2 * 2
        b = b[:h].reshape(m // 2, 2).mean(1)
    return max(errs)


def test_white_noise_gives_the_plain_standard_error():
    """tau = 1/2: the error is sd/sqrt(n) (within the window's few-% sampling noise)."""
    x = np.random.default_rng(3).standard_normal(20000)
    r = correlated_mean_error(x)
    assert r.reliable and abs(r.tau - 0.5) < 0.05
    assert abs(r.error / (x.std(ddof=1) / math.sqrt(x.size)) - 1) < 0.05


def test_long_correlated_series_error_is_right():
    """An OU series 100 correlation times long (tau = 40 samples, n = 4000): the rms error
    over 300 replicas matches the exact sd of the mean within 10 % (a single error has
    ~20 % sampling noise from its window), the replicas' scatter about 0 matches it, and
    none is flagged."""
    x, var = _series(4000, 40.0, 1.0, 0.0, 300, seed=4)
    res = [correlated_mean_error(xi) for xi in x]
    err = np.array([r.error for r in res])
    assert abs(math.sqrt(np.mean(err ** 2) / var) - 1) < 0.10
    assert abs(x.mean(1).std() / math.sqrt(np.mean(err ** 2)) - 1) < 0.12
    assert abs(np.median([r.tau_data for r in res]) / 40 - 1) < 0.15
    assert all(r.reliable for r in res)


def test_short_runs_old_estimator_is_small_new_one_flags_and_is_right_with_the_mode_time():
    """F18's null slab in miniature: 16 batches of a mode with tau = 6.4 batches (white noise
    on top). The old re-blocked jackknife is ~3x small; the new error with the mode time as
    floor has the right rms (within 15 %) and every replica is flagged (< 8 blocks);
    without the floor it is still small (the series cannot see its own slow mode)."""
    x, var = _series(16, 6.4, 1.0, 0.5, 2000, seed=5)
    old = np.array([_old_reblocked_jackknife(xi, 16) for xi in x])
    assert math.sqrt(np.mean(old ** 2) / var) < 0.5
    floor = [correlated_mean_error(xi, tau_floor=6.4) for xi in x]
    ef = np.array([r.error for r in floor])
    assert abs(math.sqrt(np.mean(ef ** 2) / var) - 1) < 0.15
    assert not any(r.reliable for r in floor)
    assert all(r.blocks < MIN_EFFECTIVE_BLOCKS for r in floor)
    bare = np.array([correlated_mean_error(xi).error for xi in x])
    assert math.sqrt(np.mean(bare ** 2) / var) < 0.85


def test_white_noise_hides_a_slow_mode_from_the_window_but_not_from_the_floor():
    """White noise plus a weak slow mode (n = 400, tau = 10, s2/white = 0.3): Sokal's window
    stops where the white noise has decorrelated and misses part of the mode (low by
    > 10 %); with tau_floor = 10 the rms error is right within 6 %."""
    x, var = _series(400, 10.0, 0.3, 1.0, 1000, seed=6)
    bare = np.array([correlated_mean_error(xi).error for xi in x])
    fl = np.array([correlated_mean_error(xi, tau_floor=10.0).error for xi in x])
    assert math.sqrt(np.mean(bare ** 2) / var) < 0.9
    assert abs(math.sqrt(np.mean(fl ** 2) / var) - 1) < 0.06


@pytest.fixture(scope="module")
def flat_slab():
    from granseg.dsmc.slab import setup as slab_setup
    from granseg.dsmc.scene import load_scene
    sc = load_scene({"name": "t",
                     "system": {"d": 3, "M": 2.0, "omega": 1.0, "alpha": 1.0, "alpha0": 1.0},
                     "geometry": {"kind": "slab", "length": 20.0, "cells": 80},
                     "budget": {"particles": 1000, "intruders": 1000}})
    return sc, slab_setup.setup(sc)


def test_mode_time_of_a_flat_profile_is_L2_over_pi2_D(flat_slab):
    """Uniform n = 1, T = 1/2 and n0: the slowest mode is L^2/(pi^2 D) with
    D = D0* T/(m0 nu), nu = sqrt(2T) (E4), to the grid's O((pi dz/L)^2)."""
    import granseg
    from granseg.dsmc.slab.slow_modes import intruder_mode_time
    sc, su = flat_slab
    one = np.ones(su.ncell)
    pr = {"n": one, "T": 0.5 * one, "n0": one}
    sy = sc.system()
    D0 = float(granseg.coefficients(d=3, M=2.0, omega=1.0, phi=0.0, alpha=1.0,
                                    alpha0=1.0, order=2).D0_star)
    D = D0 * 0.5 / (2.0 * 1.0)
    assert intruder_mode_time(pr, sy, su) == pytest.approx(su.L ** 2 / (math.pi ** 2 * D),
                                                           rel=1e-3)


def test_wall_reservoirs_slow_the_mode_as_the_continuum_predicts(flat_slab):
    """Intruders piled up in the two wall cells (each holding what a length l_w of bulk
    holds): the antisymmetric mode sin(k z') of the bulk, |z'| <= L'/2, fills and empties
    the reservoirs, cot(k L'/2) = k l_w, so tau = 1/(D k^2) exceeds the flat L^2/(pi^2 D)
    (here l_w = 0.3 L': x2.3); the grid's answer agrees within 1 %."""
    from scipy.optimize import brentq
    from granseg.dsmc.slab.slow_modes import intruder_mode_time
    sc, su = flat_slab
    n0 = np.ones(su.ncell)
    Lp = su.L - su.dz  # from the centre of one wall cell to the other's
    lw = 0.3 * Lp
    n0[[0, -1]] = lw / su.dz + 0.5  # the wall cell: its reservoir plus half a cell of bulk
    one = np.ones(su.ncell)
    sy = sc.system()
    t_flat = intruder_mode_time({"n": one, "T": 0.5 * one, "n0": one}, sy, su)
    t_res = intruder_mode_time({"n": one, "T": 0.5 * one, "n0": n0}, sy, su)
    x = brentq(lambda x: math.cos(x) - 2 * x * lw / Lp * math.sin(x), 1e-6, math.pi / 2)
    D = su.L ** 2 / (math.pi ** 2 * t_flat)
    k = 2 * x / Lp
    assert t_res == pytest.approx(1.0 / (D * k ** 2), rel=0.01)
    assert t_res > 2 * t_flat
