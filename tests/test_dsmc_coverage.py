"""Do the DSMC error bars mean what they say? Independent seeds against a long run.

A one-standard-error interval covers the mean in 68 % of runs for Gaussian errors (64 % for
a Student t with 5 degrees of freedom), and the replicas' chi^2/dof about their own mean is 1
for honest errors, (nu)/(nu - 2) when each error bar carries nu degrees of freedom. With 30
replicas the coverage scatters by +-0.085 and chi^2/dof by about +-0.3, hence the bands:
coverage in [0.55, 0.80] and 0.4 < chi^2/dof < 2. The reference is a run 20x longer at the
same particle number and time step (so a finite-N or time-step bias does not enter; those are
measured separately by ``granseg cost``). The fast test runs one point, the slow one two,
with the statistics of docs/FINDINGS.md F2 (which also lists the numbers before the fix).
"""
from __future__ import annotations

import pytest

from tools import dsmc_coverage as cov


def _check(point: str, particles: int, duration: float, tmp_path) -> dict:
    system = cov.POINTS[point]
    scenes = [cov.scene(system, particles, duration, 1000 + i) for i in range(30)]
    reps = [cov.run_stored(sc, tmp_path / f"seed{i}.npz")[0] for i, sc in enumerate(scenes)]
    long_sc = cov.scene(system, particles, 20 * duration, 7, K=8)
    long_ts, _ = cov.run_stored(long_sc, tmp_path / "long.npz")
    rep = cov.coverage_report(reps, scenes, long_ts, long_sc)
    for q in ("gamma", "D0_star"):
        r = rep["after"][q]
        assert 0.55 <= r["coverage"] <= 0.80, (point, q, r)
        assert 0.4 < r["chi2_dof"] < 2.0, (point, q, r)
    return rep


def test_error_bars_cover_the_long_run_fast(tmp_path):
    _check("M2_a0.5", 1000, 10.0, tmp_path)


@pytest.mark.slow
@pytest.mark.parametrize("point", list(cov.POINTS))
def test_error_bars_cover_the_long_run(point, tmp_path):
    rep = _check(point, 4000, 20.0, tmp_path)
    # the fast budget's old estimator (6 batches taken as given) fails at the heavy intruder
    if point == "M2_a0.5":
        assert rep["before"]["gamma"]["chi2_dof"] > 2.0
