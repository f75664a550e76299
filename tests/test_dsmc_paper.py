"""The paper's DSMC points: the shipped data (fast) and a full-statistics rerun (slow)."""
import csv
import json
from importlib import resources

import pytest

import granseg
from granseg.dsmc import simulate


def shipped_rows():
    path = resources.files("granseg") / "data" / "dsmc_paper_points.csv"
    if not path.is_file():
        pytest.skip("granseg/data/dsmc_paper_points.csv not generated yet")
    with path.open() as fh:
        return [{k: (float(v) if v not in ("",) else None) for k, v in r.items()}
                for r in csv.DictReader(fh)]


def theory(M, alpha):
    """gamma (n4.1) and D0* in the first and second Sonine approximations, computed now by
    granseg.coefficients at the paper's (d, omega, phi) = (3, 2, 0.2) and alpha0 = alpha."""
    c1, c2 = (granseg.coefficients(d=3, M=M, omega=2.0, phi=0.2, alpha=alpha, order=o)
              for o in (1, 2))
    assert c1.gamma == pytest.approx(c2.gamma, rel=1e-12)  # gamma does not depend on the order
    return {"gamma": float(c1.gamma), 1: float(c1.D0_star), 2: float(c2.D0_star)}


def test_shipped_points_meet_the_error_budget_and_theory():
    """Error bars <= 1.5 % (the error budget of docs/DSMC.md); gamma within 3 sigma + 1.5 % of (n4.1)
    (allowance justified in test_dsmc_physics); D0* at least the first Sonine value minus
    3 sigma for light intruders (the Sonine series converges from below).

    The theory side is recomputed here with granseg.coefficients, so a regression of the theory
    fails this test; the theory columns stored in the CSV when the data were made are only
    cross-checked against the recomputed values."""
    rows = shipped_rows()
    assert rows
    for r in rows:
        assert r["alpha0"] == r["alpha"]
        th = theory(r["M"], r["alpha"])
        assert r["gamma_err"] <= 0.015 * r["gamma"]
        assert r["D0_star_err"] <= 0.015 * r["D0_star"]
        if r["D0_ratio_err"] is not None:
            assert r["D0_ratio_err"] <= 0.015 * r["D0_ratio"]
        assert abs(r["gamma"] - th["gamma"]) < 3 * r["gamma_err"] + 0.015 * th["gamma"], r
        if r["M"] < 1:
            assert r["D0_star"] > th[1] - 3 * r["D0_star_err"], r
    meta = json.loads((resources.files("granseg") / "data" / "dsmc_paper_points.json").read_text())
    assert len(meta["scenes"]) == len(rows)


def test_stored_theory_columns_equal_the_recomputed_theory():
    """Cross-check: the CSV's gamma_theory, D0_star_sonine{1,2} and D0_ratio_sonine{1,2}
    (written with 6 significant digits by tools/dsmc_paper_points.py) equal what
    granseg.coefficients gives now."""
    rows = shipped_rows()
    elastic = {r["M"]: theory(r["M"], 1.0) for r in rows}
    for r in rows:
        th = theory(r["M"], r["alpha"])
        assert r["gamma_theory"] == pytest.approx(th["gamma"], rel=1e-5), r
        for o in (1, 2):
            assert r[f"D0_star_sonine{o}"] == pytest.approx(th[o], rel=1e-5), (o, r)
            assert r[f"D0_ratio_sonine{o}"] == pytest.approx(th[o] / elastic[r["M"]][o],
                                                              rel=1e-5), (o, r)


@pytest.mark.slow
@pytest.mark.parametrize("M", [0.125, 2.0])
def test_full_statistics_D0_ratio_agrees_with_second_sonine(M):
    """D0(0.5)/D0(1) from DSMC agrees with the second Sonine within a
    few per cent (here 3 %, plus 3 sigma)."""
    try:
        s2 = [granseg.coefficients(d=3, M=M, omega=2.0, phi=0.2, alpha=a, order=2).D0_star
              for a in (0.5, 1.0)]
    except ValueError:
        pytest.skip("second Sonine not available")
    heavy = M >= 1
    res = []
    for a in (0.5, 1.0):
        res.append(simulate({
            "system": {"d": 3, "M": M, "omega": 2.0, "phi": 0.2, "alpha": a},
            "observables": {"D0": True, "msd_segment": 4.0 if heavy else 1.5,
                            "msd_fit_from": 1.5 if heavy else 0.5},
            "budget": {"particles": 50000, "intruders": 50000, "duration": 60.0 if heavy else 30.0,
                       "equilibration": 5.0, "seed": 21}}, progress=False))
    q = res[0].D0_star / res[1].D0_star
    dq = q * ((res[0].D0_star_err / res[0].D0_star) ** 2
              + (res[1].D0_star_err / res[1].D0_star) ** 2) ** 0.5
    q2 = s2[0] / s2[1]
    assert abs(q - q2) < 3 * dq + 0.03 * q2, (q, dq, q2)
