"""Results: from_json inverts summary(), and reanalyse() recomputes a stored run (the same
numbers over all batches; a window of batches from the checkpoint's accumulators)."""
import json
import math

import pytest

from granseg.dsmc import Result, SlabResult, reanalyse, simulate

SLAB = {"name": "rs", "system": {"d": 3, "M": 2.0, "omega": 1.3, "alpha": 0.8},
        "effects": {"dense": False},
        "geometry": {"kind": "slab", "length": 12.0, "cells": 24, "bulk_margin": 1.0,
                     "intruder_margin": 1.0},
        "budget": {"particles": 1200, "intruders": 800, "dt": 0.02, "sample_every": 0.1,
                   "equilibration": 1.0, "duration": 2.4, "batches": 6, "seed": 5}}
HOMOGENEOUS = {"name": "rh", "system": {"d": 2, "M": 0.5, "phi": 0.1, "alpha": 0.9},
               "budget": {"particles": 800, "intruders": 800, "duration": 1.0,
                          "equilibration": 0.25}}


def _same(a: dict, b: dict) -> None:
    assert set(a) == set(b)
    for k in a:
        x, y = a[k], b[k]
        assert x == y or (isinstance(x, float) and math.isnan(x) and math.isnan(y)), k


@pytest.mark.parametrize("scene,cls", [(SLAB, SlabResult), (HOMOGENEOUS, Result)])
def test_reanalyse_reproduces_the_run_and_from_json_inverts_summary(tmp_path, scene, cls):
    r = simulate(scene, out=tmp_path, progress=False)
    assert isinstance(r, cls) and r.headline().startswith(scene["name"] + ": ")
    again = reanalyse(tmp_path / scene["name"])
    _same(again.summary(), r.summary())
    stored = json.loads((tmp_path / scene["name"] / "result.json").read_text())
    _same(json.loads(json.dumps(cls.from_json(stored).summary())), stored)


def test_reanalyse_window_is_the_last_batches(tmp_path):
    """The window of all 6 batches is the whole run; over the last 3 the trace holds 3
    batches and the numbers (the bulk is located on the window's pooled profile) differ; a
    window outside [2, batches] is a ValueError naming last_batches."""
    simulate(SLAB, out=tmp_path, progress=False)
    full = reanalyse(tmp_path / "rs")
    half = reanalyse(tmp_path / "rs", last_batches=3)
    _same(reanalyse(tmp_path / "rs", last_batches=6).summary(), full.summary())
    assert len(full.Lambda_trace) == 6 and len(half.Lambda_trace) == 3
    assert half.T != full.T and half.Lambda != full.Lambda
    for bad in (1, 7, 2.5):
        with pytest.raises(ValueError, match="last_batches"):
            reanalyse(tmp_path / "rs", last_batches=bad)
    with pytest.raises(ValueError, match="run_dir"):
        reanalyse(tmp_path / "nothing")


def test_slab_checkpoints_do_not_run_the_analysis(tmp_path, monkeypatch):
    """A checkpoint after every block (checkpoint_every tiny) saves the state only: the
    analysis runs once, at the end of the call, and its profiles.csv is written then."""
    from granseg.dsmc.slab import loop

    calls = []
    analyse = loop.analyse
    monkeypatch.setattr(loop, "analyse", lambda *a, **k: calls.append(1) or analyse(*a, **k))
    scene = {**SLAB, "budget": {**SLAB["budget"], "checkpoint_every": 1e-9}}
    simulate(scene, out=tmp_path, progress=False)
    assert len(calls) == 1
    text = (tmp_path / "rs" / "profiles.csv").read_text()
    rows = [x for x in text.splitlines() if not x.startswith("#")]  # '#': the units header
    assert len(rows) == 1 + 24 and text.endswith("\n")
