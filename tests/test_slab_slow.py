"""Slow physics checks of the slab DSMC (pytest -m slow; minutes each on one core).

(1) Elastic Fourier flow: kappa' = -q/(sqrt(T) dT/dz) against Chapman-Enskog for rigid
    spheres. First approximation kappa_1 = (75/64) (k/sigma^2) (kT/(pi m))^(1/2) (C&C ch. 10);
    the Sonine series converges to kappa = 1.02522 kappa_1 (C&C table; the second
    approximation gives 1.025), so the higher orders are a +2.5 % correction. The DSMC's own
    cell-size error is ~ (32/(225 pi))(dz/lambda)^2 (Alexander, Garcia & Alder 1998), 0.2 % at
    dz = lambda/5 (cold side; the in-cell transfer it comes from is seen at that size as the
    cell sample's flux falling 0.5 % short of the crossings at dz = lambda/3, 0.1 % at
    lambda/6: docs/findings/F16.md), the time-step error ~0.1 % at c dt/lambda = 0.1.
(3) Elastic light tracer, no thermostat, from two starting profiles either side of the
    answer (Lambda_start = 0 and 2 Lambda[6]): both end at the converged Sonine value (order 6,
    the classical rigid-sphere tracer value), with errors small enough to exclude the second
    Sonine by > 5 sigma.
(5) Linear response: halving d ln T/dz leaves that Lambda unchanged, at half the error bound
    of the default test.
(6) Gravity at phi = 0, g* ~ -1.7: sign(Lambda) = sign(gamma - M) by > 5 sigma, with the
    measured Lambda within 3.5 sigma + 10 % of the second Sonine's at the bulk-mean g* (the
    10 %: g* varies along the slab, so the fit and the mean-g* theory weigh it differently).
Scenes: granseg.campaigns.slab_checks, budget "long" (what python -m tools.slab_checks stores).
"""
import math

import pytest

from granseg.dsmc import simulate
from granseg.campaigns import slab_checks

pytestmark = pytest.mark.slow

WALLS = {"T_bottom": 0.8, "T_top": 0.3}


def slab(name, system, budget, walls=WALLS, g=0.0, thermostat=False, length=40.0, cells=200,
         start=0.0):
    return {"name": name, "system": {"d": 3, **system},
            "effects": {"thermostat": thermostat, "dense": False},
            "observables": {"gamma": budget.get("intruders", 1) > 0},
            "geometry": {"kind": "slab", "length": length, "cells": cells,
                         "intruder_start_lambda": start}, "walls": walls,
            "field": {"g": g},
            "budget": {"dt": 0.02, "sample_every": 0.2, "batches": 32, "checkpoint_every": 1e9,
                       **budget}}


def test_fourier_conductivity_is_chapman_enskog():
    """kappa' within 3 sigma (or 2 %) of Chapman-Enskog with sigma < 1.5 %. 300/nu gave
    sigma = 2.1 % (kappa' = 0.680 +- 0.015), so the run is 900/nu (batches of the same
    9.4/nu): 0.6810 +- 0.0090 against 0.6778 at this seed."""
    r = simulate(slab("kappa", {"alpha": 1.0},
                      {"particles": 40000, "intruders": 0, "equilibration": 60.0,
                       "duration": 900.0, "batches": 96, "seed": 41}), progress=False)
    kappa_ce = 1.02522 * 75.0 / (64.0 * math.sqrt(math.pi))
    assert r.kappa_err < 0.015 * kappa_ce
    assert abs(r.kappa - kappa_ce) < max(3.0 * r.kappa_err, 0.02 * kappa_ce)
    # the cell sample reads the same flux within its (larger) noise; the walls agree
    assert abs(r.q_snapshot - r.q_planes) < 3.5 * math.hypot(r.q_snapshot_err, r.q_planes_err)
    assert abs(r.q_wall_bottom / r.q_planes - 1) < 0.02


def _tracer(seed, start, walls=slab_checks.WALLS):
    return simulate(slab_checks.elastic_tracer("long", seed=seed, start=start, walls=walls),
                    progress=False)


@pytest.fixture(scope="module")
def tracer_from_0():
    """The full-gradient run started at Lambda = 0 (checks 3 and 5 share it)."""
    return _tracer(8301, 0.0)


def test_elastic_tracer_lambda_from_both_sides(tracer_from_0):
    """Lambda of the last third (300/nu, after ~20 relaxation times) of the runs started at
    0 and at 2 Lambda[6]: each within 3.5 sigma of Lambda[6], the two within 3.5 combined
    sigma of each other, sigma < 0.008; the second Sonine > 5 sigma away."""
    sy = slab_checks.LIGHT_TRACER
    conv = slab_checks.theory(sy, slab_checks.CONVERGED_ORDER)
    lam2 = slab_checks.theory(sy, 2)
    runs = [tracer_from_0, _tracer(8302, round(2 * conv, 4))]
    for r in runs:
        assert r.Lambda_last_err < 0.008
        assert abs(r.Lambda_last - conv) < 3.5 * r.Lambda_last_err
        assert abs(r.Lambda_last - lam2) > 5.0 * r.Lambda_last_err
    a, b = runs
    assert abs(a.Lambda_last - b.Lambda_last) < 3.5 * math.hypot(a.Lambda_last_err,
                                                                 b.Lambda_last_err)


def test_halving_the_gradient_leaves_lambda_unchanged(tracer_from_0):
    """Last thirds of the full- and half-gradient runs (both started at 0): agree within 3.5
    combined sigma, sigma_combined < 0.015."""
    full = tracer_from_0
    half = _tracer(8303, 0.0, walls=slab_checks.HALF_WALLS)
    err = math.hypot(full.Lambda_last_err, half.Lambda_last_err)
    assert err < 0.015
    assert abs(full.Lambda_last - half.Lambda_last) < 3.5 * err
    assert half.dlnT == pytest.approx(full.dlnT / 2, rel=0.1)


@pytest.mark.parametrize("k", [0, 1])
def test_strong_gravity_sign_follows_gamma_minus_M(k):
    """The default test's assertions at 5 sigma, and the measured Lambda near the second
    Sonine's at the bulk-mean g*."""
    r = simulate(slab_checks.strong_gravity(k, "long", seed=8304 + k, start=0.0),
                 progress=False)
    assert not slab_checks.gravity_sign_failures(r, k, sigmas=5.0)
    lam2 = r.Lambda_theory["2"]
    assert abs(r.Lambda - lam2) < 3.5 * r.Lambda_err + 0.1 * abs(lam2)
