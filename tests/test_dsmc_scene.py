"""Scenes: validation messages name the key and the allowed range; sweeps and overrides;
the simulate CLI turns bad input and OS errors into one line and exit code 2."""
import importlib
import math

import pytest

import granseg
from granseg.dsmc import builtin_names, campaign, cli, load_scene, run_campaign
from granseg.dsmc.scene import parse_value
from granseg.parameters import M_RANGE, OMEGA_RANGE


def base(**system):
    return {"system": {"d": 3, "M": 2.0, "omega": 2.0, "phi": 0.2, "alpha": 0.9, **system}}


@pytest.mark.parametrize("key, value, allowed", [
    ("alpha", 0.0, r"\(0, 1\]"), ("alpha", 1.2, r"\(0, 1\]"), ("alpha0", -0.1, r"\(0, 1\]"),
    ("phi", 0.64, r"\[0, 0.64\)"), ("phi", -0.1, r"\[0, 0.64\)"),
    ("M", 0.0, r"a finite number in \[1e-12, 1e\+12\]"),
    ("omega", -1.0, r"a finite number in \[0.0001, 10000\]"), ("d", 4, "2 or 3"),
])
def test_out_of_range_names_key_and_range(key, value, allowed):
    with pytest.raises(ValueError, match=rf"system\.{key} = .*allowed: {allowed}"):
        load_scene(base(**{key: value}))


def test_disks_allow_denser_packing():
    assert load_scene(base(d=2, phi=0.7)).system()["phi"] == 0.7
    with pytest.raises(ValueError, match=r"system\.phi .*\[0, 0.82\) for d = 2"):
        load_scene(base(d=2, phi=0.85))


def test_unknown_keys_are_rejected():
    with pytest.raises(ValueError, match=r"unknown key 'system\.beta'"):
        load_scene(base(beta=1))
    with pytest.raises(ValueError, match=r"unknown key 'budget\.steps'"):
        load_scene({**base(), "budget": {"steps": 3}})
    with pytest.raises(ValueError, match=r"unknown key 'physics'"):
        load_scene({**base(), "physics": {}})
    with pytest.raises(ValueError, match=r"sweep\.dt"):
        load_scene({**base(), "sweep": {"dt": [1e-3]}})


def test_builtin_scenes_are_the_paper_sweeps():
    assert {"fign2", "mu2", "mu15"} <= set(builtin_names())
    for name, masses in [("fign2", {0.125, 2.0}), ("mu2", {0.125, 2.0}), ("mu15", {0.2, 0.5})]:
        sc = load_scene(name)
        pts = list(sc.points())
        assert {p.system()["M"] for p in pts} == masses
        assert all(p.system()["alpha0"] == p.system()["alpha"] for p in pts)
        assert all((p.system()["d"], p.system()["omega"], p.system()["phi"]) == (3, 2.0, 0.2)
                   for p in pts)
        assert len({p["budget"]["seed"] for p in pts}) == len(pts)  # independent streams
    assert load_scene("mu2")["observables"]["D0"]


def test_overrides_and_values():
    sc = load_scene("mu2", {"system.alpha": 0.8, "budget.duration": 10.0, "sweep.M": [1.0]})
    pts = list(sc.points())
    assert len(pts) == 1 and pts[0].system()["alpha0"] == 0.8 and pts[0].system()["M"] == 1.0
    assert parse_value("[0.5, 1]") == [0.5, 1] and parse_value("true") is True
    with pytest.raises(ValueError, match="unknown key 'system.foo'"):
        load_scene("mu2", {"system.foo": 1})
    with pytest.raises(ValueError, match="no scene file"):
        load_scene("no_such_scene")


# -- finite numbers only ---------------------------------------------------------------------------
@pytest.mark.parametrize("key, value", [
    ("system.M", math.inf), ("system.M", math.nan), ("system.omega", math.inf),
    ("system.phi", math.nan), ("system.alpha", math.nan), ("system.alpha0", -math.inf),
    ("budget.duration", math.inf), ("budget.equilibration", math.inf), ("budget.dt", math.nan),
    ("budget.sample_every", math.inf), ("budget.checkpoint_every", math.inf),
    ("observables.msd_segment", math.inf), ("observables.msd_fit_from", math.nan),
])
def test_non_finite_values_name_the_key(key, value):
    """inf and nan are valid TOML; a scene rejects them by key (not OverflowError/brentq)."""
    with pytest.raises(ValueError, match=rf"{key.replace('.', '[.]')} = (inf|-inf|nan) is "
                                         r"invalid; allowed: "):
        load_scene(base(), {key: value})


def test_set_inf_from_the_command_line_syntax_is_rejected():
    assert parse_value("inf") == math.inf
    with pytest.raises(ValueError, match=r"budget\.duration = inf .*finite"):
        load_scene("mu2", {"budget.duration": parse_value("inf")})
    with pytest.raises(ValueError, match=r"system\.M = inf .*finite number in \[1e-12, 1e\+12\]"):
        load_scene("mu2", {"system.M": parse_value("inf")})
    with pytest.raises(ValueError, match=r"system\.M = .*finite"):  # an int beyond float
        load_scene(base(M=10 ** 400))


# -- upper limits ----------------------------------------------------------------------------------
@pytest.mark.parametrize("key, value, allowed", [
    ("system.M", 1e13, r"\[1e-12, 1e\+12\]"), ("system.M", 1e-13, r"\[1e-12, 1e\+12\]"),
    ("system.omega", 2e4, r"\[0.0001, 10000\]"), ("system.omega", 5e-5, r"\[0.0001, 10000\]"),
    ("budget.particles", 10 ** 11, r"<= 5e\+07 per species \(each takes 32 B of state"),
    ("budget.intruders", 60_000_000, r"<= 5e\+07 per species \(each takes 64 B of state"),
    ("budget.duration", 3.6e8, r"\(budget.equilibration \+ budget.duration\) / budget.dt "
                               r"<= 1e\+10 steps"),  # 1e5 hours
    ("budget.duration", 1e7, r"/ budget.sample_every <= 1e\+07 samples"),
])
def test_upper_limits_name_the_key_and_range(key, value, allowed):
    extra = {"budget.dt": 0.05} if "samples" in allowed else {}  # 2e8 steps: the samples limit
    with pytest.raises(ValueError, match=rf"{key.replace('.', '[.]')} = .*allowed: .*{allowed}"):
        load_scene(base(), {key: value, **extra})


def test_limits_admit_the_paper_budget_and_the_window_edges():
    """The limits leave room for the paper's 2e6 particles; the M and omega window is the one
    in which the theory solver returns finite coefficients (both Sonine orders): the one
    window of granseg.parameters, which the scene takes instead of a second definition."""
    load_scene(base(), {"budget.particles": 2_000_000, "budget.intruders": 2_000_000,
                        "budget.duration": 1000.0})
    for M in M_RANGE:
        for om in OMEGA_RANGE:
            load_scene(base(M=M, omega=om, alpha=0.5))
            for order in (1, 2):
                c = granseg.coefficients(d=3, M=M, omega=om, phi=0.2, alpha=0.5, order=order)
                assert math.isfinite(float(c.D0_star)), (M, om, order)


# -- workers ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("workers", [0, -2, True, 1.5])
def test_bad_workers_are_rejected_by_name(workers):
    with pytest.raises(ValueError, match=r"--workers = .* allowed: an integer >= 1"):
        run_campaign("mu2", workers=workers)


# -- the CLI: one line, exit code 2 ----------------------------------------------------------------
def _one_line_exit_2(argv, capsys):
    assert cli.main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and err.startswith("granseg simulate: error: "), err
    assert "Traceback" not in err
    return err


@pytest.mark.parametrize("setting, key", [
    ("budget.duration=inf", "budget.duration"), ("system.M=inf", "system.M"),
    ("system.M=nan", "system.M"), ("budget.particles=100000000000", "budget.particles"),
])
def test_cli_non_finite_and_oversized_values(setting, key, tmp_path, capsys):
    err = _one_line_exit_2(["simulate", "mu2", "--set", setting, "--out", str(tmp_path)], capsys)
    assert key in err and "allowed" in err


@pytest.mark.parametrize("workers", ["0", "-1"])
def test_cli_workers_below_one(workers, tmp_path, capsys):
    err = _one_line_exit_2(["simulate", "mu2", "--workers", workers, "--out", str(tmp_path)],
                           capsys)
    assert "--workers" in err


def test_cli_out_is_an_existing_file(tmp_path, capsys):
    f = tmp_path / "file"
    f.write_text("")
    for out in (f, f / "sub"):  # FileExistsError, NotADirectoryError
        err = _one_line_exit_2(["simulate", "mu2", "--out", str(out)], capsys)
        assert "--out" in err and str(out) in err


def test_cli_unreachable_scheduler(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(campaign, "SCHEDULER_CONNECT_TIMEOUT", 1.0)
    err = _one_line_exit_2(["simulate", "mu2", "--scheduler", "tcp://127.0.0.1:1",
                            "--out", str(tmp_path)], capsys)
    assert "tcp://127.0.0.1:1" in err


def test_cli_memory_error(tmp_path, capsys, monkeypatch):
    def oom(*args, **kwargs):
        raise MemoryError()

    monkeypatch.setattr(importlib.import_module("granseg.dsmc.dispatch"), "simulate", oom)
    err = _one_line_exit_2(["simulate", "mu2", "--set", "sweep.M=[2.0]", "--set",
                            "sweep.alpha=[0.9]", "--out", str(tmp_path)], capsys)
    assert "out of memory" in err and "budget.particles" in err
