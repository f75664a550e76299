"""Profiles from the production batches, and the errors of numbers read from them.

Every error is the spread of the batch values: delete-one-batch jackknife pseudo-values
for fitted numbers, their correlated-series error where the batches are correlated.
"""
from __future__ import annotations

import numpy as np

from ..statistics import CorrelatedError, correlated_mean_error
from .layout import PROFILE, TALLY
from .setup import SlabSetup


# ----------------------------------------------------------------------------------------
# Statistics
# ----------------------------------------------------------------------------------------
def cell_profiles(su: SlabSetup, prof: np.ndarray, tal: np.ndarray, nsamp: float,
                  tprod: float) -> dict[str, np.ndarray]:
    """Profiles from summed snapshots (nsamp of them) and tally increments over tprod.

    n, n0 number densities; T = m <(v - u)^2>/d with u along z; T0 likewise with m0 = M;
    p = n T; pzz = n m <v_z^2>; q_snapshot = (1/2) sum m v^2 v_z / V (cell sample); q_planes
    the energy crossing each plane per unit area and time; loss the collisional loss power
    per volume; nu_gg, nu_ig collisions per gas particle / intruder per unit time."""
    F, d, M = PROFILE, su.d, su.M
    V = su.area * su.dz
    N = prof[:, F.n]
    N0 = prof[:, F.n0]
    with np.errstate(invalid="ignore", divide="ignore"):
        T = (prof[:, F.v2] - prof[:, F.vz] ** 2 / N) / (d * N)
        T0 = M * (prof[:, F.v02] - prof[:, F.v0z] ** 2 / N0) / (d * N0)
        out = {
            "n": N / nsamp / V, "n0": N0 / nsamp / V, "T": T, "T0": T0, "gamma": T0 / T,
            "p": N / nsamp / V * T, "pzz": prof[:, F.vz2] / nsamp / V,
            "q_snapshot": 0.5 * prof[:, F.v2vz] / nsamp / V,
            "a2": d / (d + 2) * (prof[:, F.v4] / N) / (prof[:, F.v2] / N) ** 2 - 1.0,
            "q_planes": tal[:, TALLY.eflux] / (su.area * tprod),
            # z-momentum moved across each plane by (spatial Enskog) collisions
            "pzz_coll": tal[:, TALLY.pzz_coll] / (su.area * tprod),
            "loss": tal[:-1, TALLY.eloss] / (V * tprod),
            "nu_gg": 2.0 * tal[:-1, TALLY.coll_gg] / (N / nsamp) / tprod,
            "nu_ig": tal[:-1, TALLY.coll_ig] / (N0 / nsamp) / tprod,
        }
    return out


def fit(x: np.ndarray, y: np.ndarray, deg: int) -> np.ndarray:
    """Polynomial coefficients (lowest first) of y against x - mean(x)."""
    return np.polynomial.polynomial.polyfit(x - x.mean(), y, deg)


def pseudo_values(estimate, P, Tl, An, su: SlabSetup) -> np.ndarray:
    """The jackknife pseudo-values of estimate(profiles) over the batches,
    k est(all) - (k - 1) est(all but batch i): for a mean these are the batch values
    themselves, for a fitted number their linearisation, and their plain variance/k is the
    delete-one jackknife's. Shape (k,), or (k, m) when estimate returns m numbers (one pass
    over the leave-one-out profiles serves all of them)."""
    k = P.shape[0]
    tot = (P.sum(0), Tl.sum(0), An.sum(0))
    full = np.asarray(estimate(cell_profiles(su, *tot[:2], tot[2][0], tot[2][1])), float)
    loo = np.array([estimate(cell_profiles(su, tot[0] - P[i], tot[1] - Tl[i],
                                           tot[2][0] - An[i, 0], tot[2][1] - An[i, 1]))
                    for i in range(k)], dtype=float)
    return k * full - (k - 1) * loo


def batch_error(estimate, P, Tl, An, su: SlabSetup, tau_floor: float = 0.0) -> CorrelatedError:
    """The error of estimate(profiles) from the series of its jackknife pseudo-values over
    the batches (`pseudo_values`). The series is correlated over the slowest mode of the
    profile, which may exceed the batches many times (docs/findings/F18.md), so its error
    comes from Sokal's windowed autocorrelation time (statistics.correlated_mean_error),
    with tau_floor (in batches) as a lower bound on that time and the effective number of
    independent blocks reported: a run with fewer than MIN_EFFECTIVE_BLOCKS is flagged."""
    return correlated_mean_error(pseudo_values(estimate, P, Tl, An, su), tau_floor)


def blocked_error(estimate, P, Tl, An, su: SlabSetup) -> float:
    """Standard error of estimate(profiles) over the production batches: the error of
    `batch_error` (see there) without a physical floor on the correlation time."""
    return batch_error(estimate, P, Tl, An, su).error
