"""Dense elastic limit beyond N = 2: the structure of classical Enskog theory for mixtures.

In the elastic Enskog (revised Enskog) theory of a binary rigid-sphere mixture the
first-order inhomogeneous terms keep the polynomial form of the dilute (Boltzmann) theory,
only with density-dependent scalar factors: for each species a multiple of C_i (the
diffusion forces) plus a multiple of (C_i² - (d+2)/2) C_i (∇ln T), nothing else. The
collisional transfer of f^(0) (the partner's distribution at contact, expanded to first
order in the gradients) only rescales these two terms. Sources: López de Haro, Cohen &
Kincaid, J. Chem. Phys. 78, 2746 (1983), eqs. for the first-order Enskog equation of a
multicomponent mixture; Kincaid, Cohen & López de Haro, J. Chem. Phys. 86, 963 (1987)
(KCM87), thermal diffusion in the same theory; for one component, Chapman & Cowling,
"The Mathematical Theory of Non-Uniform Gases", 3rd ed. (1970), ch. 16, where the factor of
the heat-conduction source is 1 + (3/5) b n χ.

So at α = α0 = 1 (and then γ = 1, θ = M) the collisional-transfer projections of every
source onto the Sonine rows p ≥ 2 must vanish, for the intruder and for the gas's own
distortion, at every order; the engine computes them from the inelastic collision rule with
no such assumption, so this is a check that can fail (and does not hold at α0 < 1).
"""
import pytest
import sympy as sp

from derivations import collision_integrals as ci, higher_sonine as hs
from derivations.symbols import M, alpha, alpha0, chi, chi0, dchi, dgamma, dmu0, gamma, omega, phi
from tests.reference import chapman_cowling as cc

#: Highest row with stored moments (derivations/tables): index 7 for d = 3, 5 for d = 2.
TOP = {3: 8, 2: 6}
#: Generic exact values of the parameters the rows depend on.
POINT = {M: sp.Rational(7, 3), omega: sp.Rational(5, 4), phi: sp.Rational(1, 5), chi: sp.Rational(13, 7),
         chi0: sp.Rational(11, 5), dchi: sp.Rational(17, 3), dmu0: sp.Rational(9, 4), dgamma: 0}


def _intruder_rows(N, d_, a0, g):
    at = {**POINT, alpha0: a0, gamma: g, ci.theta: POINT[M] / g, ci.mu: 1 / (1 + POINT[M])}
    src = hs.intruder_sources(N, sp.Integer(d_))
    return {k: [sp.nsimplify(sp.simplify(v.subs(at))) for v in src[k]] for k in ("A0", "C0")}


@pytest.mark.parametrize("d_", [3, 2])
def test_elastic_transfer_rows_above_one_vanish_for_the_intruder(d_):
    """α0 = 1, γ = 1: rows p = 2 ... N-1 of the ∇T and ∇n sources (kinetic + collisional
    transfer, incl. the μ0 factor) are exactly 0, at N = 8 (d = 3) and 6 (d = 2); rows 0, 1 are
    not. With α0 = 1/2 (and its own γ ≠ 1) row 2 of the ∇T source is not 0."""
    N = TOP[d_]
    rows = _intruder_rows(N, d_, 1, 1)
    for k, r in rows.items():
        assert all(v == 0 for v in r[2:]), (k, r[2:])
        assert r[0] != 0, k
    assert rows["A0"][1] != 0
    inelastic = _intruder_rows(3, d_, sp.Rational(1, 2), sp.Rational(3, 2))
    assert inelastic["A0"][2] != 0


@pytest.mark.parametrize("d_", [3, 2])
def test_elastic_transfer_rows_above_one_vanish_for_the_gas(d_):
    """α = 1: the gas's own ∇T and ∇n sources on rows p = 2 ... N-1 are exactly 0 (its
    distortion is then driven through S^(1) only, as in C&C ch. 16), and its ∇n source
    vanishes on every row (an elastic one-component gas has no first-order response to ∇n);
    at α = 1/2 neither holds."""
    N = TOP[d_]
    src = hs.gas_sources(N, sp.Integer(d_))
    for a, vanish in ((1, True), (sp.Rational(1, 2), False)):
        at = {**POINT, alpha: a}
        for k in ("A", "B"):
            vals = [sp.nsimplify(sp.simplify(v.subs(at))) for v in src[k]]  # rows 1 ... N-1
            if k == "B" and vanish:
                assert vals[0] == 0
            else:
                assert vals[0] != 0, (k, a)
            if vanish:
                assert all(v == 0 for v in vals[1:]), (k, vals[1:])
            else:
                assert any(v != 0 for v in vals[1:]), k


# --------------------------------------------------------------------------------------
# The elastic dense coefficients at N = 3 ... 6, computed independently
# --------------------------------------------------------------------------------------
POINTS = [(M_, w_, f_) for (M_, w_) in ((2.5, 1.6), (0.2, 0.7), (8.0, 2.0)) for f_ in (0.1, 0.25, 0.4)]


@pytest.mark.parametrize("N", [3, 4, 5, 6])
@pytest.mark.parametrize("M_,w_,phi_", POINTS)
def test_dense_elastic_sonine_approximations_are_the_classical_ones(M_, w_, phi_, N):
    """α = α0 = 1, φ = 0.1-0.4, N = 3 ... 6: D0*, D*, D^T* and Λ of granseg's order-N kernel
    against an independent N-th Sonine approximation (tests/reference/chapman_cowling.py::
    reduced_coefficients_order): rigid-sphere brackets [S^p C0, S^q C0]', [S^p C, S^q C0]''
    and the gas's own brackets by direct quadrature of their definitions (Chapman & Cowling
    ch. 4) with a product rule that is exact for them (bracket_rule_sizes), Enskog's chi0,
    chi factors, the classical dense sources (rows 0, 1 only: López de Haro, Cohen & Kincaid
    1983; Kincaid, Cohen & López de Haro 1987; C&C ch. 16), no engine code. Relative
    agreement ≤ 1e-8 (measured ≤ 2e-13); Λ = (β D^T* - p*(D0* + D*))/(β D0*) at g* = 0,
    (4), with the reference's own Carnahan–Starling p*, β."""
    import granseg

    ref = cc.reduced_coefficients_order(M_, w_, phi_, N)
    c = granseg.coefficients(d=3, M=M_, omega=w_, phi=phi_, alpha=1.0, order=N)
    for name in ("D0_star", "D_star", "DT_star"):
        assert abs(getattr(c, name) / ref[name] - 1) < 1e-8, name
    p, b = float(cc.pressure_cs(phi_)), float(cc.beta_cs(phi_))
    lam = (b * ref["DT_star"] - p * (ref["D0_star"] + ref["D_star"])) / (b * ref["D0_star"])
    got = granseg.thermal_diffusion_factor(d=3, M=M_, omega=w_, phi=phi_, alpha=1.0, order=N)
    assert abs(got / lam - 1) < 1e-8


def test_quadrature_brackets_reproduce_the_second_approximation():
    """The same quadrature route at N = 2 equals the reference's closed-form Omega-integral
    second approximation (C&C ch. 9) to 1e-12: the order-N continuation adds nothing at N = 2."""
    for M_, w_, phi_ in POINTS[::4]:
        a, b = cc.reduced_coefficients_order(M_, w_, phi_, 2), cc.reduced_coefficients(M_, w_, phi_, 2)
        for name in a:
            assert abs(a[name] / float(b[name]) - 1) < 1e-12, name


def _flat(M1, N, sizes=None):
    import numpy as np

    a, h = cc.numerical_bracket_matrices(M1, N, sizes)
    return np.concatenate([a.ravel(), h.ravel()])


@pytest.mark.parametrize("M1,N", [(0.5, 4), (0.95, 4), (0.3, 6)])
def test_bracket_rule_is_exact(M1, N):
    """The degree argument of bracket_rule_sizes, checked: one node more on every axis (and
    3 azimuths instead of 1) changes no bracket beyond round-off (1e-13 of the largest),
    while one node fewer in G or in |g| changes them by more than 1e-6 (the rule is not
    oversized there, and the check above could fail)."""
    import numpy as np

    sz = cc.bracket_rule_sizes(N)
    ref = _flat(M1, N)
    scale = np.abs(ref).max()
    more = _flat(M1, N, (sz[0] + 1, sz[1] + 1, sz[2] + 1, 3))
    assert np.abs(more - ref).max() < 1e-13 * scale
    for axis in (0, 1):
        fewer = list(sz)
        fewer[axis] -= 1
        assert np.abs(_flat(M1, N, tuple(fewer)) - ref).max() > 1e-6 * scale, axis


def test_brackets_at_high_index_tend_to_the_lorentz_gas():
    """M1 -> 0 (heavy scatterers): [S^p C0, S^q C0]' -> 8 ∫ x^5 S_p S_q e^{-x^2} dx (the
    rigid-sphere Lorentz operator, chapman_cowling._lorentz_beta0's matrix, computed from
    Gamma functions, not by quadrature) for every p, q < 6, with an O(M1) difference."""
    import numpy as np

    N = 6
    C = np.zeros((N, N))
    for p in range(N):
        for i, cp in enumerate(cc._sonine_coeffs(p)):
            C[p, i] = float(cp)
    H = np.array([[8 * float(cc._gauss_moment(5 + 2 * i + 2 * j)) for j in range(N)] for i in range(N)])
    lorentz = C @ H @ C.T
    for M1 in (1e-4, 1e-5):
        a, _ = cc.numerical_bracket_matrices(M1, N)
        err = np.abs(a - lorentz).max() / np.abs(lorentz).max()
        assert err < 50 * M1, (M1, err)
    assert np.abs(cc.numerical_bracket_matrices(0.1, N)[0] - lorentz).max() > 1e-3 * np.abs(lorentz).max()


@pytest.mark.parametrize("phi_", [0.1, 0.4])
def test_independent_route_mechanically_equivalent_at_high_order(phi_):
    """M = ω = 1 in the independent route up to N = 6: D^T* = 0 (the intruder's ∇T source
    is exactly cancelled by its coupling to the gas's own heat-conduction function, i.e.
    the tracer-gas, gas-gas brackets and the transfer factors all fit) and D0* = -D*."""
    for N in (3, 6):
        r = cc.reduced_coefficients_order(1.0, 1.0, phi_, N)
        assert abs(r["DT_star"]) < 1e-12 * abs(r["D0_star"]), N
        assert abs(r["D0_star"] + r["D_star"]) < 1e-12 * abs(r["D0_star"]), N


@pytest.mark.slow
@pytest.mark.parametrize("N", [7, 8])
def test_derived_orders_seven_and_eight_are_the_classical_ones(N):
    """Orders 7, 8 exist in the derivation (derivations/higher_sonine.py, 30-digit mpmath)
    but not as kernels: at α = α0 = 1 (γ = 1, ∂φγ = 0) they equal the independent route
    too, at one point per (M, ω) of POINTS, relative ≤ 1e-8 (measured ≤ 4e-14). ~40 s per
    order, most of it the derivation's first lambdification."""
    from granseg import chain

    mod = chain.kernels(3)
    for M_, w_, phi_ in POINTS[::4]:
        s = (M_, w_, phi_, 1.0, 1.0, 1.0, 0.0, *mod.closures(phi_, w_))
        got = hs.evaluate_mp(N, sp.Integer(3), s, dps=30)
        ref = cc.reduced_coefficients_order(M_, w_, phi_, N)
        for name in ref:
            assert abs(float(got[name]) / ref[name] - 1) < 1e-8, (name, M_)
