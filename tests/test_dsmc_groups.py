"""Candidate groups (locality) and threads: the statistics of the grouped kernel equal those
of global candidate selection, repeated collisions are bounded, and runs are bit-identical
for any thread count and across a checkpoint/resume.

The global kernel (``budget.group_size = 0``: every candidate pair drawn from the whole gas)
is the previous algorithm; docs/DSMC.md ("Candidate groups") shows why the grouped one has
the same pair rates.
"""
import math

import numba
import numpy as np
import pytest

from granseg.dsmc import simulate


def point(group_size, **kw):
    sy = {"d": 3, "M": 2.0, "omega": 2.0, "phi": 0.2, "alpha": 0.8}
    sy.update(kw.pop("system", {}))
    return {"system": sy,
            "observables": {"D0": True, "msd_segment": 2.0, "msd_fit_from": 1.0,
                            **kw.pop("observables", {})},
            "budget": {"particles": 8000, "intruders": 8000, "duration": 24.0,
                       "equilibration": 1.0, "seed": 17, "group_size": group_size,
                       **kw.pop("budget", {})}}


def _agree(a, ea, b, eb, k=4.0):
    return abs(a - b) < k * math.hypot(ea, eb)


@pytest.mark.parametrize("system, D0", [
    ({}, True),  # the paper's point: spheres, M = 2, alpha = 0.8, phi = 0.2, omega = 2
    ({"d": 2, "M": 0.5, "omega": 1.0, "phi": 0.3, "alpha": 0.6}, False),  # disks, light
])
def test_grouped_statistics_equal_global_ones(system, D0):
    """gamma, D0* (spheres), zeta*, a2 and the collision frequencies of groups of 500
    (16 groups, 8x smaller than the default, regrouped every block) agree with global
    selection within 4 combined standard errors (different seeds: independent runs)."""
    obs = {"D0": D0}
    glob = simulate(point(0, system=system, observables=obs), progress=False)
    grp = simulate(point(500, system=system, observables=obs, budget={"seed": 18}),
                   progress=False)
    names = ("gamma", "zeta_star", "a2", "a2_intruder", "T") + (("D0_star",) if D0 else ())
    for name in names:
        a, b = getattr(glob, name), getattr(grp, name)
        ea, eb = getattr(glob, name + "_err"), getattr(grp, name + "_err")
        assert _agree(a, ea, b, eb), (name, a, ea, b, eb)
    for name, n in (("nu_coll_gas", "coll_gg"), ("nu_coll_intruder", "coll_ig")):
        # counting error 1/sqrt(collisions); nu_coll ~ chi sqrt(T) / nu(T) carries no T error
        # at fixed T, but T itself fluctuates: allow the relative error of T as well
        a, b = getattr(glob, name), getattr(grp, name)
        na = glob.timeseries[n][-1] - glob.timeseries[n][0]
        rel = 4 * math.sqrt(2 / na) + 4 * math.hypot(glob.T_err / glob.T, grp.T_err / grp.T)
        assert abs(a / b - 1) < rel, (name, a, b, rel)


@pytest.mark.parametrize("S", [40, 160])
def test_repeated_collisions_are_bounded_by_the_group_size(S):
    """A repeated collision (the pair's previous collisions were with each other) needs the
    pair to meet again before either meets anyone else: of the ~2(S-1) pairs open to the
    two particles, about one is theirs, weighted by its relative speed |g| (the measure of
    the accepted pairs: <g^2>/<g>^2 = 3 pi/8 for a Maxwellian), so the fraction is about
    (3 pi/8)/(2(S-1)) ~ 0.6/(S-1), less when regrouping or inelasticity intervene. Assert
    it lies in [0.1, 1]/(S-1) -- the effect scales as 1/S -- and that the global kernel's
    fraction is below 1/(N-1) with N = 4000 (at the default group size 4096, ~1.5e-4)."""
    gas_only = {"observables": {"D0": False, "gamma": False, "cooling_rate": False,
                                "recollisions": True},
                "budget": {"particles": 4000, "intruders": 0, "duration": 2.0,
                           "equilibration": 0.0}}
    res = simulate(point(S, **gas_only), progress=False)
    f, n = res.recollision_fraction, res.timeseries["coll_gg"][-1]
    assert 0.1 / (S - 1) - 4 * math.sqrt(f / n) < f < 1.0 / (S - 1) + 4 * math.sqrt(f / n), f
    glob = simulate(point(0, **gas_only), progress=False)
    fg = glob.recollision_fraction
    assert fg < 1.0 / (4000 - 1) + 4 * math.sqrt(fg / n), fg


needs_two = pytest.mark.skipif(numba.config.NUMBA_NUM_THREADS < 2,
                               reason="needs NUMBA_NUM_THREADS >= 2")

SMALL = {"name": "threads", "system": {"d": 3, "M": 0.5, "omega": 2.0, "phi": 0.2, "alpha": 0.8},
         "observables": {"D0": True, "msd_segment": 1.0, "msd_fit_from": 0.5},
         "budget": {"particles": 3000, "intruders": 3000, "duration": 2.0,
                    "equilibration": 0.5, "seed": 5, "group_size": 500}}


@needs_two
def test_threaded_resume_is_bit_identical_and_thread_count_free(tmp_path):
    """6 groups on 2 threads, interrupted twice and resumed on 1 and then 2 threads, equal
    an uninterrupted run on 2 threads and one on 1 thread, bit for bit."""
    two = simulate(SMALL, out=tmp_path / "a", progress=False, threads=2)
    one = simulate(SMALL, progress=False, threads=1)
    simulate(SMALL, out=tmp_path / "b", progress=False, max_blocks=3, threads=2)
    simulate(SMALL, out=tmp_path / "b", progress=False, max_blocks=2, resume=True, threads=1)
    rest = simulate(SMALL, out=tmp_path / "b", progress=False, resume=True, threads=2)
    assert rest.complete
    for other in (one, rest):
        for k, v in two.timeseries.items():
            np.testing.assert_array_equal(other.timeseries[k], v, err_msg=k)
        a, b = two.summary(), other.summary()
        a.pop("wall_time"), b.pop("wall_time")
        assert a == b


def test_bad_thread_count_is_rejected_by_name():
    for bad in (0, -1, 10 ** 6, 1.5, True):
        with pytest.raises(ValueError, match=r"--threads = .* allowed: an integer in \[1, "):
            simulate(SMALL, progress=False, threads=bad, max_blocks=0)
