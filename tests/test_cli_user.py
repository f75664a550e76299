"""The command line as a new user meets it: coeffs answers BNE or RBNE at g* = 0 and echoes
what it computed, --version, no prefix matching of options."""
import json
import math
import subprocess
import sys

import pytest

import granseg
from granseg.cli import main as cli_main

ARGS = ["coeffs", "--M", "0.125", "--omega", "2", "--phi", "0.2", "--alpha", "0.5"]
POINT = dict(M=0.125, omega=2.0, phi=0.2, alpha=0.5)


def test_coeffs_prints_lambda_at_gstar_zero_and_a_verdict(capsys):
    assert cli_main(ARGS) == 0
    out = capsys.readouterr().out.splitlines()
    lam = granseg.thermal_diffusion_factor(**POINT, gstar=0.0)  # the API's default g*
    assert lam < 0  # this point is RBNE (the paper's fig3 region of light large intruders)
    row = next(x for x in out if x.strip().startswith("Lambda ="))
    assert float(row.split("=")[1]) == pytest.approx(lam, rel=1e-11)
    assert out[-1] == f"Lambda = {lam:.4g} < 0: RBNE, the intruder sinks"
    assert out[0].startswith("inputs: d = 3, M = 0.125, omega = 2.0, phi = 0.2, alpha = 0.5, "
                             "alpha0 = 0.5, gstar = 0.0")
    assert any("Sonine order = 4" in x for x in out) and any("revised Enskog" in x for x in out)


def test_coeffs_json_echoes_inputs_order_and_kinetic_equation(capsys):
    assert cli_main(ARGS + ["--order", "2", "--enskog", "standard", "--alpha0", "0.9", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    c, lam = granseg.coefficients_and_lambda(**POINT, alpha0=0.9, order=2, enskog="standard")
    assert data["order"] == 2 and data["enskog"] == "standard"
    assert data["inputs"] == {"d": 3, "M": 0.125, "omega": 2.0, "phi": 0.2, "alpha": 0.5,
                              "alpha0": 0.9, "gstar": 0.0, "dgamma": True, "equipartition": False}
    assert data["Lambda"] == lam and data["D_star"] == c.D_star
    assert data["verdict"].startswith(f"Lambda = {lam:.4g} ")


def test_coeffs_strong_gravity_labels_the_limit(capsys):
    assert cli_main(ARGS + ["--gstar", "-inf"]) == 0
    out = capsys.readouterr().out
    lim = granseg.thermal_diffusion_factor(**POINT, gstar=-math.inf)
    assert "Lambda/|g*| (|g*| -> inf)" in out and "\n                    Lambda =" not in out
    assert out.strip().endswith(f"Lambda/|g*| = {lim:.4g} > 0: BNE, the intruder rises")


def test_as_dict_keeps_order_and_kinetic_equation():
    d = granseg.coefficients(**POINT, order=6, enskog="standard").as_dict()
    assert d["order"] == 6 and d["enskog"] == "standard"


def _run(*argv):
    return subprocess.run([sys.executable, "-m", "granseg", *argv], capture_output=True, text=True)


def test_version_is_the_installed_distributions():
    from importlib.metadata import version

    out = _run("--version")
    assert out.returncode == 0 and out.stdout.strip() == f"granseg {version('granseg')}"


@pytest.mark.parametrize("argv", [ARGS + ["--orde", "3"], ARGS + ["--js"],
                                  ["simulate", "fign2", "--jso"]])
def test_option_prefixes_are_not_taken_for_options(argv):
    out = _run(*argv)
    assert out.returncode == 2 and "unrecognized arguments" in out.stderr
    assert len(out.stderr.strip().splitlines()) == 1
