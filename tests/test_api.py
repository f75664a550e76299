"""The public API and CLI contract: names, shapes, errors (README "Python API", "Command line")."""
import json
import math
import subprocess
import sys

import numpy as np
import pytest

import granseg
import granseg.parameters
from granseg.cli import main as cli_main

POINT = dict(M=0.125, omega=2.0, phi=0.2, alpha=0.5)


def test_import_does_not_load_sympy():
    code = "import sys, granseg; granseg.coefficients(M=2, omega=2, phi=0.2, alpha=0.5); print('sympy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_attributes_and_alpha0_default():
    c = granseg.coefficients(**POINT)
    assert set(granseg.COEFFICIENT_FIELDS) <= set(vars(c))
    same = granseg.coefficients(**POINT, alpha0=0.5)
    assert c.as_dict() == same.as_dict()
    assert isinstance(c.gamma, float)


def test_broadcasting():
    c = granseg.coefficients(M=np.array([0.5, 2.0])[:, None], omega=[1.0, 2.0, 3.0], phi=0.1, alpha=0.8)
    assert c.D0_star.shape == (2, 3)
    lam = granseg.thermal_diffusion_factor(M=[0.5, 2.0], omega=2.0, phi=0.1, alpha=0.8, gstar=[-1.0, -2.0])
    assert lam.shape == (2,)


def test_first_sonine_D0_is_gamma_over_nu_D():
    c = granseg.coefficients(**POINT, order=1)
    assert c.D0_star == pytest.approx(c.gamma / c.nu_D_star, rel=1e-14)  # (n2)


def test_strong_gravity_limit_is_the_limit_of_finite_gstar():
    # lim Lambda/|g*| as g* -> -inf, checked against Lambda(g*)/|g*| at large |g*|.
    lim = granseg.thermal_diffusion_factor(**POINT, gstar=-math.inf)
    g = -1e8
    assert granseg.thermal_diffusion_factor(**POINT, gstar=g) / abs(g) == pytest.approx(lim, rel=1e-6)


def test_one_pass_gives_coefficients_and_lambda():
    # granseg coeffs --gstar runs the chain once: the pair must equal both separate calls,
    # and Lambda must be (4) evaluated on the returned coefficients.
    c, lam = granseg.coefficients_and_lambda(**POINT, gstar=-0.7, order=2)
    assert c.as_dict() == granseg.coefficients(**POINT, order=2).as_dict()
    assert lam == granseg.thermal_diffusion_factor(**POINT, gstar=-0.7, order=2)
    by_4 = (c.beta * c.DT_star - (c.p_star - 0.7) * (c.D0_star + c.D_star)) / (c.beta * c.D0_star)
    assert lam == pytest.approx(by_4, rel=1e-13)


def test_variants():
    full = granseg.coefficients(**POINT, order=1)
    no_dg = granseg.coefficients(**POINT, dgamma=False, order=1)
    eq = granseg.coefficients(**POINT, equipartition=True, order=1)
    # dgamma=False changes D* only, by phi dgamma/nu_D* (5) (first Sonine).
    assert no_dg.D0_star == full.D0_star and no_dg.DT_star == full.DT_star
    assert full.D_star - no_dg.D_star == pytest.approx(POINT["phi"] * full.dgamma_dphi / full.nu_D_star, rel=1e-12)
    assert eq.gamma == 1.0


@pytest.mark.parametrize("kwargs, name", [
    (dict(alpha=0.0), "alpha"), (dict(alpha=1.01), "alpha"), (dict(alpha0=-0.2), "alpha0"),
    (dict(alpha0=1.5), "alpha0"), (dict(phi=0.64), "phi"), (dict(phi=-0.01), "phi"),
    (dict(M=0.0), "M"), (dict(M=-1.0), "M"), (dict(omega=0.0), "omega"), (dict(d=4), "d"),
    (dict(d=2, phi=0.82), "phi"), (dict(order=7), "order"), (dict(M=float("nan")), "M"),
])
def test_bad_input_names_the_parameter(kwargs, name):
    args = dict(POINT, **kwargs)
    with pytest.raises(ValueError, match=rf"^{name}\b"):
        granseg.coefficients(**args)


def test_bad_gstar():
    with pytest.raises(ValueError, match="gstar"):
        granseg.thermal_diffusion_factor(**POINT, gstar=1.0)


def test_cli_json_has_exactly_the_attribute_names(capsys):
    rc = cli_main(["coeffs", "--d", "3", "--M", "0.125", "--omega", "2", "--phi", "0.2",
                   "--alpha", "0.5", "--gstar", "-inf", "--json"])
    assert rc == 0
    data = json.loads(capsys.readouterr().out)
    # the coefficients, the order and kinetic equation they were computed in, the inputs as
    # used, and lim Lambda/|g*| under its own key (g* = -inf: not Lambda itself) with a verdict
    assert set(data) == set(granseg.COEFFICIENT_FIELDS) | {"order", "enskog", "inputs",
                                                           "Lambda_over_abs_gstar", "verdict"}
    assert data["order"] == granseg.parameters.DEFAULT_ORDER and data["enskog"] == "revised"
    assert set(data["inputs"]) == {"d", "M", "omega", "phi", "alpha", "alpha0", "gstar", "dgamma",
                                   "equipartition"}
    assert data["inputs"]["gstar"] == "-inf" and data["inputs"]["alpha0"] == 0.5
    assert data["Lambda_over_abs_gstar"] == granseg.thermal_diffusion_factor(**POINT, gstar=-math.inf)
    assert data["D0_star"] == pytest.approx(granseg.coefficients(**POINT).D0_star, rel=1e-15)


@pytest.mark.parametrize("argv", [
    ["coeffs", "--M", "1", "--omega", "1", "--phi", "0.7", "--alpha", "0.5"],
    ["coeffs", "--M", "1", "--omega", "1", "--phi", "0.1", "--alpha", "0.5", "--order", "9"],
    ["coeffs", "--M", "x", "--omega", "1", "--phi", "0.1", "--alpha", "0.5"],
    ["coeffs", "--M", "nan", "--omega", "1", "--phi", "0.1", "--alpha", "0.5"],
    ["nonsense"],
])
def test_cli_bad_input_is_one_line_exit_2(argv):
    out = subprocess.run([sys.executable, "-m", "granseg", *argv], capture_output=True, text=True)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and "error" in lines[0] and "Traceback" not in out.stderr


def test_cli_out_pointing_at_a_file_is_one_line_exit_2(tmp_path):
    target = tmp_path / "a_file"
    target.write_text("")
    out = subprocess.run([sys.executable, "-m", "granseg", "figure", "fign1", "--out", str(target)],
                         capture_output=True, text=True)
    assert out.returncode == 2 and len(out.stderr.strip().splitlines()) == 1
    assert "Traceback" not in out.stderr


@pytest.mark.parametrize("kwargs, name", [
    (dict(omega_range=(0.5, 1e300)), "omega"), (dict(grid=(100_000, 100_000)), "grid"),
    (dict(M_range=(2.0, 1.0)), "M_range"), (dict(phi=0.7), "phi"),
])
def test_phase_diagram_bad_input_names_the_parameter(kwargs, name):
    with pytest.raises(ValueError, match=rf"^{name}\b"):
        granseg.phase_diagram(**kwargs)
