"""The heated periodic box ([heating]) and the intruder-flux observable ([flux]): scene
checks, the null test, and agreement with the walled slab's stored Lambda at a dilute point
(granseg/data/slab_fig2.csv). Each run takes a few CPU-seconds."""
from __future__ import annotations

import csv
import math
from pathlib import Path

import pytest

import granseg
from granseg.dsmc import simulate
from granseg.dsmc.scene import load_scene

DATA = Path(granseg.__file__).parent / "data"


def heated_scene(*, M: float, omega: float, alpha: float, alpha0: float, duration: float,
                 seed: int, flux: dict | None = None, start: float = 0.0) -> dict:
    """A heated periodic box of 50 mean free paths, xi^2 (1 + 0.3 sin(2 pi z/L))."""
    raw = {
        "name": "heated",
        "system": {"d": 3, "phi": 0.0, "alpha": alpha, "alpha0": alpha0, "omega": omega,
                   "M": M},
        "effects": {"thermostat": True, "dense": False},
        "observables": {"gamma": True},
        "geometry": {"kind": "periodic", "length": 50.0, "cells": 100,
                     "intruder_start_lambda": start},
        "heating": {"profile": "sine", "amplitude": 0.3},
        "budget": {"particles": 6000, "intruders": 6000, "dt": 0.025, "sample_every": 0.25,
                   "equilibration": 40.0, "duration": duration, "batches": 20, "seed": seed},
    }
    if flux is not None:
        raw["flux"] = flux
    return raw


#: alternating resets: every 8/nu, the velocity transient (1/nu_D ~ 0.2/nu) skipped
FLUX = {"reset_every": 8.0, "skip": 0.5, "tilt": -0.6}


@pytest.mark.parametrize("change, key", [
    ({"geometry": {"kind": "slab"}}, "heating.amplitude"),
    ({"heating": {"amplitude": 0.9}}, "heating.amplitude"),
    ({"heating": {"profile": "cosine"}}, "heating.profile"),
    ({"heating": {"amplitude": 0.0}, "flux": FLUX}, "flux"),
    ({"flux": {**FLUX, "skip": 9.0}}, "flux.skip"),
    ({"flux": {**FLUX, "tilt": 0.0}}, "flux.tilt"),
])
def test_bad_heating_or_flux_names_the_key(change, key):
    raw = heated_scene(M=1.0, omega=1.0, alpha=0.7, alpha0=0.7, duration=10.0, seed=1)
    for sec, kv in change.items():
        raw[sec] = {**raw.get(sec, {}), **kv}
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        load_scene(raw)


def test_null_heated_box():
    """Mechanically equivalent intruders (M = omega = 1, alpha0 = alpha): Lambda = 0 exactly
    (they are gas particles), so the profile's Lambda, the flux's Lambda and the flux's
    K = (D0* + D*) r + D^T* (D* = -D0*, D^T* = 0) vanish within 3.5 sigma; the flux's D0*
    is the self-diffusion coefficient, within 3.5 sigma of the theory's (sixth Sonine)."""
    kw = dict(M=1.0, omega=1.0, alpha=0.7, alpha0=0.7, seed=5)
    prof = simulate(load_scene(heated_scene(duration=200.0, **kw)), progress=False)
    assert prof.Lambda_status == "measured"
    assert abs(prof.Lambda) < 3.5 * prof.Lambda_err and prof.Lambda_err < 0.02
    # Lambda = 0: a larger tilt than 2 Lambda serves D0*
    fl = simulate(load_scene(heated_scene(duration=480.0, flux={**FLUX, "tilt": -1.5}, **kw)),
                  progress=False)
    assert abs(fl.flux_Lambda) < 3.5 * fl.flux_Lambda_err and fl.flux_Lambda_err < 0.1
    assert abs(fl.flux_K) < 3.5 * fl.flux_K_err
    d0 = fl.flux_theory["6"]["D0"]
    assert abs(fl.flux_D0 - d0) < 3.5 * fl.flux_D0_err and fl.flux_D0_err < 0.15 * d0


def _stored_walled(omega: float, alpha: float, alpha0: float) -> dict:
    with open(DATA / "slab_fig2.csv") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "measured"
                and math.isclose(float(r["omega"]), omega)
                and math.isclose(float(r["alpha"]), alpha)
                and math.isclose(float(r["alpha0"]), alpha0) and float(r["g"]) == 0.0]
    return rows[-1]


def test_heated_box_agrees_with_the_walled_slab_dilute():
    """fig2's point omega = 0.7, M = omega^3, alpha = 0.5, alpha0 = 0.9 (dilute: both
    kinetic equations coincide): the heated box's Lambda, from the steady profile and from
    the flux, within 3.5 combined sigma of the walled slab's stored Lambda, and the two
    halves of the period agree with each other."""
    wall = _stored_walled(0.7, 0.5, 0.9)
    lam_w, err_w = float(wall["Lambda"]), float(wall["Lambda_err"])
    kw = dict(M=0.7 ** 3, omega=0.7, alpha=0.5, alpha0=0.9, seed=7)
    prof = simulate(load_scene(heated_scene(duration=300.0, start=-0.3, **kw)),
                    progress=False)
    assert prof.Lambda_status == "measured"
    assert abs(prof.Lambda - lam_w) < 3.5 * math.hypot(prof.Lambda_err, err_w)
    assert prof.Lambda_err < 0.015
    assert abs(prof.Lambda_rising - prof.Lambda_falling) < 0.1
    fl = simulate(load_scene(heated_scene(duration=480.0, flux=FLUX, **kw)), progress=False)
    assert abs(fl.flux_Lambda - lam_w) < 3.5 * math.hypot(fl.flux_Lambda_err, err_w)
    assert fl.flux_Lambda_err < 0.05


def test_flux_run_resumes_bit_identically(tmp_path):
    """A [flux] run stopped mid-production and resumed from its checkpoint gives the same
    flux accumulators as one uninterrupted run (the restarts draw from seeded streams)."""
    raw = heated_scene(M=1.0, omega=1.0, alpha=0.7, alpha0=0.7, duration=32.0, seed=9,
                       flux={**FLUX, "reset_every": 4.0})
    raw["budget"].update(particles=1200, intruders=600, equilibration=8.0, batches=4)
    raw["geometry"]["cells"] = 40
    sc = load_scene(raw)
    whole = simulate(sc, progress=False)
    simulate(sc, out=tmp_path, progress=False, max_blocks=100)
    resumed = simulate(sc, out=tmp_path, resume=True, progress=False)
    assert resumed.complete and math.isfinite(whole.flux_D0)
    assert resumed.flux_D0 == whole.flux_D0 and resumed.flux_K == whole.flux_K
    assert "flux Lambda" in resumed.headline()


def test_gradient_measures_of_a_pure_sine():
    """ln T = A sin(2 pi z/L + p): peak to peak 2A, max |d ln T/dz| = 2 pi A/L (exact)."""
    import numpy as np

    from granseg.dsmc.slab.heating import gradient_measures
    n, dz, A = 64, 0.7, 0.25
    z = (np.arange(n) + 0.5) * dz
    lnT = A * np.sin(2 * np.pi * z / (n * dz) + 0.4) - 0.3
    dlnT, grad = gradient_measures(lnT, np.full(n, 2.0), dz)
    assert math.isclose(dlnT, 2 * A, rel_tol=1e-12)
    assert math.isclose(grad, 2.0 * 2 * np.pi * A / (n * dz), rel_tol=1e-3)
