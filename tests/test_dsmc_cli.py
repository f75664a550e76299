"""The `simulate` subcommand: results on stdout/--out, bad input -> one line, exit code 2."""
import argparse
import json

from granseg.dsmc import cli

TINY = ["--set", "budget.particles=800", "--set", "budget.intruders=800",
        "--set", "budget.duration=1.0", "--set", "budget.equilibration=0.25",
        "--set", "observables.msd_segment=0.5", "--set", "observables.msd_fit_from=0.25"]


def test_simulate_builtin_point_json(tmp_path, capsys):
    argv = ["simulate", "mu2", "--set", "sweep.M=[2.0]", "--set", "sweep.alpha=[0.9]",
            *TINY, "--json", "--out", str(tmp_path)]
    assert cli.main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["scene"]["system"]["M"] == 2.0 and out["gamma"] > 1.0 and out["D0_star"] > 0
    (point,) = [p for p in tmp_path.iterdir() if p.is_dir()]
    assert {"result.json", "timeseries.csv", "checkpoint.npz"} <= {f.name for f in point.iterdir()}


def test_simulate_toml_file_text_output(tmp_path, capsys):
    scene = tmp_path / "s.toml"
    scene.write_text('[system]\nd = 2\nM = 0.5\nomega = 1.0\nphi = 0.1\nalpha = 0.9\n')
    assert cli.main(["simulate", str(scene), *TINY[:8], "--out", str(tmp_path / "o")]) == 0
    assert "gamma = " in capsys.readouterr().out


def test_bad_input_is_one_line_and_exit_2(tmp_path, capsys):
    for argv in (["simulate", "mu2", "--set", "system.alpha=1.5"],
                 ["simulate", "mu2", "--set", "system.colour=1"],
                 ["simulate", "nonexistent_scene"],
                 ["simulate", "mu2", "--set", "noequals"]):
        assert cli.main([*argv, "--out", str(tmp_path)]) == 2
        err = capsys.readouterr().err.strip()
        assert err.count("\n") == 0 and "error" in err and "Traceback" not in err


def test_add_parser_registers_simulate():
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers(dest="command")
    cli.add_parser(sub)
    args = parser.parse_args(["simulate", "fign2", "--set", "a.b=1", "--resume",
                              "--scheduler", "tcp://127.0.0.1:8786"])
    assert args.func is cli.run and args.resume and args.scheduler.startswith("tcp://")


#: A tiny dense walled slab (seconds): 1500 gas particles in 20 cells, 8 batches.
SLAB_TOML = """name = "tiny_slab"
[system]
d = 3
M = 2.0
omega = 2.0
phi = 0.1
alpha = 0.9
[geometry]
kind = "slab"
length = 10.0
cells = 20
bulk_margin = 1.0
intruder_margin = 1.0
[budget]
particles = 1500
intruders = 300
dt = 0.01
sample_every = 0.2
equilibration = 1.0
duration = 2.0
batches = 8
seed = 7
"""


def test_slab_scene_text_and_json(tmp_path, capsys):
    """A slab through the CLI: the text line is the SlabResult's headline (Lambda with its
    status, gamma, phi_bulk, the theory at COMPARE_ORDERS), --json the keys of its summary()
    and of result.json; --set reaches the optional [enskog] section too."""
    from granseg.dsmc import SlabResult
    from granseg.parameters import COMPARE_ORDERS

    scene = tmp_path / "slab.toml"
    scene.write_text(SLAB_TOML)
    common = [str(scene), "--set", "enskog.contact0=0.5", "--out", str(tmp_path / "o")]
    assert cli.main(["simulate", *common]) == 0
    text = capsys.readouterr().out.strip()
    assert text.startswith("tiny_slab: Lambda = ") and "gamma = " in text and "phi_bulk = " in text
    assert all(f"[{k}]" in text for k in COMPARE_ORDERS)
    assert cli.main(["simulate", *common, "--resume", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    stored = json.loads((tmp_path / "o" / "tiny_slab" / "result.json").read_text())
    assert set(out) == set(stored) == set(SlabResult.from_json(stored).summary())
    assert out["scene"]["enskog"]["contact0"] == 0.5 and out["Lambda_status"]
    assert list(out["Lambda_theory"]) == [str(k) for k in COMPARE_ORDERS]
    assert text == SlabResult.from_json(out).headline()  # resumed: the same run, the same line


def test_help_describes_both_geometries(capsys):
    """`granseg simulate --help` names the homogeneous box and the slab wing, and --set's
    help the optional [enskog] section; so does the package's docstring."""
    import pytest

    import granseg.dsmc

    with pytest.raises(SystemExit):
        cli.main(["simulate", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "homogeneous box" in text and "slab" in text and "periodic box" in text
    assert "enskog.contact0" in text
    assert "SlabResult" in granseg.dsmc.__doc__ and "Result (homogeneous" in granseg.dsmc.__doc__
