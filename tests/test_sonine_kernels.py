"""The generated Sonine-order kernels (orders 3 ... 6: emitted matrix elements, N x N solve in
the kernel) against 50-digit mpmath evaluation of the same derived expressions, at the
corners of the parameter box; the identities that hold at every order; orders 1, 2 unchanged.
"""
import itertools

import numpy as np
import pytest
import sympy as sp

import granseg
from derivations import higher_sonine as hs
from granseg import chain
from tests.reference import chapman_cowling as cc

D3 = sp.Integer(3)
HIGH = [n for n in chain.orders(3) if n > 2]
CORNERS = list(itertools.product((1e-3, 1e3), (0.2, 10.0), (0.0, 0.6), (0.05, 1.0)))


def _state(M, w, phi, a, order):
    """The kernel's own state (γ, ∂φγ, closures) at a point, in symbols.STATE order."""
    mod = chain.kernels(3)
    c = granseg.coefficients(d=3, M=M, omega=w, phi=phi, alpha=a, order=order)
    chi, dchi, chi0, dchi0, dmu0 = mod.closures(phi, w)
    return (M, w, phi, a, a, c.gamma, c.dgamma_dphi, chi, dchi, chi0, dchi0, dmu0)


def _worst(order, points):
    mod = chain.kernels(3)
    kernel = getattr(mod, f"transport_sonine{order}")
    worst = (0.0, None)
    for p in points:
        s = _state(*p, order)
        got = kernel(*s)
        ref = hs.evaluate_mp(order, D3, s)
        for name, x in zip(("D0_star", "DT_star", "D_star"), got):
            assert np.isfinite(x), (name, p)
            err = float(abs(x - ref[name]) / abs(ref[name]))
            worst = max(worst, (err, (name, p)))
    return worst


@pytest.mark.parametrize("order", [3, 6])
def test_kernel_equals_mpmath_at_the_corners(order):
    """M ∈ {1e-3, 1e3}, ω ∈ {0.2, 10}, φ ∈ {0, 0.6}, α = α0 ∈ {0.05, 1}: relative error
    of every coefficient (D^T* included, however small) ≤ 1e-9, no NaN. (Measured: 6e-13 at
    N = 3, 7e-12 at N = 6, worst for D^T* of a light intruder.)"""
    err, where = _worst(order, CORNERS)
    assert err <= 1e-9, where


@pytest.mark.slow
@pytest.mark.parametrize("order", HIGH)
def test_kernel_equals_mpmath_everywhere(order):
    """Every emitted order, a finer grid of the box, including α0 ≠ α."""
    pts = list(itertools.product((1e-3, 0.3, 1.0, 30.0, 1e3), (0.2, 1.0, 3.0, 10.0), (0.0, 0.3, 0.6), (0.05, 0.5, 1.0)))
    err, where = _worst(order, pts)
    assert err <= 1e-9, where


@pytest.mark.parametrize("order", [1, 2] + HIGH)
@pytest.mark.parametrize("phi,alpha", [(0.0, 1.0), (0.0, 0.5), (0.3, 0.8), (0.5, 0.2)])
def test_mechanically_equivalent_kernels(order, phi, alpha):
    """M = ω = 1, α0 = α (a tagged gas particle): D^T* = 0 and D0* = -D* at every emitted
    order, to round-off (1e-13 of D0*)."""
    c = granseg.coefficients(d=3, M=1, omega=1, phi=phi, alpha=alpha, order=order)
    assert abs(c.DT_star) < 1e-13 * c.D0_star
    assert abs(c.D0_star + c.D_star) < 1e-13 * c.D0_star


def test_orders_converge_in_the_lorentz_limit():
    """M = 1e-9, elastic, dilute: D0*[N]/D0*[1] equals the classical Lorentz-gas Sonine
    sequence (tests/reference) to 1e-7, and rises monotonically towards 32/(9π)."""
    vals = [granseg.coefficients(d=3, M=1e-9, omega=2, phi=0, alpha=1, order=n).D0_star for n in chain.orders(3)]
    for n, v in zip(chain.orders(3), vals):
        assert abs(v / vals[0] / float(cc.lorentz_D0_ratio(n)) - 1) < 1e-7, n
    assert all(a < b for a, b in zip(vals, vals[1:])) and vals[-1] / vals[0] < 32 / (9 * np.pi)


def test_orders_1_2_unchanged_by_the_driver_split():
    """Orders 1, 2 are still the closed forms (n2), (n3), (5) and (a1)-(a12): equal to the
    order-N Galerkin solve of the derivation to 1e-13 at a generic dense point."""
    for order in (1, 2):
        s = _state(2.5, 1.6, 0.1, 0.8, order)
        got = getattr(chain.kernels(3), f"transport_sonine{order}")(*s)
        ref = hs.evaluate_mp(order, D3, s)
        for name, x in zip(("D0_star", "DT_star", "D_star"), got):
            assert abs(x - float(ref[name])) <= 1e-13 * abs(float(ref[name])), (order, name)


def _window_error(order, top):
    """Largest change of Lambda from ``order`` to ``top`` over the windows of fig2 (relative to
    max |Lambda| on each curve) and of fig3-fig6 (relative, where |Lambda| > 5 % of its max)."""
    import math

    T = granseg.thermal_diffusion_factor
    w = np.linspace(0.5, 5, 46)
    errs = []
    for a, a0 in ((0.7, 0.7), (0.5, 0.9)):
        ref = T(3, w**3, w, 0.0, a, a0, 0.0, top)
        errs.append(np.max(np.abs(T(3, w**3, w, 0.0, a, a0, 0.0, order) - ref)) / np.max(np.abs(ref)))
    W, Mg = np.meshgrid(np.linspace(0.5, 5, 24), np.geomspace(0.1, 100, 31))
    for phi, a, g in ((0.1, 0.8, 0.0), (0.5, 0.8, 0.0), (0.2, 0.9, -math.inf), (0.1, 0.5, 0.0), (0.1, 0.9, 0.0)):
        ref = T(3, Mg, W, phi, a, None, g, top)
        big = np.abs(ref) > 0.05 * np.max(np.abs(ref))
        errs.append(np.max(np.abs(T(3, Mg, W, phi, a, None, g, order) - ref)[big] / np.abs(ref)[big]))
    return max(errs)


def test_default_order_is_the_lowest_converged_to_one_percent():
    """The documented choice of granseg.parameters.DEFAULT_ORDER: within 1 % of the highest
    emitted order over the figure windows, and the order below it is not."""
    from granseg.parameters import DEFAULT_ORDER

    top = chain.orders(3)[-1]
    assert _window_error(DEFAULT_ORDER, top) < 0.01
    assert _window_error(DEFAULT_ORDER - 1, top) > 0.01
    assert granseg.coefficients(M=2, omega=1.5, phi=0.1, alpha=0.8).order == DEFAULT_ORDER


def test_fig3_boundary_settles_from_the_second_order_on():
    """Regression guard of the study's finding (docs/findings/F12.md): at phi = 0.1, alpha = 0.8,
    g* = 0, omega = 2 the first-order boundary M = 4.68 moves to 1.615 at N = 2, and every later
    order moves it by less than 0.5 %, by less each time from N = 3 on."""
    from granseg.figures.convergence import fig3_boundary

    b = [fig3_boundary(2.0, n) for n in chain.orders(3)]
    assert abs(b[0] - 4.68) < 0.01 and abs(b[1] - 1.615) < 0.001
    steps = np.abs(np.diff(b[1:]))
    assert np.all(steps / b[1] < 0.005) and steps[-1] < steps[0]
