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
