"""The command line as a new user meets it: coeffs answers BNE or RBNE at g* = 0 and echoes
what it computed, --version, no prefix matching of options."""
import json
import math
import subprocess
import sys

import numpy as np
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


def test_phase_out_existing_file_fails_before_computing(tmp_path, monkeypatch, capsys):
    import granseg.figures.phase as phase

    target = tmp_path / "a_file"
    target.write_text("")
    monkeypatch.setattr(phase, "phase_diagram", lambda *a, **k: pytest.fail("computed first"))
    assert cli_main(["phase", "--phi", "0.1", "--alpha", "0.8", "--out", str(target)]) == 2
    assert "is a file, not a directory" in capsys.readouterr().err


def test_phase_windows_and_legend(tmp_path, capsys, monkeypatch):
    import granseg.figures.phase as phase

    labels = []
    plot = phase.plot
    monkeypatch.setattr(phase, "plot", lambda ax, dias, *a, **k: labels.extend(dias) or plot(ax, dias, *a, **k))
    assert cli_main(["phase", "--phi", "0.1", "--alpha", "0.8", "--omega-range", "1", "3",
                     "--M-range", "0.5", "20", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    (csv,) = tmp_path.glob("*_w1-3_M0.5-20.csv")
    assert labels == ["Lambda = 0 (Sonine 4)"]
    assert "omega = 4" not in out and "omega = 2: M on the boundary" in out  # inside the window only
    import csv as _csv
    rows = list(_csv.DictReader(x for x in csv.read_text().splitlines() if not x.startswith("#")))
    assert all(1 <= float(r["omega"]) <= 3 and 0.5 <= float(r["M"]) <= 20 for r in rows)


def test_figure_help_maps_names_to_the_papers_numbers(capsys):
    with pytest.raises(SystemExit):
        cli_main(["figure", "--help"])
    text = capsys.readouterr().out
    # the paper's figure environments in order: fign1, fign2, mu2, mu15, fig2, fig3, fig4, fig5, fig6
    for name, number in [("fign1", 1), ("fign2", 2), ("mu2", 3), ("mu15", 4), ("fig2", 5),
                         ("fig3", 6), ("fig4", 7), ("fig5", 8), ("fig6", 9)]:
        assert any(x.split()[:3] == [name, "Fig.", f"{number}:"] for x in text.splitlines())
    assert "fig2-dsmc     not in the paper" in text


def test_plot_draws_a_slab_run(tmp_path, capsys):
    from granseg.figures.slab_profiles import bulk_line, read_profiles

    out = tmp_path / "runs"
    from granseg.dsmc import cli as dsmc_cli
    assert dsmc_cli.main(["simulate", "slab-demo", "--set", "budget.duration=4.0", "--set",
                          "budget.equilibration=1.0", "--set", "budget.particles=1500", "--set",
                          "budget.intruders=1500", "--out", str(out)]) == 0
    run = out / "slab-demo"
    capsys.readouterr()
    assert cli_main(["plot", str(run)]) == 0
    assert capsys.readouterr().out.strip() == str(run / "profiles.png")
    assert (run / "profiles.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    text = (run / "profiles.csv").read_text()
    assert "# units: " in text and "0.30000000000000004" not in text
    pr, r = read_profiles(run / "profiles.csv"), json.loads((run / "result.json").read_text())
    # the drawn fit is the stored Lambda: ln(n0/n) + Lambda ln T is flat in the bulk on average
    x, y, inb, c = bulk_line(pr, tuple(r["bulk"]), r["Lambda"])
    assert np.polyfit(x[inb], y[inb], 1)[0] == pytest.approx(-r["Lambda"], abs=1e-9)
    assert cli_main(["plot", str(tmp_path)]) == 2
