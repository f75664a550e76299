"""The intruder chemical potential mu0 by the virial route (derivations/chemical_potential.py)
and the dense-disk theory it opens (d = 2, phi > 0).

References: the printed (7.4) (spheres, where the answer is known); exact statistical
mechanics limits (a point intruder is inserted with probability 1 - phi; the second virial
coefficient of the intruder-gas pair is half its excluded volume); the paper's own identities
for mechanically equivalent particles (gamma = 1, D^T* = 0, D0* = -D*); the dilute limits
D*[1] = -M/nu_D*, D^T*[1] = (gamma - M)/nu_D* of (5), (n3) at phi = 0.
"""
import mpmath as mp
import numpy as np
import pytest
import sympy as sp

import granseg
from derivations import chemical_potential as cp, closures, first_sonine, second_sonine
from derivations import temperature_ratio as tr
from derivations.symbols import (
    M, alpha, alpha0, chi, chi0, dchi, dchi0, dgamma, dmu0, gamma, omega, phi,
)

HS, HD = closures.HARD_SPHERES, closures.HARD_DISKS
ROUTES = {3: (cp.bghll, HS), 2: (cp.jenkins_mancini, HD)}


@pytest.fixture(scope="module")
def derived():
    """mu0_ex/T from the virial route, per dimension (a few seconds of SymPy each)."""
    return {d: cp.tracer_mu0_excess(d, contact) for d, (contact, _) in ROUTES.items()}


def test_sphere_route_reproduces_the_printed_7_4(derived):
    """The method checked where the answer is known: BGHLL contact values -> (7.4) exactly."""
    assert sp.simplify(derived[3] - HS.mu0_excess) == 0


def test_disk_closure_entry_is_the_derived_mu0(derived):
    assert sp.simplify(derived[2] - HD.mu0_excess) == 0


@pytest.mark.parametrize("d", [3, 2])
def test_mixture_contact_values_reduce_to_the_package_closures(d):
    """Tracer limit of the mixture g_ij (units sigma = 1, phi = v_d n): g_11 = chi, g_01 = chi0."""
    contact, cl = ROUTES[d]
    g = contact(d, [phi / cp.particle_volume(d), 0], [sp.Integer(1), omega])
    assert sp.simplify(g[0][0] - cl.chi) == 0
    assert sp.simplify(g[0][1] - cl.chi0) == 0 and sp.simplify(g[1][0] - cl.chi0) == 0


@pytest.mark.parametrize("d", [3, 2])
def test_tracer_gibbs_duhem(d):
    """phi d(mu0_ex/T)/d phi = d(p/T)/d n0 |_(n, n0 = 0) - 1 (the Maxwell relation
    d mu0/d n = d mu/d n0 with n d mu/d n0 = d p/d n0 - T at n0 -> 0), with the closure entry
    (for spheres the printed (7.4)) against the mixture pressure differentiated in (n, n0)."""
    contact, cl = ROUTES[d]
    residual = cl.dmu0 - (cp.tracer_pressure_derivative(d, contact) - 1)
    assert sp.simplify(residual) == 0
    # ... and numerically (50 digits), relative to the size of dmu0, at 50 random (phi, omega)
    f = sp.lambdify((phi, omega), [residual, cl.dmu0], "mpmath")
    rng = np.random.default_rng(14)
    with mp.workdps(50):
        worst = max(abs(r / m) for r, m in (f(mp.mpf(p), mp.mpf(w)) for p, w in
                                            zip(rng.uniform(0.01, 0.8, 50), rng.uniform(0.1, 10, 50))))
    assert worst < 1e-40


@pytest.mark.parametrize("d", [3, 2])
def test_gibbs_duhem_at_omega_one(d):
    """At omega = 1 the intruder is a gas particle: phi d(mu/T)/d phi = beta - 1 with the
    elastic pressure p* = 1 + 2^(d-1) phi chi of the dimension's own chi (Henderson for disks)."""
    cl = ROUTES[d][1]
    p_el = 1 + 2 ** (d - 1) * cl.chi * phi
    assert sp.simplify(cl.dmu0.subs(omega, 1) - (sp.diff(phi * p_el, phi) - 1)) == 0


@pytest.mark.parametrize("d", [3, 2])
def test_point_intruder_and_second_virial_limits(d):
    """omega -> 0: mu0_ex = -ln(1 - phi) exactly (insertion probability of a point);
    phi -> 0: mu0_ex = n * (excluded volume of the pair) = (1 + omega)^d phi + O(phi^2)."""
    cl = ROUTES[d][1]
    assert sp.simplify(cl.mu0_excess.subs(omega, 0) + sp.log(1 - phi)) == 0
    first = sp.series(cl.mu0_excess, phi, 0, 2).removeO()
    assert sp.simplify(first - (1 + omega) ** d * phi) == 0


def _mechanically_equivalent(expr, cl):
    sub = {M: 1, omega: 1, alpha0: alpha, gamma: 1}
    expr = expr.subs(dgamma, tr.dgamma_dphi(2)).subs(sub)
    return expr.subs({chi0: cl.chi0.subs(omega, 1), dchi0: cl.dchi0.subs(omega, 1),
                      dmu0: cl.dmu0.subs(omega, 1), chi: cl.chi, dchi: cl.dchi})


@pytest.mark.parametrize("module", [first_sonine, second_sonine], ids=["order1", "order2"])
def test_mechanically_equivalent_disks(module):
    """d = 2 with the disk closures: D^T* = 0 and D0* = -D* identically in phi and alpha."""
    c = module.coefficients(sp.Integer(2))  # rational in phi, alpha: cancel decides zero
    assert sp.cancel(sp.together(_mechanically_equivalent(c["DT_star"], HD))) == 0
    assert sp.cancel(sp.together(_mechanically_equivalent(c["D0_star"] + c["D_star"], HD))) == 0
    assert _mechanically_equivalent(c["D0_star"], HD).subs({phi: 0.4, alpha: 0.5}) > 0


@pytest.mark.parametrize("order", [1, 2])
def test_mechanically_equivalent_disks_through_the_kernels(order):
    phi_ = np.array([0.05, 0.2, 0.4, 0.7])[:, None]
    alpha_ = np.array([0.3, 0.7, 1.0])
    c = granseg.coefficients(d=2, M=1.0, omega=1.0, phi=phi_, alpha=alpha_, order=order)
    np.testing.assert_allclose(c.gamma, 1.0, rtol=1e-13)
    np.testing.assert_allclose(c.D0_star + c.D_star, 0.0, atol=1e-12 * np.max(c.D0_star))
    np.testing.assert_allclose(c.DT_star, 0.0, atol=1e-12 * np.max(c.D0_star))
    lam = granseg.thermal_diffusion_factor(d=2, M=1.0, omega=1.0, phi=phi_, alpha=alpha_,
                                           gstar=-1.0, order=order)
    np.testing.assert_allclose(lam, 0.0, atol=1e-11)


@pytest.mark.parametrize("order", [1, 2])
def test_disks_dense_tend_to_dilute(order):
    """phi -> 0 is continuous onto the dilute disk results, which at order 1 are
    D*[1] = -M/nu_D*, D^T*[1] = (gamma - M)/nu_D* ((5), (n3) at phi = 0)."""
    kw = dict(d=2, M=np.array([0.125, 2.0, 10.0]), omega=np.array([0.5, 2.0, 3.0]),
              alpha=0.7, alpha0=0.8, order=order)
    c0 = granseg.coefficients(phi=0.0, **kw)
    c1 = granseg.coefficients(phi=1e-9, **kw)
    for f in ("gamma", "D0_star", "D_star", "DT_star"):
        np.testing.assert_allclose(getattr(c1, f), getattr(c0, f), rtol=1e-7)
    if order == 1:
        np.testing.assert_allclose(c0.D_star, -kw["M"] / c0.nu_D_star, rtol=1e-13)
        np.testing.assert_allclose(c0.DT_star, (c0.gamma - kw["M"]) / c0.nu_D_star, rtol=1e-13)


def test_disks_phi_limit_is_random_close_packing():
    granseg.coefficients(d=2, M=2.0, omega=2.0, phi=0.81, alpha=0.9)
    with pytest.raises(ValueError, match=r"^phi\b.*0\.82"):
        granseg.coefficients(d=2, M=2.0, omega=2.0, phi=0.82, alpha=0.9)


@pytest.mark.parametrize("order", [1, 2])
def test_disk_phase_boundary_passes_through_mechanical_equivalence(order):
    """granseg.phase_diagram(d=2, ...): at omega = 1 the only boundary point is M = 1, where
    Lambda = 0 identically (the d = 2 version of fig3: phi = 0.1, alpha = 0.8, g* = 0)."""
    pd = granseg.phase_diagram(d=2, phi=0.1, alpha=0.8, order=order, grid=(21, 41))
    np.testing.assert_allclose(pd.boundary_at(1.0), [1.0], atol=1e-8)


def test_cli_phase_takes_d(tmp_path, capsys):
    from granseg.cli import main

    assert main(["phase", "--d", "2", "--phi", "0.1", "--alpha", "0.8", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "phase_d2_phi0.1" in out and "omega = 1: M on the boundary = 1\n" in out
    assert main(["phase", "--d", "2", "--phi", "0.82", "--alpha", "0.8", "--out", str(tmp_path)]) == 2
    assert capsys.readouterr().err.startswith("granseg: error: phi")
