"""Scenes: validation messages name the key and the allowed range; sweeps and overrides."""
import pytest

from granseg.dsmc import builtin_names, load_scene
from granseg.dsmc.scene import parse_value


def base(**system):
    return {"system": {"d": 3, "M": 2.0, "omega": 2.0, "phi": 0.2, "alpha": 0.9, **system}}


@pytest.mark.parametrize("key, value, allowed", [
    ("alpha", 0.0, r"\(0, 1\]"), ("alpha", 1.2, r"\(0, 1\]"), ("alpha0", -0.1, r"\(0, 1\]"),
    ("phi", 0.64, r"\[0, 0.64\)"), ("phi", -0.1, r"\[0, 0.64\)"),
    ("M", 0.0, "> 0"), ("omega", -1.0, "> 0"), ("d", 4, "2 or 3"),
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
