"""The specialized kernels: operator selection, exact conservation, collision frequencies."""
import math

import numpy as np
import pytest

from granseg.dsmc import load_scene, simulate
from granseg.dsmc.homogeneous.spec import spec_for
from granseg.dsmc.kernels import load, load_sampler, render
from granseg.dsmc.homogeneous.layout import COUNTS
from granseg.dsmc.homogeneous.setup import initial_state, setup, velocities


def scene(**kw):
    sy = {"d": 3, "M": 2.0, "omega": 2.0, "phi": 0.2, "alpha": 0.8}
    sy.update(kw.pop("system", {}))
    raw = {"system": sy, "effects": kw.pop("effects", {}),
           "observables": kw.pop("observables", {}),
           "budget": {"particles": 2000, "intruders": 2000, "duration": 1.0,
                      "equilibration": 0.0, **kw.pop("budget", {})}}
    return load_scene(raw)


def test_scene_without_an_effect_runs_a_kernel_without_it():
    full = spec_for(scene(observables={"D0": True, "msd_segment": 1.0, "msd_fit_from": 0.5}))
    assert {"thermostat_kicks", "intruder_streaming", "enskog_chi"} <= set(full.operators)
    assert "_normal_slow(" in render(full) and "intr[i, 3] +=" in render(full)

    free = spec_for(scene(effects={"thermostat": False}))
    assert "thermostat_kicks" not in free.operators
    src = render(free)
    assert "_normal" not in src and "gas[i, 3] = step" not in src  # no thermostat code

    dilute = spec_for(scene(system={"phi": 0.0}))
    assert "enskog_chi" not in dilute.operators and "p[7]" not in render(dilute)
    boltz = spec_for(scene(effects={"dense": False}))
    assert "enskog_chi" not in boltz.operators

    no_d0 = spec_for(scene())
    assert "intruder_streaming" not in no_d0.operators and "intr[i, 3]" not in render(no_d0)

    gas_only = spec_for(scene(observables={"gamma": False, "cooling_rate": False},
                              budget={"intruders": 0}))
    assert gas_only.operators == ["gas_gas_collisions", "enskog_chi", "thermostat_kicks"]
    assert "intr[" not in render(gas_only) and "eloss" not in render(gas_only)
    # alpha = 1: xi^2 = zeta T/m = 0, so the thermostat operator is dropped
    assert "thermostat_kicks" not in spec_for(scene(system={"alpha": 1.0})).operators
    for spec in (full, free, dilute, boltz, no_d0, gas_only):  # each is valid Python
        compile(render(spec), spec.key, "exec")


def _run_kernel(sc, n_steps):
    su, spec = setup(sc), spec_for(sc)
    st = initial_state(sc, su)
    k = load(spec)
    k.advance(n_steps, 0, st["gas"], st["intr"], st["gb"], su.intr_bounds, st["rng"],
              st["carry"], st["counts"], su.params)
    return st


@pytest.mark.parametrize("d", [2, 3])
def test_elastic_free_gas_conserves_energy_and_momentum_to_rounding(d):
    sc = scene(system={"d": d, "alpha": 1.0, "M": 0.5, "omega": 1.5},
               effects={"thermostat": False}, budget={"group_size": 500})  # 4 groups
    su = setup(sc)
    st0 = initial_state(sc, su)
    v, v0 = velocities(st0, d)
    e0, p0 = np.einsum("ij,ij", v, v), v.sum(axis=0)
    e00 = 0.5 * su.M * np.einsum("ij,ij", v0, v0)
    st = _run_kernel(sc, 8000)  # 2/nu: several collisions per particle
    assert st["counts"][:, COUNTS.coll_gg].sum() > 2 * 2000
    v, v0 = velocities(st, d)
    e1 = np.einsum("ij,ij", v, v)
    assert abs(e1 / e0 - 1) < 1e-12
    assert np.abs(v.sum(axis=0) - p0).max() < 1e-11
    # alpha0 = 1: intruder-gas collisions conserve energy in the elastic equilibrium on average
    e01 = 0.5 * su.M * np.einsum("ij,ij", v0, v0)
    assert st["counts"][:, COUNTS.coll_ig].sum() > 1000 and abs(e01 / e00 - 1) < 0.2


@pytest.mark.parametrize("d, phi", [(3, 0.3), (2, 0.4)])
def test_collision_frequencies_match_the_exact_enskog_values(d, phi):
    """Elastic, Maxwellian: nu_coll = n chi sigma^(d-1) int dsigma Theta(s.g)(s.g) <|g|>
    = n chi sigma^(d-1) [pi^((d-1)/2)/Gamma((d+1)/2)] [2 sqrt(T/m) Gamma((d+1)/2)/Gamma(d/2)]
    = 2 pi^((d-1)/2)/Gamma(d/2) n chi sigma^(d-1) sqrt(T/m) per gas particle (Chapman &
    Cowling, sec. 16.3, times chi: 4 n sigma^2 chi sqrt(pi T/m) for d = 3); the intruder's:
    sigma -> sigma12 = (sigma+sigma0)/2, chi -> chi0, 2T/m -> T/m + T0/m0."""
    M, om = 0.25, 1.5
    res = simulate({"system": {"d": d, "M": M, "omega": om, "phi": phi, "alpha": 1.0},
                    "observables": {"cooling_rate": False},
                    "budget": {"particles": 20000, "intruders": 5000, "duration": 6.0,
                               "equilibration": 0.5, "sample_every": 0.5}}, progress=False)
    if d == 3:
        chi = (1 - phi / 2) / (1 - phi) ** 3
        w = om / (1 + om)
        chi0 = 1 / (1 - phi) + 3 * w * phi / (1 - phi) ** 2 + 2 * w * w * phi**2 / (1 - phi) ** 3
    else:
        chi = (1 - 7 * phi / 16) / (1 - phi) ** 2
        chi0 = 1 / (1 - phi) + 9 / 8 * om / (1 + om) * phi / (1 - phi) ** 2
    pref = 2 * math.pi ** ((d - 1) / 2) / math.gamma(d / 2)
    nu = math.sqrt(2 * res.T)
    gas = pref * chi * math.sqrt(res.T) / nu
    intr = pref * chi0 * ((1 + om) / 2) ** (d - 1) * math.sqrt(
        (res.T + res.gamma * res.T / M) / 2) / nu
    n_gg = res.timeseries["coll_gg"][-1] - res.timeseries["coll_gg"][0]
    n_ig = res.timeseries["coll_ig"][-1] - res.timeseries["coll_ig"][0]
    # Counting error ~ 1/sqrt(n); the intruder rate also carries the error of gamma.
    assert abs(res.nu_coll_gas / gas - 1) < 5 / math.sqrt(n_gg) + 1e-3
    assert abs(res.nu_coll_intruder / intr - 1) < 5 / math.sqrt(n_ig) + 2.5 * res.gamma_err
    assert res.exceedances < 20


def test_ziggurat_normals_are_standard_normal():
    z = load_sampler().draw_normals(np.array([1, 2, 3, 4], dtype=np.uint64), 1_000_000)
    n = z.size
    assert abs(z.mean()) < 5 / math.sqrt(n)
    assert abs(z.var() - 1) < 5 * math.sqrt(2 / n)
    assert abs((z**4).mean() - 3) < 5 * math.sqrt(96 / n)
    assert abs((np.abs(z) > 3.6541528853610088).mean() / 2.5816e-4 - 1) < 0.1  # the tail
