"""docs/THEORY.md, check 3: the elastic limit of the second Sonine coefficients is classical.

At α = α0 = 1, d = 3 (so γ = 1, ∂φγ = 0, ζ* = 0) the paper's D0*[2], D^T*[2], D*[2]
((a1)-(a12), derived in derivations/second_sonine.py) must equal the classical second
Chapman–Cowling approximation for a binary mixture of rigid elastic spheres in the tracer
limit (the paper cites Mason 1954), with Enskog (revised Enskog) contact factors in the dense
gas.  The classical side is computed independently in tests/reference/chapman_cowling.py
(self-checked in tests/test_reference_chapman_cowling.py).

The granular side is evaluated from its SymPy expressions with the closures of
derivations.closures.HARD_SPHERES in 40-digit mpmath, so a disagreement above ~1e-25 is a
real difference of formulas, not rounding.  The tolerance is 1e-10 relative; D^T* is
measured relative to max(|D^T*|, 1e-8 D0*) so that its exact zero at M = ω = 1 is tested
at the absolute level 1e-18 D0*.
"""
from __future__ import annotations

import itertools

import mpmath as mp
import pytest
import sympy as sp

from derivations import closures
from derivations import symbols as S
from tests.reference import chapman_cowling as cc

MS = ("0.01", "0.05", "0.2", "0.5", "1", "2", "5", "20", "100")
OMEGAS = ("0.3", "0.7", "1", "2", "5")
PHIS = ("0", "0.1", "0.3")
NAMES = ("D0_star", "DT_star", "D_star")
RTOL = 1e-10

HS = closures.HARD_SPHERES
ARGS = (S.M, S.omega, S.phi, S.chi, S.dchi, S.chi0, S.dchi0, S.dmu0)
ELASTIC = {S.alpha: 1, S.alpha0: 1, S.gamma: 1, S.dgamma: 0}


_CLOSURES = [sp.lambdify((S.omega, S.phi), e, modules="mpmath")
             for e in (HS.chi, HS.dchi, HS.chi0, HS.dchi0, HS.dmu0)]


def _closure_values(M, w, phi):
    """Arguments ARGS at one point, closures (7.2)-(7.4) from derivations.closures."""
    return [M, w, phi] + [f(w, phi) for f in _CLOSURES]


def _lambdify(exprs: dict[str, sp.Expr]):
    out = {}
    for name, expr in exprs.items():
        e = expr.subs(ELASTIC)
        assert not e.has(sp.nan, sp.zoo), f"{name} is singular at alpha = alpha0 = 1"
        out[name] = sp.lambdify(ARGS, e, modules="mpmath")
    return out


@pytest.fixture(scope="module")
def points():
    return list(itertools.product(MS, OMEGAS, PHIS))


@pytest.fixture(scope="module")
def closure_table(points):
    with mp.workdps(cc.DPS):
        return {p: _closure_values(*map(mp.mpf, p)) for p in points}


def _compare(kernels, order, points, closure_table):
    """{(name, phi): [(err, M, omega, granular, classical), ...]}."""
    res = {}
    with mp.workdps(cc.DPS):
        for p in points:
            ref = cc.reduced_coefficients(*map(mp.mpf, p), order=order)
            args = closure_table[p]
            for name in NAMES:
                g = kernels[name](*args)
                r = ref[name]
                scale = max(abs(r), mp.mpf(10) ** -8 * abs(ref["D0_star"])) if name == "DT_star" else abs(r)
                res.setdefault((name, p[2]), []).append((float(abs(g - r) / scale), float(p[0]), float(p[1]), g, r))
    return res


def _report(rows):
    worst = sorted(rows, key=lambda t: -t[0])[:5]
    return "; ".join(f"M={M:g} omega={w:g}: granular {mp.nstr(g, 15)} vs classical {mp.nstr(r, 15)} (rel {e:.2e})"
                     for e, M, w, g, r in worst)


# --------------------------------------------------------------------------------------
# First Sonine: derivations.first_sonine at α = 1 vs the classical first approximation
# --------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def first_order_results(points, closure_table):
    from derivations import first_sonine

    return _compare(_lambdify(first_sonine.coefficients(3)), 1, points, closure_table)


@pytest.mark.parametrize("phi", PHIS)
@pytest.mark.parametrize("name", NAMES)
def test_first_sonine_elastic_limit(first_order_results, name, phi):
    rows = first_order_results[(name, phi)]
    assert max(r[0] for r in rows) < RTOL, _report(rows)


# --------------------------------------------------------------------------------------
# Second Sonine: derivations.second_sonine at α = 1 vs the classical second approximation
# --------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def second_order_results(points, closure_table):
    second_sonine = pytest.importorskip("derivations.second_sonine")
    return _compare(_lambdify(second_sonine.coefficients(3)), 2, points, closure_table)


@pytest.mark.parametrize("phi", PHIS)
@pytest.mark.parametrize("name", NAMES)
def test_second_sonine_elastic_limit(second_order_results, name, phi):
    """Dilute (φ = 0) and dense (φ = 0.1, 0.3), per coefficient, over M in [0.01, 100], ω in [0.3, 5]."""
    rows = second_order_results[(name, phi)]
    assert max(r[0] for r in rows) < RTOL, _report(rows)
