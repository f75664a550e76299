"""Slow physics checks of the slab DSMC (pytest -m slow; minutes each on one core).

(1) Elastic Fourier flow: kappa' = -q/(sqrt(T) dT/dz) against Chapman-Enskog for rigid
    spheres. First approximation kappa_1 = (75/64) (k/sigma^2) (kT/(pi m))^(1/2) (C&C ch. 10);
    the Sonine series converges to kappa = 1.02522 kappa_1 (C&C table; the second
    approximation gives 1.025), so the higher orders are a +2.5 % correction. The DSMC's own
    cell-size error is ~ (32/225)(dz/lambda)^2 (Alexander, Garcia & Alder 1998), 0.6 % at
    dz = lambda/5 (cold side), the time-step error ~0.1 % at c dt/lambda = 0.1.
(3) Elastic binary tracer, no thermostat: Lambda against the elastic limit of granseg at its
    highest Sonine order (2).
(5) Linear response: halving d ln T (walls 0.8/0.3 -> sqrt) leaves Lambda unchanged.
(6) Gravity at phi = 0, |g*| ~ 2: the sign of Lambda follows gamma - M (elastic, gamma = 1,
    M = 1/2 and 2, omega = 1), as (7.1) and the theory's Lambda at that g* say.
"""
import math

import pytest

import granseg
from granseg.dsmc import simulate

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
    r = simulate(slab("kappa", {"alpha": 1.0},
                      {"particles": 40000, "intruders": 0, "equilibration": 60.0,
                       "duration": 300.0, "seed": 41}), progress=False)
    kappa_ce = 1.02522 * 75.0 / (64.0 * math.sqrt(math.pi))
    assert r.kappa_err < 0.015 * kappa_ce
    assert abs(r.kappa - kappa_ce) < max(3.0 * r.kappa_err, 0.02 * kappa_ce)
    # the cell sample reads the same flux within its (larger) noise; the walls agree
    assert abs(r.q_snapshot - r.q_planes) < 3.5 * math.hypot(r.q_snapshot_err, r.q_planes_err)
    assert abs(r.q_wall_bottom / r.q_planes - 1) < 0.02


def _lambda(system, budget, **kw):
    """A relaxed Lambda; the intruders start from the second Sonine's profile, and the
    first-vs-last-third test (status 'measured') shows the start is forgotten."""
    guess = float(granseg.thermal_diffusion_factor(d=3, phi=0.0, order=2, **system))
    r = simulate(slab("binary", system, budget, start=round(guess, 4), **kw), progress=False)
    assert r.Lambda_status == "measured", r.Lambda_status
    return r


def test_elastic_binary_thermal_diffusion_factor():
    r = _lambda({"M": 8.0, "omega": 2.0, "alpha": 1.0},
                {"particles": 20000, "intruders": 20000, "equilibration": 300.0,
                 "duration": 250.0, "seed": 43})
    theory = granseg.thermal_diffusion_factor(d=3, M=8.0, omega=2.0, phi=0.0, alpha=1.0, order=2)
    assert r.Lambda_err < 0.05
    assert abs(r.Lambda - theory) < 3.5 * r.Lambda_err


def test_halving_the_gradient_leaves_lambda_unchanged():
    sy = {"M": 2.0, "omega": 1.0, "alpha": 1.0}
    b = {"particles": 20000, "intruders": 20000, "equilibration": 300.0, "duration": 250.0}
    full = _lambda(sy, {**b, "seed": 45})
    half = _lambda(sy, {**b, "seed": 46},
                   walls={"T_bottom": 0.8, "T_top": math.sqrt(0.8 * 0.3)})
    assert half.dlnT == pytest.approx(full.dlnT / 2, rel=0.1)
    assert abs(full.Lambda - half.Lambda) < 3.5 * math.hypot(full.Lambda_err, half.Lambda_err)


def test_strong_gravity_sign_follows_gamma_minus_M():
    b = {"particles": 20000, "intruders": 20000, "equilibration": 200.0, "duration": 150.0}
    for M, sign in ((0.5, +1), (2.0, -1)):
        r = simulate(slab(f"grav{M}", {"M": M, "omega": 1.0, "alpha": 1.0}, {**b, "seed": 47},
                          g=0.1), progress=False)
        assert r.gstar < -1.0
        assert math.copysign(1, 1.0 - M) == sign  # gamma = 1
        assert sign * r.Lambda > 3.0 * r.Lambda_err
        assert sign * r.Lambda_theory["2"] > 0
