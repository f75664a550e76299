"""The samplers of the Enskog slab's collisions (enskog.sampler, granseg.dsmc.slab.sections).

* One place maps a scene to its sampler: "chunked" by default, "serial" by name; a bad name
  is refused naming the key; the chunks are >= 2 reach + 1 cells wide (even in the box).
* The chunked sampler (several chunks of cells, a stream each) keeps the Enskog rule: in a
  uniform periodic box its collision frequencies equal the homogeneous Enskog DSMC's and the
  collisional z-momentum across the planes is the Enskog collisional pressure
  2^(d-2) (1 + alpha) chi phi n T ((n1)) -- the references of tests/test_enskog_slab.py (1).
* Its numbers depend on the seed and the chunks only: interrupted and resumed from the
  checkpoint they are bit-identical, and 1 and 2 threads give the same numbers.
(The serial sampler re-running a stored scene bit for bit: tests/test_enskog_equilibrium.py.)
"""
import math

import numba
import numpy as np
import pytest

from granseg.dsmc import load_scene, simulate
from granseg.dsmc.slab.enskog import chunk_count
from granseg.dsmc.slab.sections import enskog_sampler
from granseg.dsmc.slab.setup import setup
from granseg.dsmc.slab.spec import spec_for
from granseg.reference_state import reference_state
from tests.reference.periodic_box import assert_box_matches_homogeneous

SY = {"d": 3, "M": 2.0, "omega": 2.0, "alpha": 0.8, "phi": 0.2}


def box(length=40.0, cells=160, sampler=None, **budget):
    sc = {"name": "sampler_box", "system": SY, "effects": {"dense": True},
          "observables": {"gamma": True},
          "geometry": {"kind": "periodic", "length": length, "cells": cells},
          "budget": {"particles": 4000, "intruders": 4000, "equilibration": 3.0,
                     "duration": 20.0, "seed": 3, "dt": 0.005, "batches": 20,
                     "sample_every": 0.2, "checkpoint_every": 1e9, **budget}}
    if sampler:
        sc["enskog"] = {"sampler": sampler}
    return sc


def test_scene_names_its_sampler_and_the_chunks_are_wide_enough():
    assert enskog_sampler(load_scene(box()).spec) == "chunked"  # the default, unnamed
    assert enskog_sampler(load_scene(box(sampler="serial")).spec) == "serial"
    assert spec_for(load_scene(box())).chunked
    assert not spec_for(load_scene(box(sampler="serial"))).chunked
    with pytest.raises(ValueError, match=r"enskog\.sampler"):
        load_scene(box(sampler="direct"))
    sc = load_scene(box())
    su = setup(sc)
    nch = chunk_count(sc, su.ncell, su.L)
    sig12 = 1.5 * 6 * 0.2 / math.pi  # sigma12 = sigma (1 + omega)/2 in the slab's units
    reach = int(sig12 / su.dz) + 1
    assert nch == 6 and su.ncell // nch >= 2 * reach + 1 and nch % 2 == 0
    assert chunk_count(load_scene(box(length=10.0, cells=40)), 40, su.L / 4) == 1


def test_chunked_box_has_the_enskog_rates():
    """Six chunks of 26-27 cells, 23/nu: gamma and both collision frequencies as the homogeneous
    Enskog DSMC (assert_box_matches_homogeneous), the collisional pressure within 3.5 errors
    and 2 % of 2^(d-2) (1 + alpha) chi phi nT."""
    res = simulate(box(), progress=False)
    hom = simulate({"name": "hom", "system": SY, "effects": {"dense": True},
                    "budget": {"particles": 4000, "intruders": 4000, "dt": 0.0025,
                               "sample_every": 0.2, "equilibration": 3.0, "duration": 10.0,
                               "batches": 10, "seed": 12}}, progress=False)
    assert "chunked_cells" in res.operators
    assert_box_matches_homogeneous(res, hom, gamma_rel_err=0.003)
    pr = res.profiles
    ref = reference_state(3, 2.0, 2.0, 0.2, 0.8)
    nT = float(np.mean(pr["n"] * pr["T"]))
    pc = pr["pzz_coll"][:-1]
    ratio = float(np.mean(pc)) / nT
    err = float(np.std(pc) / math.sqrt(pc.size)) / nT
    expect = 2.0 * 1.8 * ref.chi * 0.2
    assert abs(ratio - expect) < max(3.5 * err, 0.0) + 0.02 * expect


SMALL = box(particles=2000, intruders=2000, equilibration=1.0, duration=2.0, batches=4)


def _same(a, b):
    x, y = a.summary(), b.summary()
    x.pop("wall_time"), y.pop("wall_time")
    assert x == y
    for k, v in a.profiles.items():
        np.testing.assert_array_equal(b.profiles[k], v, err_msg=k)


def test_chunked_resume_is_bit_identical(tmp_path):
    whole = simulate(SMALL, progress=False)
    simulate(SMALL, out=tmp_path, progress=False, max_blocks=7)
    rest = simulate(SMALL, out=tmp_path, progress=False, resume=True)
    assert rest.complete
    _same(whole, rest)
    assert simulate(box(particles=2000, intruders=2000, equilibration=1.0, duration=2.0,
                        batches=4, sampler="serial"),
                    progress=False).collisions != whole.collisions  # another order of draws


@pytest.mark.skipif(numba.config.NUMBA_NUM_THREADS < 2, reason="needs NUMBA_NUM_THREADS >= 2")
def test_chunked_numbers_do_not_depend_on_the_thread_count(tmp_path):
    one = simulate(SMALL, progress=False, threads=1)
    two = simulate(SMALL, progress=False, threads=2)
    _same(one, two)
    simulate(SMALL, out=tmp_path, progress=False, max_blocks=5, threads=2)
    _same(one, simulate(SMALL, out=tmp_path, progress=False, resume=True, threads=1))
