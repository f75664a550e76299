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


# ---------------------------------------------------------------------------- Campaign

import json  # noqa: E402

from granseg.dsmc import campaign as cmp  # noqa: E402

TINY = {"name": "tiny_point", "system": {"d": 3, "M": 2.0, "omega": 2.0, "phi": 0.2,
                                         "alpha": 0.8},
        "observables": {"D0": False},
        "budget": {"particles": 400, "intruders": 400, "duration": 0.5,
                   "equilibration": 0.25, "seed": 3}}


def _tiny_campaign(scenes):
    return cmp.Campaign("tiny", "a test campaign", scenes,
                        lambda sc, r: {"seed": sc["budget"]["seed"], "gamma": r.gamma},
                        columns=("seed", "gamma"), log=lambda s: None)


def test_campaign_reuses_an_unchanged_scene_and_reruns_a_changed_one(tmp_path, monkeypatch):
    calls = []
    real = cmp.simulate
    monkeypatch.setattr(cmp, "simulate", lambda sc, **kw: calls.append(sc.name) or real(sc, **kw))
    first = _tiny_campaign([TINY]).run(tmp_path / "data", tmp_path / "runs")
    assert calls == ["tiny_point"] and first[0]["digest"] == cmp.digest(TINY)
    again = _tiny_campaign([TINY]).run(tmp_path / "data", tmp_path / "runs")
    assert calls == ["tiny_point"] and again == first  # same digest: the stored row
    changed = cmp.vary(TINY, {"budget": {"seed": 4}})
    assert cmp.digest(changed) != cmp.digest(TINY)
    both = _tiny_campaign([changed]).run(tmp_path / "data", tmp_path / "runs")
    assert calls == ["tiny_point", "tiny_point"]  # a changed scene runs again
    assert [r["seed"] for r in both] == [3, 4]  # the other scene's row is kept
    assert both[0]["gamma"] != both[1]["gamma"]
    # a finished run is reused from its directory (a new store; the same name, so the run
    # directory now holds the changed scene's run, and the first scene's is gone)
    again = _tiny_campaign([TINY, changed]).run(tmp_path / "data2", tmp_path / "runs",
                                                collect=True)
    assert len(calls) == 2 and [r["gamma"] for r in again] == [both[1]["gamma"]]


def test_digest_ignores_the_description_only():
    assert cmp.digest({**TINY, "description": "other words"}) == cmp.digest(TINY)
    assert cmp.digest(cmp.vary(TINY, {"system": {"alpha": 0.7}})) != cmp.digest(TINY)
    # a default written out is the same validated scene
    assert cmp.digest(cmp.vary(TINY, {"effects": {}})) == cmp.digest(TINY)


def test_store_has_one_schema_and_writes_csv_and_json_together(tmp_path):
    store = cmp.Store(tmp_path / "t", ("seed", "gamma"))
    store.write("words", {"abc": TINY}, [{"seed": 3, "gamma": 1.5, "digest": "abc"}])
    data = json.loads((tmp_path / "t.json").read_text())
    assert set(data) == {"description", "scenes", "points"}
    assert data["scenes"]["abc"] == TINY and data["points"][0]["digest"] == "abc"
    assert (tmp_path / "t.csv").read_text().splitlines() == ["seed,gamma", "3,1.5"]


def test_store_leaves_no_partial_file_when_writing_fails(tmp_path):
    def cell(x):
        if x == "boom":
            raise RuntimeError("failed while writing")
        return x

    store = cmp.Store(tmp_path / "t", ("seed",), cell)
    store.write("old", {}, [{"seed": 1}])
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    with pytest.raises(RuntimeError):
        store.write("new", {}, [{"seed": 2}, {"seed": "boom"}])
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before  # no .tmp left


def test_vary_updates_sections_and_leaves_the_base_alone():
    out = cmp.vary(TINY, {"name": "x", "budget": {"seed": 5}})
    assert out["budget"] == {**TINY["budget"], "seed": 5} and out["name"] == "x"
    assert TINY["budget"]["seed"] == 3


def _stored(stem):
    return cmp.load_points(stem)


STEMS = ("dsmc_paper_points", "dsmc_disk_points", "slab_fig2", "slab_fig2_gravity",
         "enskog_fig3", "slab_checks", "slab_diffusion", "enskog_diffusion", "enskog_fourier",
         "enskog_equilibrium", "enskog_elastic_tracer")


@pytest.mark.parametrize("stem", STEMS)
def test_stored_data_have_the_one_schema_and_scenes_keyed_by_their_digest(stem):
    data = _stored(stem)
    assert set(data) == {"description", "scenes", "points"} and data["description"]
    for d, sc in data["scenes"].items():
        assert cmp.digest(sc) == d, sc.get("name")  # the scene language still reads them
    for p in data["points"]:
        assert ("digest" in p) != ("derived_from" in p)
        assert all(d in data["scenes"] for d in p.get("derived_from", [p.get("digest")]))


def test_campaign_definitions_reproduce_the_stored_scenes():
    """Re-running a tool reuses every stored run: its campaign's scenes have the stored
    digests (the fig2 points in their longer slabs and runs need the tool's options)."""
    from granseg.campaigns import (disk_points, enskog_diffusion, enskog_elastic_tracer,
                                   enskog_equilibrium, enskog_fig3, enskog_fourier,
                                   paper_points, slab_checks, slab_diffusion, slab_fig2)

    made = {
        "dsmc_paper_points": paper_points.scenes("long", extra=True),
        "dsmc_disk_points": disk_points.scenes(),
        "enskog_fig3": [s for b in ("long", "long_relax", "long_blocks")
                        for s in enskog_fig3.campaign(b).scenes],
        "slab_checks": slab_checks.campaign("long").scenes,
        "slab_fig2_gravity": slab_fig2.campaign(
            [(w, 0.7, 0.7, g) for w in (1.6, 3.0) for g in (0.01, 0.02)], gravity=True).scenes,
        "slab_diffusion": [slab_diffusion.d0_scene(w, 0.7, 0.7) for w in (1.6, 3.0)],
        "enskog_diffusion": enskog_diffusion.scenes(0.1) + enskog_diffusion.scenes(0.2),
        "enskog_fourier": [enskog_fourier.scene(n, **v)
                           for n, v in enskog_fourier.VARIANTS.items()],
        "enskog_equilibrium": enskog_equilibrium.campaign().scenes,
        "enskog_elastic_tracer": enskog_elastic_tracer.campaign().scenes,
    }
    for stem, scenes in made.items():
        assert set(_stored(stem)["scenes"]) <= {cmp.digest(s) for s in scenes}, stem
    fig2 = {cmp.digest(s) for s in slab_fig2.campaign(
        [(w, a, a0, 0.0) for w in slab_fig2.OMEGAS for a, a0 in slab_fig2.ALPHAS]).scenes}
    assert len(fig2 & set(_stored("slab_fig2")["scenes"])) >= 8


def test_campaign_on_two_local_processes_stores_the_rows_of_a_serial_run(tmp_path):
    scenes = [TINY, cmp.vary(TINY, {"name": "tiny_light", "system": {"M": 0.5}})]
    pool = _tiny_campaign(scenes).run(tmp_path / "a", tmp_path / "runs_a", workers=2)
    serial = _tiny_campaign(scenes).run(tmp_path / "b", tmp_path / "runs_b", workers=1)
    assert pool == serial  # same seeds, same numbers, in the campaign's order
    assert pool[0]["gamma"] > 1 > pool[1]["gamma"]  # the heavier intruder is hotter


def test_campaign_points_of_a_toml_sweep(tmp_path):
    """A TOML with [sweep] is one campaign point per value, each stored under its digest."""
    toml = tmp_path / "tiny.toml"
    toml.write_text('name = "tiny_sweep"\n[system]\nd = 3\nomega = 2.0\nphi = 0.2\nalpha = 0.8\n'
                    '[observables]\nD0 = false\n[budget]\nparticles = 400\nintruders = 400\n'
                    'duration = 0.5\nequilibration = 0.25\nseed = 3\n[sweep]\nM = [0.5, 2.0]\n')
    c = _tiny_campaign([toml])
    assert [p["system"]["M"] for p in c.points()] == [0.5, 2.0]
    rows = c.run(tmp_path / "data", tmp_path / "runs")
    assert [r["digest"] for r in rows] == [cmp.digest(p) for p in c.points()]
    assert rows[0]["gamma"] < 1 < rows[1]["gamma"]  # the heavier intruder is hotter
