"""Checkpoints: an interrupted and resumed run is bit-identical to an uninterrupted one."""
import json

import numpy as np
import pytest

from granseg.dsmc import simulate

SCENE = {"name": "ckpt", "system": {"d": 3, "M": 0.5, "omega": 2.0, "phi": 0.2, "alpha": 0.8},
         "observables": {"D0": True, "msd_segment": 1.0, "msd_fit_from": 0.5},
         "budget": {"particles": 1500, "intruders": 1500, "duration": 3.0, "equilibration": 0.5,
                    "sample_every": 0.25, "seed": 3}}


def test_resume_is_bit_identical(tmp_path):
    full = simulate(SCENE, out=tmp_path / "a", progress=False)
    part = simulate(SCENE, out=tmp_path / "b", progress=False, max_blocks=5)
    assert not part.complete and (tmp_path / "b" / "ckpt" / "checkpoint.npz").exists()
    assert not (tmp_path / "b" / "ckpt" / "result.json").exists()
    part = simulate(SCENE, out=tmp_path / "b", progress=False, max_blocks=4, resume=True)
    rest = simulate(SCENE, out=tmp_path / "b", progress=False, resume=True)
    assert rest.complete and rest.steps == full.steps
    for k, v in full.timeseries.items():
        np.testing.assert_array_equal(rest.timeseries[k], v, err_msg=k)
    a, b = full.summary(), rest.summary()
    a.pop("wall_time"), b.pop("wall_time")
    assert a == b
    # the files written as the run goes
    res = json.loads((tmp_path / "b" / "ckpt" / "result.json").read_text())
    assert res["gamma"] == full.gamma and res["D0_star"] == full.D0_star
    lines = (tmp_path / "b" / "ckpt" / "timeseries.csv").read_text().splitlines()
    assert lines[0].startswith("t,phase,T,T0,gamma") and len(lines) == 1 + full.timeseries["t"].size
    row = lines[-1].split(",")
    assert row[1] == "prod" and float(row[2]) == full.timeseries["T"][-1]  # plain numbers


def test_checkpoint_of_another_scene_is_refused(tmp_path):
    simulate(SCENE, out=tmp_path, progress=False, max_blocks=1)
    other = {**SCENE, "budget": {**SCENE["budget"], "seed": 4}}
    with pytest.raises(ValueError, match="different scene"):
        simulate(other, out=tmp_path, progress=False, resume=True)
