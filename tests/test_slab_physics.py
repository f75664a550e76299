"""Checks of the slab DSMC against physics (small, seeded runs; errors are one standard error
from re-blocked batch jackknives, see granseg.dsmc.slab.profiles).

Default run (each well under 20 s on one free core):
* periodic box = homogeneous DSMC: gamma and the collision frequencies per particle agree
  with granseg.dsmc.simulate at the same point, and identical intruders have gamma = 1 to
  1e-3 (the interleaving of collision kinds and the symmetric kick split);
* null test: mechanically equivalent intruders segregate by Lambda = 0 within errors,
  elastic without gravity and inelastic with gravity;
* energy bookkeeping: the heat the walls exchange equals the energy crossing the bulk
  planes, up to the (bounded) change of the energy content over the run.
* check 3: the elastic light tracer's Lambda equals the classical (converged Sonine) value
  and is resolved from the second Sonine's;
* check 5: halving d ln T/dz leaves that Lambda unchanged;
* check 6: at phi = 0 and g* ~ -1.7 the sign of Lambda is that of gamma - M.
The scenes of checks 3, 5, 6 are in granseg.campaigns.slab_checks (budget "fast" here, "long" in
tests/test_slab_slow.py and tools/slab_checks.py). The Fourier conductivity and the long
versions are in tests/test_slab_slow.py behind the slow marker.
"""
import math

import pytest

from granseg.dsmc import simulate
from granseg.campaigns import slab_checks
from tests.reference.periodic_box import assert_box_matches_homogeneous

BUDGET = {"dt": 0.02, "sample_every": 0.2, "batches": 32, "checkpoint_every": 1e9}


def scene(name, system, geometry, budget, effects=None, walls=None, field=None):
    out = {"name": name, "system": {"d": 3, **system},
           "effects": {"dense": False, **(effects or {})},
           "observables": {"gamma": budget.get("intruders", 1) > 0}, "geometry": geometry,
           "budget": {**BUDGET, **budget}}
    if walls:
        out["walls"] = walls
    if field:
        out["field"] = field
    return out


@pytest.mark.parametrize("d", [3, 2])
def test_periodic_box_equals_homogeneous_dsmc(d):
    """(4): same gamma (within 3.5 combined errors) and collision frequencies (1 %: each
    count is ~1e6, the frequencies fluctuate with T by less than 0.3 %). Both at small time
    steps: each scheme's gamma has its own O(dt) error (about -0.5 % for the homogeneous
    kernel's gas-then-intruder order and +0.5 % for the slab's interleaved one at
    dt = 0.02/nu, docs/findings/F10.md), which cancel neither here nor in general."""
    sy = {"d": d, "M": 2.0, "omega": 1.3, "alpha": 0.7, "phi": 0.0}
    box = simulate(scene("box", sy, {"kind": "periodic", "length": 10.0, "cells": 30},
                         {"particles": 4000, "intruders": 4000, "equilibration": 5.0,
                          "duration": 30.0, "seed": 11, "dt": 0.005}), progress=False)
    hom = simulate({"name": "hom", "system": sy, "effects": {"dense": False},
                    "budget": {"particles": 4000, "intruders": 4000, "dt": 0.0025,
                               "sample_every": 0.2, "equilibration": 5.0, "duration": 30.0,
                               "batches": 10, "seed": 12}}, progress=False)
    assert_box_matches_homogeneous(box, hom, gamma_rel_err=0.005)


def identical_in_box(duration: float, seed: int):
    return simulate(scene("same", {"M": 1.0, "omega": 1.0, "alpha": 0.7},
                          {"kind": "periodic", "length": 10.0, "cells": 30},
                          {"particles": 30000, "intruders": 30000, "equilibration": 5.0,
                           "duration": duration, "seed": seed}), progress=False)


def test_identical_intruders_have_gamma_one():
    """Identical intruders (M = omega = 1, alpha0 = alpha = 0.7) in the heated periodic box:
    |gamma - 1| < 3 sigma with sigma < 1e-3. A kick-then-gas-then-intruder ordering biases
    this by ~ -0.8 % (the intruders always meet a gas that has just cooled)."""
    r = identical_in_box(30.0, 13)
    assert r.gamma_err < 1e-3
    assert abs(r.gamma - 1.0) < 3.0 * r.gamma_err


@pytest.mark.slow
def test_identical_intruders_have_gamma_one_to_1e3():
    """As above with 13x the statistics: sigma < 3.4e-4, so gamma = 1 to 1e-3 at 3 sigma.
    (240/nu, 8x, gave sigma = 3.8e-4 at this seed, gamma - 1 = +3.2e-4: the re-blocked error
    falls slower than 1/sqrt(t) there; 400/nu gives 1.00031 +- 0.00023.)"""
    r = identical_in_box(400.0, 14)
    assert r.gamma_err < 3.4e-4
    assert abs(r.gamma - 1.0) < 3.0 * r.gamma_err


SMALL_SLAB = {"kind": "slab", "length": 20.0, "cells": 80}
WALLS = {"T_bottom": 0.8, "T_top": 0.3}


@pytest.mark.parametrize("alpha,g", [(1.0, 0.0), (0.7, 0.02)])
def test_null_mechanically_equivalent_intruders(alpha, g):
    """(2): Lambda = 0 within 3.5 sigma (sigma < 0.06, so a Lambda of the size of the
    second Sonine's 0.1-0.2 would show) and gamma = 1 within 3.5 sigma. (The status is not
    asserted: in this short run the first-vs-last-third relaxation test can flag noise.)"""
    r = simulate(scene("null", {"M": 1.0, "omega": 1.0, "alpha": alpha}, SMALL_SLAB,
                       {"particles": 8000, "intruders": 12000, "equilibration": 40.0,
                        "duration": 100.0, "seed": 21}, walls=WALLS, field={"g": g}),
                 progress=False)
    assert r.Lambda_err < 0.06
    assert abs(r.Lambda) < 3.5 * r.Lambda_err
    assert abs(r.gamma - 1.0) < 3.5 * r.gamma_err
    assert r.Lambda_theory["1"] == pytest.approx(0.0, abs=1e-12)
    assert r.Lambda_theory["2"] == pytest.approx(0.0, abs=1e-12)
    if g:
        assert r.gstar < 0


def test_wall_heat_equals_plane_crossings():
    """(1), bookkeeping: in an elastic Fourier flow the energy the bottom wall gives, the
    energy the top wall takes and the energy crossing the bulk planes per unit area and time
    differ only by the change of the energy content, |dE| < 4 sqrt(N d/2) T_bottom per
    A t (four times the canonical spread of the kinetic energy at the hottest temperature);
    the flux runs hot to cold and is much larger than that bound."""
    N = 6000
    r = simulate(scene("fourier", {"alpha": 1.0}, SMALL_SLAB,
                       {"particles": N, "intruders": 0, "equilibration": 20.0,
                        "duration": 60.0, "seed": 31}, effects={"thermostat": False},
                       walls=WALLS), progress=False)
    length = 20.0 / (math.sqrt(2) * math.pi)
    area, tprod = N / length, 60.0
    bound = 4 * math.sqrt(N * 1.5) * WALLS["T_bottom"] / (area * tprod)
    assert r.q_planes > 10 * bound
    assert abs(r.q_wall_bottom - r.q_planes) < bound
    assert abs(r.q_wall_top - r.q_planes) < bound


@pytest.fixture(scope="module")
def light_tracer():
    """Check 3's run (also check 5's full gradient). The intruders start from the second
    Sonine's profile: what remains of the start biases Lambda toward Lambda[2], i.e. against
    both assertions of check 3 (and equally in both runs of check 5)."""
    start = round(slab_checks.theory(slab_checks.LIGHT_TRACER, 2), 4)
    return start, simulate(slab_checks.elastic_tracer("fast", seed=51, start=start),
                           progress=False)


def test_elastic_tracer_lambda_is_the_classical_value(light_tracer):
    """(3): elastic light tracer (sigma0/sigma = 1/2, m0/m = 1/8), no thermostat: Lambda
    within 3.5 sigma of the converged Sonine value (order 6, = the classical rigid-sphere
    thermal diffusion factor of a dilute tracer; its remainder, ~0.002, is < sigma/4), with
    sigma < 0.015 (3.3 % of Lambda; measured 0.010 at this seed, 0.005-0.010 at others); the
    second Sonine's Lambda, 16 % smaller (0.071 away), lies > 3.5 sigma away. gamma = 1 within 1 %: elastic, but in a gradient T0/T - 1 is of second order
    in the intruder's Knudsen number (its persistence length ~2.5 lambda times d ln T/dz,
    ~0.1 here: ~1 %; the long run measures 0.9977 +- 0.0004)."""
    start, r = light_tracer
    sy = slab_checks.LIGHT_TRACER
    lam_conv = slab_checks.theory(sy, slab_checks.CONVERGED_ORDER)
    lam2 = slab_checks.theory(sy, 2)
    assert r.Lambda_err < 0.015
    assert abs(r.Lambda - lam_conv) < 3.5 * r.Lambda_err
    assert abs(r.Lambda - lam2) > 3.5 * r.Lambda_err
    assert abs(r.gamma - 1.0) < 0.01
    assert r.lambda_grad_max < 0.06


def test_halving_the_gradient_leaves_lambda_unchanged(light_tracer):
    """(5): the same tracer with T_top 0.25 -> 0.5 (d ln T/dz halved, same slab): the two
    Lambda agree within 3.5 combined sigma, sigma_combined < 0.025 (measured 0.017: a
    change of 0.06, 13 % of Lambda, would fail). The bulk's ln T drop halves (10 %)."""
    start, full = light_tracer
    half = simulate(slab_checks.elastic_tracer("fast", seed=52, start=start,
                                               walls=slab_checks.HALF_WALLS), progress=False)
    err = math.hypot(full.Lambda_err, half.Lambda_err)
    assert err < 0.025
    assert abs(full.Lambda - half.Lambda) < 3.5 * err
    assert half.dlnT == pytest.approx(full.dlnT / 2, rel=0.1)


@pytest.mark.parametrize("k", [0, 1])
def test_strong_gravity_sign_follows_gamma_minus_M(k):
    """(6): phi = 0, g* ~ -1.7, alpha = alpha0 = 0.7, omega = 1, M = 1/2 and 2 (either side
    of gamma = M): sign(Lambda) = sign(gamma - M) by > 3.5 sigma, with gamma and g* measured.
    At g* = 0 the theory's sign is the opposite one, so gravity set the sign; the intruders
    start from the gas profile (Lambda = 0)."""
    r = simulate(slab_checks.strong_gravity(k, "fast", seed=61 + k, start=0.0), progress=False)
    assert not slab_checks.gravity_sign_failures(r, k, sigmas=3.5)
