"""Dense disks: the stored DSMC points (granseg/data/dsmc_disk_points.*, made by
tools/dsmc_disk_points.py) against the theory recomputed now by granseg.coefficients.

Allowances, each stated where it is used:
- gamma: 3 standard errors + 1.5 % (the Maxwellian closure of the cooling rates; the
  argument and the same allowance as for spheres in test_dsmc_physics).
- D0*: 3 standard errors + |D0*[2] - D0*[1]|, the size of the last Sonine correction as an
  estimate of the truncation error of the second Sonine value. The sphere data
  (dsmc_paper_points.csv) justify it: there every point meets it, checked below.
"""
import csv
import json
from importlib import resources

import pytest

import granseg

OMEGA = 2.0


def _rows(stem):
    path = resources.files("granseg") / "data" / f"{stem}.csv"
    if not path.is_file():
        pytest.skip(f"granseg/data/{stem}.csv not generated yet")
    with path.open() as fh:
        return [{k: (float(v) if v != "" else None) for k, v in r.items()} for r in csv.DictReader(fh)]


def theory(d, phi, M, alpha):
    """gamma (n4.1) and D0* in the first and second Sonine approximations, computed now."""
    c1, c2 = (granseg.coefficients(d=d, M=M, omega=OMEGA, phi=phi, alpha=alpha, order=o)
              for o in (1, 2))
    assert c1.gamma == pytest.approx(c2.gamma, rel=1e-12)
    return {"gamma": float(c1.gamma), 1: float(c1.D0_star), 2: float(c2.D0_star)}


def _sonine_allowance_met(r, th):
    return abs(r["D0_star"] - th[2]) < 3 * r["D0_star_err"] + abs(th[2] - th[1])


def test_sonine_allowance_holds_for_the_sphere_data():
    """The justification of the D0* allowance: every stored sphere point (d = 3, phi = 0.2)."""
    rows = _rows("dsmc_paper_points")
    for r in rows:
        assert _sonine_allowance_met(r, theory(3, 0.2, r["M"], r["alpha"])), r


def test_disk_points_cover_the_design_and_carry_their_scenes():
    from granseg.campaigns.disk_points import ALPHAS, MASSES, PHIS, scene_for
    from granseg.dsmc.campaign import digest

    rows = _rows("dsmc_disk_points")
    meta = json.loads((resources.files("granseg") / "data" / "dsmc_disk_points.json").read_text())
    assert {(r["phi"], r["M"], r["alpha"]) for r in rows} == \
        {(p, m, a) for p in PHIS for m in MASSES for a in ALPHAS}
    for r in rows:
        sc = scene_for(r["phi"], r["M"], r["alpha"], int(r["seed"]))
        assert meta["scenes"][digest(sc)] == sc
        assert r["d"] == 2 and r["omega"] == OMEGA and r["alpha0"] == r["alpha"]


def test_disk_points_against_theory():
    """Error bars <= 1.5 %; gamma within 3 sigma + 1.5 % of (n4.1); D0* within the Sonine
    allowance of D0*[2]; for light intruders D0* above D0*[1] - 3 sigma (the series converges
    from below). The CSV's stored theory columns are cross-checked against the recomputed ones."""
    rows = _rows("dsmc_disk_points")
    elastic = {}
    for r in rows:
        th = theory(2, r["phi"], r["M"], r["alpha"])
        assert r["gamma_err"] <= 0.015 * r["gamma"] and r["D0_star_err"] <= 0.015 * r["D0_star"]
        assert abs(r["gamma"] - th["gamma"]) < 3 * r["gamma_err"] + 0.015 * th["gamma"], r
        assert _sonine_allowance_met(r, th), r
        if r["M"] < 1:
            assert r["D0_star"] > th[1] - 3 * r["D0_star_err"], r
        assert r["gamma_theory"] == pytest.approx(th["gamma"], rel=1e-5)
        for o in (1, 2):
            assert r[f"D0_star_sonine{o}"] == pytest.approx(th[o], rel=1e-5)
        if r["alpha"] == 1.0:
            elastic[(r["phi"], r["M"])] = th
    for r in rows:
        ref = elastic[(r["phi"], r["M"])]
        for o in (1, 2):
            q = theory(2, r["phi"], r["M"], r["alpha"])[o] / ref[o]
            assert r[f"D0_ratio_sonine{o}"] == pytest.approx(q, rel=1e-5)
