"""Do the DSMC error bars mean what they say? Independent seeds against a long run.

A one-standard-error interval covers the mean in 68 % of runs for Gaussian errors (64 % for
a Student t with 5 degrees of freedom), and the replicas' chi^2/dof about their own mean is 1
for honest errors, (nu)/(nu - 2) when each error bar carries nu degrees of freedom. With 30
replicas the coverage scatters by +-0.085 and chi^2/dof by about +-0.3, hence the bands:
coverage in [0.55, 0.80] and 0.4 < chi^2/dof < 2. The reference is a run 20x longer at the
same particle number and time step (so a finite-N or time-step bias does not enter; those are
measured separately by ``granseg cost``). The fast test runs one point, the slow one two,
with the statistics of docs/findings/F2.md (which also lists the numbers before the fix).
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


def test_figure_ratio_error_includes_the_normaliser(tmp_path, monkeypatch):
    """D0(alpha)/D0(1) from two DSMC values: the error propagates both relative errors, and
    the alpha = 1 point is exactly 1 with no error (the F2 error bar left out the second)."""
    import csv
    import math

    from granseg.figures import diffusion, dsmc_points

    def fake(name, budget="fast", progress=None):
        rows = []
        for M in diffusion.PANELS[name]:
            for a, d0, e in ((0.5, 0.17, 0.0017), (1.0, 0.12, 0.0006)):
                rows.append(dict(M=M, omega=2.0, phi=0.2, alpha=a, alpha0=a, gamma=1.0,
                                 gamma_err=0.0, D0_star=d0, D0_star_err=e))
        return rows, None

    monkeypatch.setattr(dsmc_points, "points", fake)
    diffusion.build_mu2(tmp_path)
    rows = [r for r in csv.reader(open(tmp_path / "mu2.csv")) if r and r[0][:1].isdigit()]
    dsmc = {float(r[2]): (float(r[3]), float(r[4])) for r in rows if r[1] == "DSMC"}
    ratio, err = dsmc[0.5]
    assert ratio == pytest.approx(0.17 / 0.12)
    assert err == pytest.approx(ratio * math.hypot(0.01, 0.005))
    assert dsmc[1.0] == (1.0, 0.0)
