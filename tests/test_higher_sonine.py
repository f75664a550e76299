"""Sonine order N (derivations/higher_sonine.py): the derived gas distortion against the
printed (a8), (a9); orders 1, 2 against the closed forms; identities that must hold at every
order; the Lorentz limit against the exact classical Lorentz gas (tests/reference).

The generated kernels are checked at N up to 8 in tests/test_sonine_kernels.py.
"""
import json

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from derivations import closures, collision_integrals as ci, first_sonine, higher_sonine as hs, second_sonine as ss
from derivations.symbols import STATE, d
from tests.reference import chapman_cowling as cc

D3 = sp.Integer(3)
DIMS = [D3, sp.Integer(2), d]


@pytest.mark.parametrize("d_", DIMS, ids=str)
def test_gas_distortion_at_N2_is_a8_a9(d_):
    """The heated gas's own first-order distribution with one polynomial (S^1), solved from
    the engine (Lorentz + coupling + thermostat at gas values, kinetic + transfer sources):
    its ∇lnT coefficient is a* (a8) and its ∇ln n coefficient c* (a9), as printed (GM02)."""
    g = hs.gas_distortions(2, d_)
    assert sp.simplify(g["A"][0] / ss.a_star(d_) - 1) == 0
    assert sp.simplify(g["B"][0] / ss.c_star(d_) - 1) == 0


@pytest.mark.parametrize("d_", DIMS, ids=str)
def test_gas_solvability_row_vanishes(d_):
    """Row 0 of the gas's sources (kinetic + collisional transfer) is zero identically:
    momentum conservation, the condition that lets the gas distortion omit S^0."""
    s0 = hs.gas_sources(2, d_, rows=(0,))
    assert sp.simplify(s0["A"][0]) == 0 and sp.simplify(s0["B"][0]) == 0


def _random_state(rng):
    return (rng.uniform(0.05, 20), rng.uniform(0.3, 4), rng.uniform(0, 0.4), rng.uniform(0.2, 1),
            rng.uniform(0.2, 1), rng.uniform(0.1, 5), rng.uniform(-2, 2), rng.uniform(1, 4),
            rng.uniform(1, 9), rng.uniform(1, 4), rng.uniform(1, 9), rng.uniform(0, 3))


@pytest.mark.parametrize("N,module", [(1, first_sonine), (2, ss)], ids=["N1", "N2"])
def test_orders_1_2_are_the_paper_closed_forms(N, module):
    """The order-N Galerkin solve (gas distortion solved, not taken from (a8), (a9)) equals
    (n2), (n3) with E2, (5) at N = 1 and (a1)-(a12) with E6, E7 at N = 2: 1e-30 relative,
    40 seeded random states (independent numbers in every state slot), 50-digit mpmath."""
    closed = {k: sp.lambdify(STATE, v, "mpmath") for k, v in module.coefficients(D3).items()}
    rng = np.random.default_rng(7)
    with mp.workdps(50):
        for _ in range(40):
            s = _random_state(rng)
            got = hs.evaluate_mp(N, D3, s)
            for k, f in closed.items():
                ref = f(*map(mp.mpf, s))
                assert abs(got[k] - ref) <= mp.mpf(10) ** -30 * abs(ref), (k, s)


def _equivalent_state(phi, a):
    """M = ω = 1, α0 = α, γ = 1, ∂φγ = 0, hard-sphere closures: a tagged gas particle."""
    cl = closures.HARD_SPHERES
    w = sp.Integer(1)
    vals = [cl.chi, cl.dchi, cl.chi0.subs(hs.omega, w), cl.dchi0.subs(hs.omega, w), cl.dmu0.subs(hs.omega, w)]
    c, dc, c0, dc0, dm = (sp.lambdify(hs.phi, v, "mpmath")(mp.mpf(phi)) for v in vals)
    return (1, 1, phi, a, a, 1, 0, c, dc, c0, dc0, dm)


@pytest.mark.parametrize("N", [1, 2, 3, 4, 5])
def test_mechanically_equivalent_every_order(N):
    """D^T*[N] = 0 and D0*[N] = -D*[N] for a tagged gas particle, at every order (exactly, so
    at the 50-digit level), dilute and dense, elastic and inelastic. They hold only because
    the gas distortion is solved at the same order with the same engine and the same
    transfer and μ0 prescriptions: with the N = 2 gas (a8), (a9) inside N = 3 they fail."""
    with mp.workdps(50):
        for phi in ("0", "0.3"):
            for a in ("1", "0.6"):
                c = hs.evaluate_mp(N, D3, _equivalent_state(mp.mpf(phi), mp.mpf(a)))
                assert c["D0_star"] > 0.1
                assert abs(c["DT_star"]) < mp.mpf(10) ** -40 * c["D0_star"], (phi, a)
                assert abs(c["D0_star"] + c["D_star"]) < mp.mpf(10) ** -40 * c["D0_star"], (phi, a)


def test_mechanical_equivalence_needs_the_gas_at_the_same_order():
    """Shows the identity test can fail: N = 3 intruder with the gas truncated at one
    polynomial (its N = 2 distortion padded with zero) leaves D^T* ≠ 0 at α < 1, φ > 0."""
    N = 3
    names, f = hs._lambdified(N, D3, "mpmath")
    s = _equivalent_state(mp.mpf("0.3"), mp.mpf("0.6"))
    with mp.workdps(50):
        vals = [mp.mpf(v) for v in s]
        p = {k: mp.matrix(v) for k, v in zip(names, f(*vals, vals[0] / vals[5], (1 + vals[4]) / (1 + vals[0])))}
        g_short = mp.matrix([[p["gA"][0] / p["G"][0, 0]], [0]])
        b = mp.lu_solve(p["A"], p["sA"] - p["K"] * g_short)
        assert abs(b[0]) > mp.mpf(10) ** -6


def test_lorentz_limit_is_the_classical_lorentz_gas():
    """M -> 0 (here 1e-12), elastic, dilute: the intruder meets infinitely heavy scatterers.
    D0*[N]/D0*[1] must equal the N-th Sonine approximation of the exact rigid-sphere Lorentz
    operator (tests/reference: multiplication by n π σ12² v, C&C ch. 10) and D^T*[N]/D0*[N]
    its thermal-diffusion ratio (source C0² - 3/2; exact value 1/2), for N = 1 ... 5, to O(M)."""
    s = (mp.mpf("1e-12"), 2, 0, 1, 1, 1, 0, 1, 0, 1, 0, 0)
    first = hs.evaluate_mp(1, D3, s)["D0_star"]
    src = (-mp.mpf(3) / 2, 1)
    for N in range(1, 6):
        c = hs.evaluate_mp(N, D3, s)
        ratio, classical = c["D0_star"] / first, cc.lorentz_D0_ratio(N)
        assert abs(ratio / classical - 1) < 1e-9, N
        td = c["DT_star"] / c["D0_star"]
        assert abs(td / (cc.lorentz_beta0(N, src) / cc.lorentz_beta0(N)) - 1) < 1e-9, N


def test_moment_table_is_the_engine():
    """derivations/tables/moments_d*.json (what makes N = 8 fast) holds the engine's moments:
    the stored digest is the engine's, and a sample of entries recomputed from scratch
    (every kind, p, q <= 3) is identical. tests marked slow recompute all of them."""
    for d_ in (2, 3):
        data = json.loads(ci.table_path(d_).read_text())
        assert data["engine_sha256"] == ci.engine_digest()
        assert data["max_index"] >= 5  # the kernels emit N <= 6
        for kind, raw in ci._RAW.items():
            for p in range(4):
                for q in range(2 if kind == "transfer" else 4):
                    fresh = ci._serialise(getattr(ci, raw)(p, q, sp.Integer(d_)))
                    assert data["moments"][f"{kind}/{p}/{q}"] == fresh, (d_, kind, p, q)


@pytest.mark.slow
@pytest.mark.parametrize("d_", [2, 3])
def test_moment_table_recomputed(d_):
    """The whole stored table, recomputed from scratch (~20 min per dimension)."""
    data = json.loads(ci.table_path(d_).read_text())
    for key, entry in data["moments"].items():
        kind, p, q = key.split("/")
        assert ci._serialise(getattr(ci, ci._RAW[kind])(int(p), int(q), sp.Integer(d_))) == entry, key


def test_gas_conductivity_sequence_is_the_classical_rigid_sphere_one():
    """Elastic dilute gas: its own ∇T distortion (the thermal conductivity λ ∝ g_1) with
    N - 1 Sonine polynomials. Classical rigid spheres (Chapman & Cowling, 3rd ed., ch. 9-10):
    [λ]_2/[λ]_1 = 1 + a12²/(a11 a22 - a12²) with a11 = 4Ω22, a12 = 7Ω22 - 2Ω23,
    a22 = (77/4)Ω22 - 7Ω23 + Ω24 and Ω22 : Ω23 : Ω24 = 1 : 4 : 20, i.e. 45/44 exactly; the
    sequence rises to C&C's f_λ = 1.025 for rigid spheres (Pekeris & Alterman 1957: 1.02522)."""
    at = {hs.alpha: 1, hs.chi: 1, hs.phi: 0, hs.dchi: 0}
    g = [sp.nsimplify(hs.gas_distortions(N, D3, at)["A"][0]) for N in range(2, 7)]
    f = [x / g[0] for x in g]
    assert f[1] == sp.Rational(45, 44)
    assert all(a < b for a, b in zip(f, f[1:]))
    assert abs(float(f[-1]) - 1.025) < 5e-4 and abs(float(f[-1]) - 1.02522) < 5e-5


def test_self_diffusion_sequence_is_the_classical_rigid_sphere_one():
    """Tagged gas particle (M = ω = 1), elastic, dilute: D[N]/D[1] is the rigid-sphere
    self-diffusion sequence, 59/58 at N = 2 (C&C ch. 9-10, tests/reference) rising to C&C's
    'about 1.019' (measured here: 1.018950 at N = 6, 1.018953 at N = 7)."""
    s = (1, 1, 0, 1, 1, 1, 0, 1, 0, 1, 0, 0)
    with mp.workdps(40):
        d = [hs.evaluate_mp(N, D3, s, dps=40)["D0_star"] for N in range(1, 7)]
        r = [x / d[0] for x in d]
        assert abs(r[1] - mp.mpf(59) / 58) < mp.mpf(10) ** -30
        assert all(a < b for a, b in zip(r, r[1:]))
        assert abs(r[-1] - mp.mpf("1.019")) < 1e-3
