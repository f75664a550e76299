"""Estimators: means and their errors from correlated series, one per kind of series.

Errors are one standard error. Time series are strongly correlated sample to sample, so
every error comes from batch means (contiguous blocks of the production run, each much
longer than the relaxation times) or from independent sub-ensembles of intruders.

How many batches: an error from B batch means is itself a chi^2 variable with B - 1
degrees of freedom, so with few batches the error bar is noisy (+-30 % at B = 6) and the
replicas' chi^2/dof about their mean is inflated to (B-1)/(B-3) (5/3 at B = 6). The batch
count is therefore at least MIN_BATCHES as long as each batch stays >= BATCH_MIN_TIME
long (>= 2 integrated correlation times of T, T0 at the paper's points; the replica study
in docs/findings/F2.md measured the coverage this gives).

Where a series is correlated over times comparable with the batches or the whole run (the
slab's intruder profile, docs/findings/F18.md), batch means with a fixed count are small
without warning; `correlated_mean_error` estimates the integrated autocorrelation time
instead (Sokal's window, optionally a known slow time as a floor) and reports how many
effectively independent blocks the run holds.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

#: Batch count floor and the shortest batch (1/nu) it may create (see the module docstring).
MIN_BATCHES = 20


BATCH_MIN_TIME = 1.0


def production_batches(requested: int, n_samples: int, sample_every: float) -> int:
    """Batches for a production run: ``requested`` (budget.batches), raised toward
    MIN_BATCHES while every batch stays at least BATCH_MIN_TIME long."""
    fit = int(n_samples * sample_every // BATCH_MIN_TIME)
    return max(int(requested), min(MIN_BATCHES, fit))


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


#: Fewer effective independent blocks than this and an error is flagged as unreliable: an
#: error from B independent blocks is itself uncertain by ~1/sqrt(2(B - 1)) (+-27 % at 8).
MIN_EFFECTIVE_BLOCKS = 8


#: Sokal's window constant: the sum of the autocorrelation runs to the first lag W with
#: W >= SOKAL_C tau_int(W) (truncation bias ~exp(-SOKAL_C) for an exponential decay).
SOKAL_C = 5.0


@dataclass(frozen=True)
class CorrelatedError:
    """Standard error of the mean of a correlated series (`correlated_mean_error`).

    tau: integrated autocorrelation time behind the error (in samples), n Var(xbar)/(2
    sigma^2); tau_data: Sokal's (window W); blocks = n/(2 tau), tau here also at least the
    physical floor given, the effective number of independent blocks; reliable: blocks >= MIN_EFFECTIVE_BLOCKS and a window
    found within the series. An unreliable error is an estimate, not a bound: with fewer
    independent blocks the series cannot tell its own correlation time."""

    error: float
    tau: float
    tau_data: float
    window: int
    blocks: float
    reliable: bool
    n: int = 0

    @property
    def flag(self) -> str:
        """'' when reliable, else why not (for a result's status line)."""
        if self.reliable:
            return ""
        return (f"error unreliable: {self.blocks:.1f} effective independent blocks "
                f"(< {MIN_EFFECTIVE_BLOCKS})")


def _lagged_covariances(y: np.ndarray) -> np.ndarray:
    """C(t) = sum_i y_i y_{i+t}/(n - t), t = 0..n-1 (y already centred)."""
    n = y.size
    f = np.fft.rfft(y, 2 * n)
    return np.fft.irfft(f * np.conj(f))[:n] / (n - np.arange(n))


@functools.lru_cache(maxsize=64)
def _expected_covariances(n: int, m: int, rho: float) -> tuple[np.ndarray, float]:
    """For a stationary series of n with C(t) = rho^|t| (rho = 0: white noise; C(0) = 1):
    the expectation of the sample covariances c(0..m) about the sample mean, Var(xbar)."""
    i = np.arange(n)
    lag = np.abs(i[:, None] - i[None, :])
    C = (lag == 0).astype(float) if rho == 0.0 else rho ** lag
    g = C.mean(axis=1)  # Cov(x_i, xbar)
    v = float(g.mean())
    cg = np.concatenate([[0.0], np.cumsum(g)])
    e = np.array([C[0, t] - (cg[n - t] + cg[n] - cg[t]) / (n - t) + v for t in range(m + 1)])
    return e, v


def _slow_mode_variance(c: np.ndarray, n: int, tau: float) -> tuple[float, float]:
    """(Var(xbar), C(0)) of the model C(t) = a delta_t0 + s2 exp(-|t|/tau) (white noise plus
    one slow mode of known time tau), a, s2 >= 0 fitted by least squares to the sample
    covariances c(t), t <= min(3 tau, n/2), each compared with its exact expectation given
    the subtracted sample mean: E c(t) = C(t) - (g_i + g_(i+t)) averaged + Var(xbar), with
    g_i = Cov(x_i, xbar). Linear in (a, s2), so the fit is one small lstsq."""
    m = int(min(max(2.0, 3.0 * tau), n // 2))
    (ew, vw), (es, vs) = _expected_covariances(n, m, 0.0), \
        _expected_covariances(n, m, math.exp(-1.0 / tau))
    (aw, s2), *_ = np.linalg.lstsq(np.column_stack([ew, es]), c[:m + 1], rcond=None)
    if s2 < 0:
        aw, s2 = max(c[0] / ew[0], 0.0), 0.0
    elif aw < 0:
        aw, s2 = 0.0, max(c[:m + 1] @ es / (es @ es), 0.0)
    return float(aw * vw + s2 * vs), float(aw + s2)  # both models have C(0) = 1


def correlated_mean_error(x: np.ndarray, tau_floor: float = 0.0) -> CorrelatedError:
    """Standard error of the mean of the series x with Sokal's automatic window.

    C(t) = <(x_i - xbar)(x_{i+t} - xbar)> (normalised by n - t), tau(W) = 1/2 +
    sum_{t=1..W} C(t)/C(0), W the first lag with W >= SOKAL_C tau(W) (Madras & Sokal 1988).
    The subtracted sample mean lowers every C(t) by Var(xbar), so the summed window is
    corrected to first order: Var(xbar) = sum_{|t|<=W} C(t)/(n - 2W - 1), and
    tau = n Var(xbar)/(2 (C(0) + Var(xbar))).

    tau_floor > 0 is a known slow time of the process (e.g. the slowest relaxation time of
    a profile, which bounds the correlation time of anything read from it): a series a few
    tau_floor long hides most of that mode's variance in its own mean, so Sokal's window
    cannot see it. Then Var(xbar) is at least that of white noise plus one mode of time
    tau_floor fitted to the covariances (`_slow_mode_variance`), and the effective block
    count is n/(2 max(tau, tau_floor)): such a run is flagged until it is
    2 MIN_EFFECTIVE_BLOCKS tau_floor long, however small its fitted error."""
    x = np.asarray(x, float)
    n = x.size
    if n < 4 or not np.all(np.isfinite(x)):
        return CorrelatedError(math.nan, math.nan, math.nan, 0, 0.0, False, n)
    c = _lagged_covariances(x - x.mean())
    if c[0] <= 0:
        return CorrelatedError(0.0, 0.5, 0.5, 0, n / 1.0, True, n)
    tau_w = 0.5 + np.cumsum(c[1:]) / c[0]  # tau(W) for W = 1..n-1
    ok = np.nonzero(np.arange(1, n) >= SOKAL_C * tau_w)[0]
    found = ok.size > 0 and 2 * (ok[0] + 1) + 1 < n // 2
    W = int(ok[0] + 1) if found else n // 4
    var_mean = (c[0] + 2.0 * np.sum(c[1:W + 1])) / (n - 2 * W - 1)
    var_mean = max(var_mean, c[0] / n)  # tau >= 1/2: no anticorrelated "gain"
    sigma2 = c[0] + var_mean
    tau_data = n * var_mean / (2.0 * sigma2)
    if tau_floor > 0.5:
        v, s2 = _slow_mode_variance(c, n, float(tau_floor))
        if v > var_mean:
            var_mean, sigma2 = v, s2
    tau = n * var_mean / (2.0 * sigma2)
    blocks = n / (2.0 * max(tau, tau_data, float(tau_floor)))
    return CorrelatedError(float(math.sqrt(var_mean)), float(tau), float(tau_data), W,
                           float(blocks), bool(found and blocks >= MIN_EFFECTIVE_BLOCKS), n)


def replica_consistency(values: np.ndarray, errors: np.ndarray, reference: float) -> dict[str, float]:
    """How well independent replicas' error bars describe their scatter.

    coverage: fraction of |value - reference| <= error (one standard error: 0.68 for
    Gaussian errors, 0.64 for a Student t with 5 degrees of freedom); chi2_dof: sum of
    ((value - mean)/error)^2 / (R - 1), 1 for honest errors, (nu)/(nu - 2) when each error
    has nu degrees of freedom; scatter_ratio: sample sd / rms error.
    """
    v, e = np.asarray(values, float), np.asarray(errors, float)
    return {"replicas": int(v.size), "coverage": float(np.mean(np.abs(v - reference) <= e)),
            "chi2_dof": float(np.sum((v - v.mean()) ** 2 / e ** 2) / (v.size - 1)),
            "scatter_ratio": float(v.std(ddof=1) / np.sqrt(np.mean(e ** 2))),
            "mean": float(v.mean()), "reference": float(reference)}
