"""Candidate groups (locality) and threads: the statistics of the grouped kernel equal those
of global candidate selection, repeated collisions are bounded, and runs are bit-identical
for any thread count and across a checkpoint/resume.

The global kernel (``budget.group_size = 0``: every candidate pair drawn from the whole gas)
is the previous algorithm; docs/DSMC.md ("Candidate groups") shows why the grouped one has
the same pair rates: every gas particle joins a uniformly random group at each regrouping,
independently of the others, so the group sizes are multinomial, and each group's
candidate number follows from its own size.
"""
import math

import numba
import numpy as np
import pytest
from scipy.stats import binom

from granseg.dsmc import load_scene, simulate
from granseg.dsmc.homogeneous.spec import spec_for
from granseg.dsmc.kernels import load
from granseg.dsmc.homogeneous.layout import gas_row
from granseg.dsmc.rng import streams
from granseg.dsmc.homogeneous.setup import group_bounds, pair_rate_factors, regroup_chunks, setup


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


def test_regrouping_is_a_uniform_independent_assignment():
    """The kernel's regroup: each output is a permutation of the rows with boundaries gb; a
    row's new group is uniform (1/G) whatever its old group, a given pair shares a group
    with probability 1/G, and the group sizes have the binomial mean N/G and variance
    N (1/G)(1 - 1/G) -- chained over many regroupings (4 sigma)."""
    N, G, reps = 60, 4, 4000
    kern = load(spec_for(load_scene(SMALL)))
    C = regroup_chunks(G)
    gas = np.zeros((N, gas_row(3).width))
    gas[:, 0] = np.arange(N)
    out, gb = np.empty_like(gas), group_bounds(N, G)
    dest, cnt, rng = np.empty(N, np.int32), np.empty((C, G), np.int64), streams(11, C)
    group_of = np.repeat(np.arange(G), np.diff(gb))
    moved = np.zeros((G, G))
    same_pair, sizes = 0, []
    for _ in range(reps):
        old = np.empty(N, np.int64)
        old[gas[:, 0].astype(int)] = group_of
        kern.regroup(gas, out, gb, dest, cnt, rng)
        gas, out = out, gas
        assert gb[0] == 0 and gb[-1] == N and np.all(np.diff(gb) >= 0)
        assert np.array_equal(np.sort(gas[:, 0]), np.arange(N))
        group_of = np.repeat(np.arange(G), np.diff(gb))
        new = np.empty(N, np.int64)
        new[gas[:, 0].astype(int)] = group_of
        np.add.at(moved, (old, new), 1)
        same_pair += new[0] == new[1]
        sizes.extend(np.diff(gb))
    frac = moved / moved.sum(axis=1, keepdims=True)  # P(new group | old group)
    n_row = moved.sum(axis=1, keepdims=True)
    assert np.all(np.abs(frac - 1 / G) < 4 * np.sqrt((1 / G) * (1 - 1 / G) / n_row)), frac
    p = same_pair / reps
    assert abs(p - 1 / G) < 4 * math.sqrt((1 / G) * (1 - 1 / G) / reps), p
    sizes = np.asarray(sizes, float)
    var = N * (1 / G) * (1 - 1 / G)
    assert abs(sizes.mean() - N / G) < 4 * math.sqrt(var / (G * reps)) + 1e-12
    assert abs(sizes.var() / var - 1) < 4 * math.sqrt(2 / reps)


@pytest.mark.parametrize("N, G", [(10, 3), (50, 7), (400, 200), (4000, 100)])
def test_pair_rate_factors_make_the_grouped_pair_rates_global(N, G):
    """Summed over the binomial law of the other particles' groups (an independent
    computation of the closed form in setup.pair_rate_factors): a gas pair shares a group
    with probability 1/G and then meets at the rate 1/(S - 1) of a group of S; an intruder
    meets a given gas particle with probability 1/G times 1/S. With the factors these are
    1/(N - 1) and 1/N, the pair rates of global selection."""
    fgg, fig = pair_rate_factors(N, G)
    k = np.arange(N + 1)
    gg = fgg / G * np.sum(binom.pmf(k[:N - 1], N - 2, 1 / G) / (k[:N - 1] + 1))
    ig = fig / G * np.sum(binom.pmf(k[:N], N - 1, 1 / G) / (k[:N] + 1))
    assert gg == pytest.approx(1 / (N - 1), rel=1e-12)
    assert ig == pytest.approx(1 / N, rel=1e-12)
    assert pair_rate_factors(N, 1) == (1.0, 1.0)


def test_tiny_groups_keep_the_exact_enskog_collision_frequencies():
    """Groups of 2 on average (1000 groups of 2000 gas particles), redrawn every step: 13 %
    of the gas particles and 13 % of the intruders' groups have no partner, which the
    pair-rate factors make up for; the collision frequencies of the elastic, Maxwellian
    gas must still be the exact Enskog ones (Chapman & Cowling, sec. 16.3, times chi:
    4 n sigma^2 chi sqrt(pi T/m) per gas particle; the intruder's with sigma12, chi0 and
    2T/m -> T/m + T0/m0). Without the factors both would be 13-14 % low."""
    M, om, phi = 0.25, 1.5, 0.3
    sc = load_scene({"system": {"d": 3, "M": M, "omega": om, "phi": phi, "alpha": 1.0},
                     "observables": {"cooling_rate": False},
                     "budget": {"particles": 2000, "intruders": 2000, "duration": 0.6,
                                "equilibration": 0.05, "sample_every": 2.5e-4,
                                "group_size": 2, "regroup_every": 2.5e-4, "seed": 4}})
    su = setup(sc)
    assert su.groups == 1000 and su.blocks_per_regroup == 1 and su.steps_per_block == 1
    res = simulate(sc, progress=False, threads=1)  # 2600 one-step blocks: no thread start-ups
    nu = math.sqrt(2 * res.T)
    gas = 4 * math.sqrt(math.pi) * su.chi * math.sqrt(res.T) / nu
    intr = 4 * math.sqrt(math.pi) * su.chi0 * ((1 + om) / 2) ** 2 * math.sqrt(
        (res.T + res.gamma * res.T / M) / 2) / nu
    n_gg = res.timeseries["coll_gg"][-1] - res.timeseries["coll_gg"][0]
    n_ig = res.timeseries["coll_ig"][-1] - res.timeseries["coll_ig"][0]
    assert abs(res.nu_coll_gas / gas - 1) < 4 / math.sqrt(n_gg), (res.nu_coll_gas, gas)
    assert abs(res.nu_coll_intruder / intr - 1) < 4 / math.sqrt(n_ig) + 2.5 * res.gamma_err


@pytest.mark.parametrize("S", [40, 160])
def test_repeated_collisions_are_bounded_by_the_group_size(S):
    """A repeated collision (the pair's previous collisions were with each other) needs the
    pair to meet again before either meets anyone else: of the ~2(S-1) pairs open to the
    two particles, about one is theirs, weighted by its relative speed |g| (the measure of
    the accepted pairs: <g^2>/<g>^2 = 3 pi/8 for a Maxwellian), so the fraction is about
    (3 pi/8)/(2(S-1)) ~ 0.6/(S-1), less when regrouping or inelasticity intervene. The
    group sizes S_g vary (binomial about S = N/G, relative spread S^(-1/2)); a collision
    happens in group g with weight ~S_g, so the mean fraction is 0.6 <S_g/(S_g-1)>/<S_g>,
    0.6/(S-1) up to O(S^-2). Assert it lies in [0.1, 1]/(S-1) -- the effect scales as 1/S
    -- and that the global kernel's fraction is below 1/(N-1) with N = 4000 (at the
    default group size 4096, ~1.5e-4)."""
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
