"""The Enskog slab's contact rule: which kinetic equation a scene simulates, and the
equilibrium test that needs no thermostat and no walls (granseg.dsmc.slab.equilibrium).

* A scene maps to its equation in one place (sections.kinetic_equation): revised by
  default, standard by name or for contact0 = 1/2, neither for another fixed fraction; the
  revised rule reads chi0 at c*(phi) of each cell, the generated consistent_contact.
* A stored scene of the midpoint era, with the equation = "standard" it now names,
  re-runs bit-identically (reference numbers: the same trimmed scene run by the simulator
  before the rule was named, commit 6c08e2c on main); an old checkpoint's scene is upgraded
  to that name.
* The exact (nonlocal) equilibrium of the simulated equation has the local limit
  d ln n0/d ln n = -X(c) (X of granseg.gas_transport.contact_transfer, independent of the
  nonlocal quadrature).
* An elastic periodic box with F0 sin(2 pi z/L) on the gas only: the measured
  d ln n0/d ln n equals the simulated (default: revised) equation's prediction.
"""
import json
import math
from importlib import resources

import numpy as np
import pytest

from granseg.dsmc import load_scene, simulate
from granseg.dsmc.slab import equilibrium
from granseg.dsmc.slab.enskog import contact_fractions
from granseg.dsmc.slab.layout import CELL
from granseg.dsmc.slab.loop import upgrade
from granseg.dsmc.slab.sections import kinetic_equation
from granseg.dsmc.slab.setup import setup
from granseg.gas_transport import closures, consistent_contact, contact_transfer
from granseg.parameters import KINETIC_EQUATIONS


def box(phi=0.2, equation=None, **budget):
    sc = {"name": "eq_box", "system": {"d": 3, "phi": phi, "omega": 2.0, "M": 0.25, "alpha": 1.0},
          "effects": {"dense": True, "thermostat": False}, "observables": {"gamma": True},
          "geometry": {"kind": "periodic", "length": 20.0, "cells": 80},
          "gas_force": {"sine": {0.1: 0.2, 0.2: 0.1}[phi]},
          "budget": {"particles": 4000, "intruders": 4000, "dt": 0.005, "sample_every": 0.2,
                     "equilibration": 20.0, "duration": 160.0, "batches": 40, "seed": 11,
                     "checkpoint_every": 1e9, **budget}}
    if equation:
        sc["enskog"] = {"equation": equation}
    return sc


def test_scene_names_its_equation():
    assert KINETIC_EQUATIONS == ("revised", "standard")
    assert kinetic_equation(load_scene(box()).spec) == "revised"  # the default, unnamed
    assert kinetic_equation(load_scene(box(equation="standard")).spec) == "standard"
    midpoint = {**box(), "enskog": {"contact0": 0.5}}
    assert kinetic_equation(load_scene(midpoint).spec) == "standard"
    assert kinetic_equation(load_scene({**box(), "enskog": {"contact0": 0.7}}).spec) is None
    with pytest.raises(ValueError, match=r"enskog\.equation"):
        load_scene({**box(), "enskog": {"equation": "midpoint"}})
    with pytest.raises(ValueError, match=r"gas_force\.sine"):
        load_scene({**box(), "geometry": {"kind": "slab"}})
    with pytest.raises(ValueError, match=r"gas_force\.sine"):
        load_scene({**box(), "gas_force": {"sine": math.inf}})


@pytest.mark.parametrize("d", [2, 3])
def test_revised_rule_reads_chi0_at_the_local_consistent_point(d):
    """c per cell = c*(phi_cell) of the generated kernel; 1/2 for omega = 1 (the
    one-component identity); X(c*) = phi d(mu0/T)/dphi (7.4); standard = 1/2 everywhere."""
    phis = np.array([0.05, 0.1, 0.2])
    sc = load_scene({**box(), "system": {"d": d, "phi": 0.1, "omega": 2.0, "M": 0.25}})
    c = contact_fractions(sc, phis)
    assert np.allclose(c, [consistent_contact(d, p, 2.0) for p in phis], rtol=0, atol=1e-15)
    assert np.ptp(c) > 1e-3  # local: it varies with the cell's density
    for p, cc in zip(phis, c):
        assert contact_transfer(d, p, 2.0, cc) == pytest.approx(closures(d, p, 2.0).dmu0, rel=1e-12)
    assert consistent_contact(d, 0.2, 1.0) == pytest.approx(0.5, abs=1e-12)
    std = load_scene({**box(equation="standard"), "system": {"d": d, "phi": 0.1, "omega": 2.0}})
    assert np.all(contact_fractions(std, phis) == 0.5)


def _stored_fig3_scene():
    data = json.loads((resources.files("granseg") / "data" / "enskog_fig3.json").read_text())
    pt = next(p for p in data["points"] if p["seed"] == 9200)
    sc = json.loads(json.dumps(data["scenes"][pt["digest"]]))
    sc["budget"].update({"particles": 1500, "intruders": 1500, "equilibration": 4.0,
                         "duration": 4.0, "batches": 4})
    return sc


def test_stored_midpoint_scene_reruns_bit_identically():
    """The stored scenes name equation = "standard" and sampler = "serial"; run trimmed, the
    numbers are those of the simulator before the rule was named (main at 6c08e2c, same
    trimmed scene without the [enskog] section); the revised default gives others."""
    sc = _stored_fig3_scene()
    assert sc["enskog"] == {"equation": "standard", "sampler": "serial"}
    r = simulate(sc, progress=False)
    assert r.kinetic_equation == "standard"
    assert (r.collisions, r.exceedances) == (194600, 0)
    assert (r.gamma, r.T, r.Lambda) == (1.1771633754084816, 0.5140849857343349,
                                        0.0659665085663365)
    del sc["enskog"]
    assert simulate(sc, progress=False).collisions != 194600


def test_midpoint_checkpoint_is_upgraded_to_the_standard_equation():
    sc = _stored_fig3_scene()
    del sc["enskog"]
    old = load_scene(sc).to_dict()
    cells = np.zeros((4, CELL.width - 1))
    new, st = upgrade(4, old, {"cells": cells})
    assert new["enskog"]["equation"] == "standard" and kinetic_equation(new) == "standard"
    assert st["cells"].shape == (4, CELL.width) and np.all(st["cells"][:, CELL.contact] == 0.5)
    assert upgrade(6, old, {"cells": cells})[0] is old


@pytest.mark.parametrize("eq", KINETIC_EQUATIONS)
def test_nonlocal_equilibrium_has_the_local_limit(eq):
    """A weak, long-wavelength modulation: the exact equilibrium's mode ratio tends to
    -X(c) at the mean phi (c = c* revised, 1/2 standard), with the O((k sigma12)^2) gap of
    the nonlocal kernel shrinking as L^-2 (cells of a fixed size; 1.5 % at L = 20 lambda_ref,
    k sigma12 = 0.4, the size of the box below)."""
    gaps = []
    for length in (200.0, 400.0):
        sc = load_scene({**box(phi=0.1), "geometry": {"kind": "periodic", "length": length,
                                                      "cells": int(4 * length)}})
        su = setup(sc)
        zc = (np.arange(su.ncell) + 0.5) * su.dz
        n = 1.0 + 1e-3 * np.cos(2 * math.pi * zc / su.L)
        y = equilibrium.nonlocal_profile(su, n, 2.0, eq)
        X = -equilibrium.transfer(3, 0.1, 2.0, eq)
        gaps.append(equilibrium.mode_ratio(np.log(n), y) / X - 1.0)
    c = 0.5 if eq == "standard" else consistent_contact(3, 0.1, 2.0)
    assert -equilibrium.transfer(3, 0.1, 2.0, eq) == pytest.approx(-contact_transfer(3, 0.1, 2.0, c))
    assert abs(gaps[1]) < 1e-4 and gaps[1] / gaps[0] == pytest.approx(0.25, abs=0.01)


def test_gas_force_equilibrium_matches_the_simulated_equation():
    """phi = 0.2, the default (revised) rule, 160/nu of production (~8 blocks of the
    intruder profile's slowest mode, ~9/nu): the measured d ln n0/d ln n is the revised
    equation's within 3.5 sigma. At this budget the standard prediction is only ~2.5 sigma
    away (predictions -15.1 and -13.7, error ~0.5), so the small run does not assert that it
    is excluded: the long runs do (granseg/data/enskog_equilibrium.json, test below)."""
    r = simulate(box(), progress=False)
    th = r.equilibrium_slope_theory
    assert r.kinetic_equation == "revised" and "revised" in r.headline()
    assert r.equilibrium_slope_err < 0.8 and abs(r.T - 0.5) < 0.02
    assert abs(r.equilibrium_slope - th["revised"]) < 3.5 * r.equilibrium_slope_err, (
        r.equilibrium_slope, r.equilibrium_slope_err, th)
    assert th["revised"] < th["standard"] - 1.0  # the two equations' predictions differ


def test_stored_long_runs_tell_the_two_equations_apart():
    """The long runs (granseg/data/enskog_equilibrium.json; granseg.campaigns.
    enskog_equilibrium): every run at dt = 0.005 excludes the other equation's prediction by
    more than 5 sigma and lies at most half as far from its own, with >= 8 independent
    blocks; the stored -X of both equations are granseg.gas_transport's at the bulk phi
    (the equations differ by 5 % of X at phi = 0.1 and 10 % at phi = 0.2, docs/THEORY.md
    section 6)."""
    from granseg.dsmc.campaign import load_points

    data = load_points("enskog_equilibrium")
    runs = [p for p in data["points"] if p["dt"] == 0.005]
    assert {(p["phi"], p["equation"]) for p in runs} == {
        (phi, eq) for phi in (0.1, 0.2) for eq in KINETIC_EQUATIONS}
    for p in runs:
        other = next(e for e in KINETIC_EQUATIONS if e != p["equation"])
        own_s, other_s = abs(p[f"sigmas_{p['equation']}"]), abs(p[f"sigmas_{other}"])
        assert other_s > 5.0 and own_s < 0.5 * other_s, (p["phi"], p["equation"], own_s, other_s)
        assert p["blocks"] >= 8 and not p["error_flag"]
        assert p["minus_X_revised"] == pytest.approx(-closures(3, p["phi_bulk"], 2.0).dmu0)
        assert p["minus_X_standard"] == pytest.approx(
            -contact_transfer(3, p["phi_bulk"], 2.0, 0.5))


def test_stored_elastic_tracer_lambda_is_its_equations_classical_enskog_value():
    """The elastic tracer (granseg/data/enskog_elastic_tracer.json; phi = 0.1, sigma0/sigma
    = 2, m0/m = 1, no thermostat): each run's Lambda lies within 3 sigma of Lambda[6] of the
    equation it simulated (classical Enskog: alpha = 1, at its bulk phi) and more than 3 sigma
    from the other's (they differ by 0.164), with a reliable error; the stored theory is
    granseg's, and the result's own theory columns are the simulated equation's."""
    from granseg import thermal_diffusion_factor
    from granseg.dsmc.campaign import load_points

    data = load_points("enskog_elastic_tracer")
    assert {p["equation"] for p in data["points"]} == set(KINETIC_EQUATIONS)
    for p in data["points"]:
        eq = p["equation"]
        other = next(e for e in KINETIC_EQUATIONS if e != eq)
        assert kinetic_equation(data["scenes"][p["digest"]]) == eq
        th = float(thermal_diffusion_factor(d=3, M=1.0, omega=2.0, phi=p["phi_bulk"], alpha=1.0,
                                            order=6, enskog=eq))
        assert p[f"theory_{eq}"] == pytest.approx(th, rel=1e-12)
        assert p["Lambda_theory"]["6"] == pytest.approx(th, rel=1e-12)
        assert p["status"] == "measured" and not p["error_flag"] and p["Lambda_blocks"] >= 8
        assert abs(p[f"sigmas_{eq}"]) < 3.0 and abs(p[f"sigmas_{other}"]) > 3.0, p
