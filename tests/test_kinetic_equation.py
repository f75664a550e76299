"""The two kinetic equations for the intruder (derivations/contact_rule.py): the standard
Enskog equation (chi0 read at the midpoint of the centres) and the revised one (the
paper's, through the chemical potential (7.4)). Each test names the source of its reference.
"""
import json

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import brentq

from derivations import closures, contact_rule as cr, first_sonine, higher_sonine as hs
from derivations import second_sonine as ss
from derivations.symbols import M, STATE, alpha0, chi0, contact, d, dchi0, dmu0, gamma, omega, phi

import granseg
from granseg import chain, parameters
from granseg.cli import main as cli_main

D3, D2 = sp.Integer(3), sp.Integer(2)


# --------------------------------------------------------------------------------------
# The derivation (K2)-(K8)
# --------------------------------------------------------------------------------------
def test_density_factor_is_the_product_rule():
    """(K2)-(K3): d/d eps [chi0(n(z + c eps)) n(z + eps)] = n' [chi0 + c phi chi0'] (by hand)."""
    assert sp.expand(cr.density_factor() - (chi0 + contact * phi * dchi0)) == 0


@pytest.mark.parametrize("d_", [D3, D2, d], ids=str)
def test_slot_value_of_the_contact_rule(d_):
    """(K6): X(c) = 2^d phi ((1+omega)/2)^d [chi0 + c phi chi0'] (the closed form written in
    the module docstring; d = 3: (4 pi/3) n sigma12^3 [...], with 4 pi n sigma^3/3 = 8 phi)."""
    want = 2**d_ * phi * ((1 + omega) / 2) ** d_ * (chi0 + contact * phi * dchi0)
    assert sp.simplify(cr.transfer_coefficient(contact, d_) - want) == 0


@pytest.mark.parametrize("N", range(1, hs.N_MAX + 1))
@pytest.mark.parametrize("d_", [D3, D2], ids=str)
def test_the_contact_rule_is_the_slot_replacement_at_every_order(N, d_):
    """(K4) = (K5) with dmu0 -> X(c), row by row, for every emitted and derived order: the
    rows built from the displaced contact value equal the package's revised rows with the
    slot replaced; and the revised rows are linear in the slot (it enters nowhere else)."""
    rev = hs.intruder_sources(N, d_)["C0"]
    direct = cr.density_source_rows(N, d_, contact)
    x = cr.transfer_coefficient(contact, d_)
    for j in range(N):
        assert sp.diff(rev[j], dmu0, 2) == 0
        assert sp.simplify(direct[j] - rev[j].subs(dmu0, x)) == 0
    # the other two sources carry no slot: D0*, D^T* are the same in both equations (K3)
    src = hs.intruder_sources(N, d_)
    assert not (src["B0"].free_symbols | src["A0"].free_symbols) & {dmu0}


@pytest.mark.parametrize("d_", [D3, D2, d], ids=str)
def test_first_and_second_sonine_take_the_slot_only_in_Y1_Y2(d_):
    """(5), (a1)-(a3): D0* and D^T* do not contain dmu0; D* contains it only through Y1* (a6)
    and Y2* (a7), whose collisional parts are the derived rows times the slot factor
    (second_sonine.collisional_source_rows): with the slot at X(c) that factor is (K4)'s."""
    for c1 in (first_sonine.coefficients(d_), ss.coefficients(d_)):
        assert dmu0 not in c1["D0_star"].free_symbols | c1["DT_star"].free_symbols
    r0, r1 = ss.collisional_source_rows(d_)["n"]
    x = cr.transfer_coefficient(contact, d_)
    y1 = ((gamma + M) / (2 * (1 + M)) * dmu0 * (1 + alpha0)).subs(dmu0, x)
    y2 = (gamma**2 * ss.Y2_star(d_, printed=True)).subs(dmu0, x)
    want = cr.transfer_rows_factor(d_, contact)
    assert sp.simplify(y1 / r0 - want) == 0
    assert sp.simplify(y2 / r1 - want) == 0


@pytest.mark.parametrize("dim", [3, 2])
def test_equal_sizes_make_the_two_equations_identical(dim):
    """(K7) at omega = 1, every phi: X(1/2) = phi d(mu0/T)/d phi for the closures of both
    dimensions ((7.2)-(7.4); disks: Henderson, Jenkins-Mancini, derived mu0). Reference: the
    one-component identity n d(mu/T)/dn = beta - 1 = d(phi p*)/d phi - 1."""
    x = cr.with_closure(cr.standard_transfer(sp.Integer(dim)), dim).subs(omega, 1)
    assert sp.simplify(x - closures.CLOSURES[dim].dmu0.subs(omega, 1)) == 0
    cl = closures.CLOSURES[dim]
    beta_minus_1 = sp.diff(phi * 2 ** (dim - 1) * phi * cl.chi, phi)  # p* - 1 = 2^(d-1) phi chi
    assert sp.simplify(x - beta_minus_1) == 0
    assert sp.simplify(cr.consistent_contact_closed(dim).subs(omega, 1) - sp.Rational(1, 2)) == 0


@pytest.mark.parametrize("dim", [3, 2])
def test_dilute_limits_agree(dim):
    """(K7) phi -> 0: both slots are 2^d phi ((1+omega)/2)^d + O(phi^2) (the excluded volume
    of the second virial coefficient of the pair)."""
    lead = (1 + omega) ** dim
    for s in (cr.with_closure(cr.standard_transfer(sp.Integer(dim)), dim), closures.CLOSURES[dim].dmu0):
        assert sp.simplify(sp.limit(s / phi, phi, 0) - lead) == 0
    # and they part at second order for omega != 1 (the difference is physics, not zero)
    diff2 = sp.limit((cr.with_closure(cr.standard_transfer(sp.Integer(dim)), dim)
                      - closures.CLOSURES[dim].dmu0) / phi**2, phi, 0)
    assert sp.simplify(diff2.subs(omega, 1)) == 0 and diff2.subs(omega, 2) != 0


def test_revised_slot_is_the_printed_chemical_potential():
    """slot('revised') is the symbol dmu0, whose closure value is phi d/dphi of (7.4) as printed."""
    assert cr.slot("revised") == dmu0
    L = sp.log(1 - phi)
    printed = (-L + 3 * omega * phi / (1 - phi) + 3 * omega**2 * (L + phi * (2 - phi) / (1 - phi) ** 2)
               - omega**3 * (2 * L + phi * (1 - 6 * phi + 3 * phi**2) / (1 - phi) ** 3))  # (7.4)
    assert sp.simplify(closures.HARD_SPHERES.dmu0 - phi * sp.diff(printed, phi)) == 0
    with pytest.raises(ValueError, match="enskog"):
        cr.slot("midpoint")


# --------------------------------------------------------------------------------------
# Numbers: the size of the difference and the consistent contact point
# --------------------------------------------------------------------------------------
def _values(dim, ph, w):
    cl = closures.CLOSURES[dim]
    at = {phi: ph, omega: w}
    return (float(cr.with_closure(cr.standard_transfer(sp.Integer(dim)), dim).subs(at)),
            float(cl.dmu0.subs(at)))


@pytest.mark.parametrize("ph, percent", [(0.1, 5.2687), (0.2, 9.7059), (0.3, 13.4424)])
def test_standard_slot_lies_below_the_chemical_potential(ph, percent):
    """omega = 2, spheres: 1 - X(1/2)/(phi d(mu0/T)/d phi), computed independently here from
    (7.3), (7.4) with floats; the percentages stated for these three phi (5.3, 9.7, 13.4 %)
    are confirmed. At phi = 0.2 exactly: 1 - 14.390625/15.9375 = 33/340."""
    cl = closures.HARD_SPHERES
    w = 2.0
    chi0_ = 1 / (1 - ph) + 3 * w / (1 + w) * ph / (1 - ph) ** 2 + 2 * w**2 / (1 + w) ** 2 * ph**2 / (1 - ph) ** 3
    h = 1e-6
    f = sp.lambdify(phi, cl.chi0.subs(omega, w))
    dchi0_ = (f(ph + h) - f(ph - h)) / (2 * h)
    x = 8 * ph * ((1 + w) / 2) ** 3 * (chi0_ + 0.5 * ph * dchi0_)
    mu = sp.lambdify(phi, cl.mu0_excess.subs(omega, w))
    dmu = ph * (mu(ph + h) - mu(ph - h)) / (2 * h)
    assert 100 * (1 - x / dmu) == pytest.approx(percent, abs=2e-4)
    sx, sm = _values(3, ph, w)
    assert 100 * (1 - sx / sm) == pytest.approx(percent, abs=2e-4)
    if ph == 0.2:
        assert 1 - sx / sm == pytest.approx(33 / 340, rel=1e-12)


def _c_star_root(dim, ph, w):
    """c with X(c) = phi d(mu0/T)/d phi by bracketing (independent of the closed form)."""
    cl = closures.CLOSURES[dim]
    at = {phi: ph, omega: w}
    c0, dc0, dm = (float(e.subs(at)) for e in (cl.chi0, cl.dchi0, cl.dmu0))
    K = 2.0**dim * ph * ((1 + w) / 2) ** dim
    return brentq(lambda c: K * (c0 + c * ph * dc0) - dm, -5.0, 5.0, xtol=1e-15)


@pytest.mark.parametrize("dim", [3, 2])
@pytest.mark.parametrize("ph, w", [(0.1, 2.0), (0.3, 3.0), (0.05, 0.5), (0.4, 1.5)])
def test_consistent_contact_point_closed_form(dim, ph, w):
    """(K8) closed form vs a root-find of X(c) = phi d(mu0/T)/d phi."""
    c_closed = float(cr.consistent_contact_closed(dim).subs({phi: ph, omega: w}))
    assert c_closed == pytest.approx(_c_star_root(dim, ph, w), abs=1e-12)


def test_consistent_contact_point_known_values():
    """c* = 1/2 at omega = 1 (one-component Enskog); 0.6958 at omega = 2, phi = 0.1 (the
    value the Enskog slab DSMC uses, granseg.dsmc.slab.enskog.contact0_consistent); the
    dilute limit 2 w^2 (2w + 3)/((1 + w)^2 (4w + 1)) (from the closed form)."""
    cs = cr.consistent_contact_closed(3)
    assert float(cs.subs({phi: 0.3, omega: 1})) == pytest.approx(0.5, abs=1e-15)
    c2 = float(cs.subs({phi: 0.1, omega: 2}))
    assert c2 == pytest.approx(0.69578, abs=1e-5)
    assert sp.simplify(sp.limit(cs, phi, 0) - 2 * omega**2 * (2 * omega + 3) / ((1 + omega) ** 2 * (4 * omega + 1))) == 0
    # near the geometric point of contact sigma0/(2 sigma12) = omega/(1 + omega), not the midpoint:
    near = sp.limit(cs, phi, 0) - omega / (1 + omega)
    assert sp.simplify(near - omega * (omega - 1) / ((1 + omega) ** 2 * (4 * omega + 1))) == 0
    from granseg.dsmc.slab.enskog import contact0_consistent
    for ph, w in ((0.1, 2.0), (0.2, 2.0), (0.3, 3.0)):
        assert contact0_consistent(3, ph, w) == pytest.approx(float(cs.subs({phi: ph, omega: w})), abs=1e-12)


# --------------------------------------------------------------------------------------
# The package: granseg.coefficients(..., enskog=...), the emitted kernels, the CLI
# --------------------------------------------------------------------------------------


def _state(dim, Mv, w, ph, a, a0):
    """The state symbols' values at one point from the package chain (gamma, dgamma from
    the kernels), exact rationals of the floats so that the SymPy solve is exact."""
    c = granseg.coefficients(dim, Mv, w, ph, a, a0, order=1)
    mod = chain.kernels(dim)
    ch, dch, c0, dc0, dm = mod.closures(ph, w)
    vals = dict(zip(STATE, (Mv, w, ph, a, a0, c.gamma, c.dgamma_dphi, ch, dch, c0, dc0, dm)))
    return {k: sp.Rational(v) for k, v in vals.items()}


@pytest.mark.parametrize("dim, point", [(3, (8.0, 2.0, 0.2, 0.8, 0.8)), (3, (0.25, 3.0, 0.35, 0.6, 0.9)),
                                        (2, (2.0, 0.5, 0.3, 0.7, 0.7))])
@pytest.mark.parametrize("N", [1, 2, 3, 4])
def test_standard_kernels_are_the_derived_equation(dim, point, N):
    """enskog="standard" (emitted: the slot at X(1/2)) against an independent SymPy solve of
    the Galerkin problem whose D* source is built from the displaced contact value directly
    (contact_rule.coefficients_at, (K4)): D0*, D^T*, D* to 1e-11."""
    at = _state(dim, *point)
    ref = cr.coefficients_at(N, sp.Integer(dim), at)
    c = granseg.coefficients(dim, *point, order=N, enskog="standard")
    for k in ("D0_star", "DT_star", "D_star"):
        assert getattr(c, k) == pytest.approx(float(ref[k]), rel=1e-11, abs=1e-13)


@pytest.mark.parametrize("N", [1, 2, 4, 6])
def test_revised_is_the_default_bit_for_bit_and_only_D_changes(N):
    """enskog="revised" is today's route exactly (==, every field); the standard equation
    changes D* (and Lambda) only: D0*, D^T*, gamma are bit-identical (K3)."""
    pts = dict(d=3, M=np.geomspace(0.1, 50, 9), omega=np.linspace(0.5, 4, 9), phi=0.3, alpha=0.8)
    base, lam = granseg.coefficients_and_lambda(**pts, order=N)
    rev, lam_r = granseg.coefficients_and_lambda(**pts, order=N, enskog="revised")
    std, lam_s = granseg.coefficients_and_lambda(**pts, order=N, enskog="standard")
    assert base.as_dict() == rev.as_dict() and np.array_equal(lam, lam_r)
    assert base.enskog == "revised" and std.enskog == "standard"
    for k in ("gamma", "D0_star", "DT_star", "nu_D_star"):
        assert np.array_equal(getattr(std, k), getattr(base, k))
    off = np.abs(pts["omega"] - 1) > 0.1
    assert np.all(np.abs(std.D_star - base.D_star)[off] > 1e-6)


@pytest.mark.parametrize("dim", [3, 2])
def test_equal_sizes_same_numbers(dim):
    """omega = 1: the two equations give the same D*, Lambda (K7) to round-off, at every phi."""
    ph = np.linspace(0.0, 0.5, 11)
    a = granseg.coefficients_and_lambda(dim, 3.0, 1.0, ph, 0.7, gstar=-0.5, order=4)
    b = granseg.coefficients_and_lambda(dim, 3.0, 1.0, ph, 0.7, gstar=-0.5, order=4, enskog="standard")
    assert np.allclose(b[0].D_star, a[0].D_star, rtol=1e-13, atol=1e-15)
    assert np.allclose(b[1], a[1], rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize("dim", [3, 2])
def test_emitted_contact_kernels(dim):
    """transfer_standard = contact_transfer(c = 1/2); consistent_contact = the closed form (K8);
    X(c*) = the revised slot."""
    mod = chain.kernels(dim)
    cs = cr.consistent_contact_closed(dim)
    for ph, w in ((0.1, 2.0), (0.3, 3.0), (0.45, 0.6)):
        _, _, c0, dc0, dm = mod.closures(ph, w)
        assert mod.transfer_standard(ph, w, c0, dc0) == pytest.approx(mod.contact_transfer(ph, w, c0, dc0, 0.5), rel=1e-15)
        c_star = mod.consistent_contact(ph, w, c0, dc0, dm)
        assert c_star == pytest.approx(float(cs.subs({phi: ph, omega: w})), rel=1e-13)
        assert mod.contact_transfer(ph, w, c0, dc0, c_star) == pytest.approx(dm, rel=1e-13)


def test_kinetic_equation_names_agree():
    """The run-time names are the derivations' (the package may not import SymPy)."""
    assert parameters.KINETIC_EQUATIONS == cr.KINETIC_EQUATIONS
    for dim in parameters.DIMENSIONS:
        assert chain.kernels(dim).KINETIC_EQUATIONS == cr.KINETIC_EQUATIONS
    assert parameters.DEFAULT_ENSKOG == "revised"


@pytest.mark.parametrize("bad", ["midpoint", "Revised", None, 1])
def test_bad_enskog_names_the_parameter(bad):
    for call in (lambda: granseg.coefficients(3, 2.0, 2.0, 0.1, 0.8, enskog=bad),
                 lambda: granseg.thermal_diffusion_factor(3, 2.0, 2.0, 0.1, 0.8, enskog=bad),
                 lambda: granseg.phase_diagram(3, 0.1, 0.8, enskog=bad, grid=(5, 5))):
        with pytest.raises(ValueError, match=r"enskog = .*allowed: 'revised', 'standard'"):
            call()


def test_cli_enskog(capsys, tmp_path):
    """coeffs and phase take --enskog and say which equation; a bad name is one line, exit 2."""
    args = ["coeffs", "--M", "8", "--omega", "2", "--phi", "0.2", "--alpha", "0.8", "--gstar", "0"]
    assert cli_main(args + ["--json", "--enskog", "standard"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["enskog"] == "standard"
    ref = granseg.coefficients_and_lambda(3, 8.0, 2.0, 0.2, 0.8, enskog="standard")
    assert data["D_star"] == ref[0].D_star and data["Lambda"] == ref[1]
    assert cli_main(args) == 0
    assert "revised Enskog" in capsys.readouterr().out
    assert cli_main(args + ["--enskog", "mid"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "enskog" in err[0] and "Traceback" not in err[0]
    assert cli_main(["phase", "--phi", "0.3", "--alpha", "0.8", "--enskog", "standard", "--out", str(tmp_path)]) == 0
    assert "standard Enskog" in capsys.readouterr().out
    (csv,) = tmp_path.glob("phase_*_standard.csv")
    assert "# kinetic equation: standard Enskog" in csv.read_text()
