"""What a user's runs show and keep: the demo slab with the theory beside Lambda (text and
JSON), a second run of other parameters refused instead of overwriting the first, the
pre-run check of a slab that would pack its cold wall, and --set's messages."""
import json
import math

import pytest

import granseg
from granseg.dsmc import cli, load_scene
from granseg.dsmc import preflight
from granseg.parameters import DEFAULT_ORDER


def test_demo_slab_text_and_json_show_the_theory(tmp_path, capsys):
    out = str(tmp_path / "runs")
    assert cli.main(["simulate", "slab-demo", "--json", "--out", out]) == 0
    data = json.loads(capsys.readouterr().out)
    sy = data["scene"]["system"]
    # the theory column: Lambda (4) at the default order, phi = 0 (dilute), evaluated now
    lam4 = granseg.thermal_diffusion_factor(d=3, M=sy["M"], omega=sy["omega"], phi=0.0,
                                            alpha=sy["alpha"], gstar=0.0, order=DEFAULT_ORDER)
    assert data["Lambda_theory"][str(DEFAULT_ORDER)] == pytest.approx(lam4, rel=1e-12)
    assert data["Lambda_status"] == "measured" and not data["Lambda_error_flag"]
    assert abs(data["Lambda"] - lam4) < 3 * data["Lambda_err"]  # the demo agrees within 3 sigma
    assert cli.main(["simulate", "slab-demo", "--out", out]) == 0  # same scene: allowed again
    text = capsys.readouterr().out
    sig = (data["Lambda"] - lam4) / data["Lambda_err"]
    assert f"(theory [{DEFAULT_ORDER}] {lam4:.5g}: {sig:+.1f}σ)" in text
    assert "gamma = " in text and "theory (n4.1)" in text


def test_homogeneous_headline_has_gamma_and_D0_theory(tmp_path, capsys):
    argv = ["simulate", "mu2", "--set", "sweep.M=[2.0]", "--set", "sweep.alpha=[0.9]",
            "--set", "budget.particles=800", "--set", "budget.intruders=800",
            "--set", "budget.duration=1.0", "--set", "budget.equilibration=0.25",
            "--set", "observables.msd_segment=0.5", "--set", "observables.msd_fit_from=0.25",
            "--out", str(tmp_path)]
    assert cli.main(argv + ["--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    c = granseg.coefficients(d=3, M=2.0, omega=2.0, phi=0.2, alpha=0.9)  # mu2 is dense, phi 0.2
    assert data["gamma_theory"] == pytest.approx(c.gamma, rel=1e-12)
    assert data["D0_star_theory"] == pytest.approx(c.D0_star, rel=1e-12)
    assert cli.main(argv) == 0
    text = capsys.readouterr().out
    assert f"theory (n4.1) {c.gamma:.5g}: " in text and f"theory [{DEFAULT_ORDER}] {c.D0_star:.5g}" in text


def test_a_second_run_of_other_parameters_does_not_overwrite_the_first(tmp_path, capsys):
    out = str(tmp_path / "runs")
    base = ["simulate", "slab-demo", "--set", "budget.duration=2.0", "--set",
            "budget.equilibration=1.0", "--set", "budget.particles=1000", "--out", out]
    assert cli.main(base) == 0
    stored = tmp_path / "runs" / "slab-demo" / "result.json"
    first = stored.read_text()
    capsys.readouterr()
    assert cli.main(base + ["--set", "budget.seed=12"]) == 2
    err = capsys.readouterr().err
    assert "other parameters" in err and "budget.seed: 11 -> 12" in err and "--force" in err
    assert stored.read_text() == first  # the first run's result is intact
    assert cli.main(base + ["--set", "budget.seed=12", "--force"]) == 0
    assert json.loads(stored.read_text())["seed"] == 12


def _slab(phi, T_top=0.25, **budget):
    raw = {"name": "s", "system": {"d": 3, "M": 2.0, "omega": 2.0, "phi": phi, "alpha": 0.9},
           "effects": {"dense": True}, "observables": {"gamma": True},
           "geometry": {"kind": "slab", "length": 50.0, "cells": 250},
           "walls": {"T_bottom": 0.8, "T_top": T_top}, "budget": budget}
    return load_scene(raw)


def test_wall_packing_obeys_the_equation_of_state():
    # equal wall temperatures: uniform gas, phi_cold = phi, contact phi p*(phi) (n1)
    sc = _slab(0.1, T_top=0.8)
    cold, wall = preflight.wall_packing(sc)
    p = granseg.coefficients(d=3, phi=0.1, alpha=0.9).p_star
    assert cold == pytest.approx(0.1, rel=2e-3) and wall == pytest.approx(0.1 * p, rel=5e-3)
    # a colder top wall packs more; the mean phi stays the scene's (n ~ 1/T dilute-like)
    assert preflight.wall_packing(_slab(0.1))[0] > 0.1 * 1.3


def test_preflight_refuses_an_impossible_slab_and_warns_of_a_packed_wall(capsys):
    with pytest.raises(ValueError, match=r"^system.phi = 0.6 between walls .* beyond the limit 0.64"):
        preflight.check(_slab(0.6))
    c = preflight.check(_slab(0.2, particles=20000, intruders=20000, dt=2.5e-4,
                              duration=40.0, equilibration=5.0))
    err = capsys.readouterr().err
    assert "warning" in err and "contact theorem" in err
    assert c.steps == 180000 and c.particle_steps == 180000 * 40000
    assert f"{c.steps} steps, {c.particle_steps:.3g} particle-steps" in err
    assert c.seconds == pytest.approx(c.particle_steps / preflight.RATES["enskog"])


@pytest.mark.parametrize("key,value,match", [
    ("budget.duration", "2", r"budget.duration = 2 is invalid; allowed: >= observables.msd_segment = 4"),
    ("sytem.M", "2", r"did you mean 'system.M'\?.*keys of \[system\]: M, alpha, alpha0, d, omega, phi"),
])
def test_set_messages_name_what_the_user_set(key, value, match, tmp_path, capsys):
    assert cli.main(["simulate", "mu2", "--set", f"{key}={value}", "--out", str(tmp_path)]) == 2
    assert pytest.importorskip("re").search(match, capsys.readouterr().err)


def test_integral_float_is_an_integer():
    sc = load_scene("mu2", {"budget.particles": 1e4})
    assert sc["budget"]["particles"] == 10000 and isinstance(sc["budget"]["particles"], int)
    with pytest.raises(ValueError, match="budget.particles = 1.5 is invalid; allowed: an integer"):
        load_scene("mu2", {"budget.particles": 1.5})
