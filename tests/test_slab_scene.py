"""Slab scenes: validation of [geometry], [walls], [field], kernels with only their operators,
and checkpoints that resume bit-identically."""
import json

import numpy as np
import pytest

from granseg.dsmc import load_scene, simulate
from granseg.dsmc.kernels import render
from granseg.dsmc.slab.spec import spec_for

SMALL = {"name": "slab_small", "system": {"d": 3, "M": 2.0, "omega": 1.3, "alpha": 0.8},
         "effects": {"dense": False},
         "geometry": {"kind": "slab", "length": 12.0, "cells": 24},
         "walls": {"T_bottom": 0.7, "T_top": 0.4}, "field": {"g": 0.01},
         "budget": {"particles": 1200, "intruders": 800, "dt": 0.02, "sample_every": 0.1,
                    "equilibration": 1.0, "duration": 2.0, "batches": 4, "seed": 5,
                    "checkpoint_every": 1e-6}}


def _with(**kv):
    raw = json.loads(json.dumps(SMALL))
    for key, val in kv.items():
        sec, k = key.split("__")
        raw.setdefault(sec, {})[k] = val
    return raw


@pytest.mark.parametrize("key,value,match", [
    ("geometry__kind", "torus", "geometry.kind"),
    ("geometry__cells", 2, "geometry.cells"),
    ("geometry__length", float("inf"), "geometry.length"),
    ("walls__T_top", 0.9, "walls.T_bottom"),
    ("walls__T_bottom", -1.0, "walls.T_bottom"),
    ("field__g", -0.1, "field.g"),
    ("observables__D0", True, "observables.D0"),
    ("budget__particles", 30, "budget.particles"),
    ("geometry__colour", 1, "geometry.colour"),
    ("geometry__intruder_start_lambda", 11.0, "geometry.intruder_start_lambda"),
])
def test_bad_slab_input_names_the_key(key, value, match):
    with pytest.raises(ValueError, match=match.replace(".", r"\.")):
        load_scene(_with(**{key: value}))


def test_periodic_with_gravity_is_refused():
    """(A dense slab, effects.dense with phi > 0, runs the spatial Enskog collisions:
    tests/test_enskog_slab.py.)"""
    with pytest.raises(ValueError, match=r"field\.g"):
        load_scene(_with(geometry__kind="periodic"))


def test_homogeneous_scene_has_no_slab_sections_and_set_reaches_them():
    assert "geometry" not in load_scene("fign2").to_dict()
    sc = load_scene(SMALL, {"geometry.cells": 30, "walls.T_top": 0.3})
    assert sc.geometry == "slab" and sc["geometry"]["cells"] == 30 and sc["walls"]["T_top"] == 0.3


def test_kernel_has_only_the_operators_named():
    """No kick code without the thermostat, no gravity half steps without a field, no wall
    emission in a periodic box, no intruder loop without intruders."""
    full = spec_for(load_scene(SMALL))
    assert {"local_thermostat_kicks", "gravity", "diffuse_walls", "intruder_gas_collisions"} \
        <= set(full.operators)
    src = render(full)
    assert "white-noise half kick" in src and "hg = " in src and "diffuse thermal wall" in src
    bare = spec_for(load_scene(_with(system__alpha=1.0, field__g=0.0, geometry__kind="periodic",
                                     observables__gamma=False, budget__intruders=0)))
    assert bare.operators == ["cell_sort", "gas_gas_collisions", "free_flight", "periodic_z"]
    src = render(bare)
    for absent in ("white-noise half kick", "hg = ", "diffuse thermal wall", "intr[i, 0] -=",
                   "tally[k, 0] += ek"):
        assert absent not in src


def test_slab_resume_is_bit_identical(tmp_path):
    full = simulate(SMALL, out=tmp_path / "a", progress=False)
    part = simulate(SMALL, out=tmp_path / "b", progress=False, max_blocks=7)
    assert not part.complete and not (tmp_path / "b" / "slab_small" / "result.json").exists()
    rest = simulate(SMALL, out=tmp_path / "b", progress=False, resume=True)
    assert rest.complete and rest.steps == full.steps
    a, b = full.summary(), rest.summary()
    a.pop("wall_time"), b.pop("wall_time")
    assert a == b
    for k, v in full.profiles.items():
        np.testing.assert_array_equal(rest.profiles[k], v, err_msg=k)
    lines = [x for x in (tmp_path / "b" / "slab_small" / "profiles.csv").read_text().splitlines()
             if not x.startswith("#")]  # the comment lines state the units
    assert lines[0].startswith("z,lambda,n,n_err") and len(lines) == 1 + 24
    assert json.loads((tmp_path / "b" / "slab_small" / "result.json").read_text())["Lambda"] \
        == full.Lambda


def test_slab_extension_is_bit_identical(tmp_path):
    """A finished run extended (duration and batches doubled: batches as long as before) is
    the run made at the longer budget from the start; another batch length is refused."""
    longer = _with(budget__duration=4.0, budget__batches=8)
    full = simulate(longer, out=tmp_path / "a", progress=False)
    short = simulate(SMALL, out=tmp_path / "b", progress=False)
    assert short.complete
    ext = simulate(longer, out=tmp_path / "b", progress=False, resume=True)
    assert ext.complete and ext.steps == full.steps
    a, b = full.summary(), ext.summary()
    a.pop("wall_time"), b.pop("wall_time")
    assert a == b
    with pytest.raises(ValueError, match="budget.batches"):
        simulate(_with(budget__duration=6.0, budget__batches=10), out=tmp_path / "b",
                 progress=False, resume=True)
