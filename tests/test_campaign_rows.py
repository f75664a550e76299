"""Every campaign's row builder on a real result: the first scene of each campaign, shrunk to
seconds, run and turned into its row, which fills the campaign's CSV columns (a row builder
that stored data never exercised fails here, not after hours of simulation)."""
import math

import pytest

from granseg.campaigns import (disk_points, enskog_diffusion, enskog_fig3, enskog_fourier,
                               paper_points, slab_checks, slab_diffusion, slab_fig2)
from granseg.dsmc import simulate
from granseg.dsmc.campaign import vary

HOMOGENEOUS = {"observables": {"msd_segment": 1.0, "msd_fit_from": 0.5},
               "budget": {"particles": 500, "intruders": 500, "equilibration": 0.5,
                          "duration": 2.0, "sample_every": 0.25, "checkpoint_every": 1e9}}
SLAB = {"budget": {"particles": 1500, "intruders": 1500, "equilibration": 2.0,
                   "duration": 8.0, "batches": 8, "checkpoint_every": 1e9}}


def _filled(row, columns, optional=()):
    missing = [c for c in columns if c not in row and c not in optional]
    assert not missing, missing


@pytest.mark.parametrize("campaign", [paper_points.campaign(), disk_points.campaign()],
                         ids=["paper_points", "disk_points"])
def test_homogeneous_rows(campaign):
    sc = vary(campaign.scenes[0], HOMOGENEOUS)
    row = campaign.row(sc, simulate(sc, progress=False))
    # the ratios are the table's (arrange), not one run's
    _filled(row, campaign.columns, [c for c in campaign.columns if "ratio" in c])
    assert row["seed"] == sc["budget"]["seed"] and math.isfinite(row["gamma"])
    arranged = campaign.arrange([row])
    assert arranged[0]["D0_ratio"] == 1.0  # the alpha = 1 point is its own reference


@pytest.mark.parametrize("campaign", [slab_fig2.campaign(), enskog_fig3.campaign(),
                                      slab_checks.campaign()],
                         ids=["slab_fig2", "enskog_fig3", "slab_checks"])
def test_slab_rows(campaign):
    sc = vary(campaign.scenes[0], SLAB)
    row = campaign.row(sc, simulate(sc, progress=False))
    _filled(row, campaign.columns)
    assert all(math.isfinite(row[f"Lambda_sonine{o}"]) for o in (1, 2, 4, 6))


def test_diffusion_homogeneous_rows():
    sc = vary(slab_diffusion.d0_scene(1.6, 0.7, 0.7), HOMOGENEOUS)
    row = slab_diffusion.d0_row(sc, simulate(sc, progress=False))
    assert row["omega"] == 1.6 and math.isfinite(row["D0_star"])


def test_enskog_diffusion_slab_row_reanalyses_its_run(tmp_path, monkeypatch):
    from tools.enskog_diffusion import reanalysed, slab_point

    sc = vary(enskog_diffusion.slab_scene(0.1, 0.01), SLAB)
    monkeypatch.setitem(enskog_diffusion.ANALYSED, 0.1, SLAB["budget"]["duration"])
    res = simulate(sc, out=tmp_path, progress=False)
    row = slab_point(sc, reanalysed(sc, str(tmp_path), res))
    assert row["Lambda"] == res.Lambda  # the whole production is analysed here
    assert row["Lambda_trace"] == list(res.Lambda_trace) and row["g"] == 0.01


def test_enskog_fourier_row():
    from tools.enskog_fourier import row

    sc = vary(enskog_fourier.scene("base"), {"budget": {"particles": 3000, "duration": 10.0,
                                                        "equilibration": 2.0}})
    r = row(sc, simulate(sc, progress=False))
    assert r["variant"] == "base" and math.isfinite(r["ratio"]) and len(r["thirds"]) == 3
