"""Estimators: temperatures, the cumulant a2, block averages and D from the MSD.

Errors are one standard error. Time series are strongly correlated sample to sample, so
every error comes from batch means (contiguous blocks of the production run, each much
longer than the relaxation times) or from independent sub-ensembles of intruders.
"""
from __future__ import annotations

import numpy as np


def temperature_and_a2(v: np.ndarray, m: float) -> tuple[float, float]:
    """T = m <V^2>/d and a2 = d/(d+2) <V^4>/<V^2>^2 - 1 (velocities already in the gas frame)."""
    d = v.shape[1]
    c2 = np.einsum("ij,ij->i", v, v)
    m2 = c2.mean()
    m4 = np.dot(c2, c2) / c2.size
    return float(m * m2 / d), float(d / (d + 2) * m4 / m2**2 - 1.0)


def batch_mean(x: np.ndarray, batches: int) -> tuple[float, float]:
    """Mean of a correlated series and its standard error from `batches` batch means."""
    x = np.asarray(x, float)
    nb = min(batches, x.size)
    if nb < 2:
        return float(x.mean()), float("nan")
    parts = np.array_split(x, nb)
    means = np.array([p.mean() for p in parts])
    return float(x.mean()), float(means.std(ddof=1) / np.sqrt(nb))


def batch_ratio(num: np.ndarray, den: np.ndarray, batches: int) -> tuple[float, float]:
    """<num>/<den> with the standard error of the batch ratios (e.g. gamma = <T0>/<T>)."""
    num, den = np.asarray(num, float), np.asarray(den, float)
    nb = min(batches, num.size)
    value = float(num.mean() / den.mean())
    if nb < 2:
        return value, float("nan")
    r = np.array([a.mean() / b.mean() for a, b in zip(np.array_split(num, nb),
                                                       np.array_split(den, nb))])
    return value, float(r.std(ddof=1) / np.sqrt(nb))


def msd_slopes(msd: np.ndarray, t_rel: np.ndarray, segment_of: np.ndarray,
               fit_from: float) -> np.ndarray:
    """Least-squares slope d<|dr|^2>/dt of every (segment, sub-ensemble) in the linear regime.

    msd (n_samples, K): mean square displacement of each sub-ensemble since its segment
    origin; t_rel the time since that origin; segment_of the segment index of each sample.
    Only complete segments and samples with t_rel >= fit_from enter. Returns (n_seg, K).
    """
    out = []
    for s in np.unique(segment_of):
        sel = (segment_of == s) & (t_rel >= fit_from - 1e-12)
        t = t_rel[sel]
        if t.size < 2:
            continue
        tc = t - t.mean()
        y = msd[sel]
        out.append(tc @ (y - y.mean(axis=0)) / (tc @ tc))
    return np.array(out).reshape(-1, msd.shape[1])
