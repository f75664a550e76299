"""Campaigns: a sweep on a local Dask cluster gives the same results as locally."""
import pytest

from granseg.dsmc import run_campaign

SWEEP = {"name": "tiny", "system": {"d": 3, "omega": 2.0, "phi": 0.2, "alpha": 0.8},
         "observables": {"D0": False},
         "budget": {"particles": 600, "intruders": 600, "duration": 0.5,
                    "equilibration": 0.25, "seed": 9},
         "sweep": {"M": [0.5, 2.0]}}


def test_sweep_on_local_dask_cluster_matches_serial_run():
    distributed = pytest.importorskip("distributed")
    serial = run_campaign(SWEEP, workers=1, progress=False)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        remote = run_campaign(SWEEP, scheduler=cluster.scheduler_address)
    assert [r.scene["system"]["M"] for r in remote] == [0.5, 2.0]
    assert [r.gamma for r in remote] == [r.gamma for r in serial]  # same seeds, same numbers
    assert remote[0].gamma < 1 < remote[1].gamma  # the heavier species is hotter
