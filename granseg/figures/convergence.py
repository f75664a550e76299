"""Figure ``convergence`` (beyond the paper): D0*, D*, D^T*, Lambda against the Sonine order N.

The paper's two orders give very different BNE/RBNE diagrams at g* = 0 (its closing
question). This figure follows every coefficient and Lambda through N = 1 ... N_max at
    fig2 peak:  phi = 0, g* = 0, alpha = alpha0 = 0.7, sigma0/sigma = 1.6, M = omega^3;
    fig3:       phi = 0.1, alpha = 0.8, g* = 0, sigma0/sigma in {2, 3}, M on the first-order
                boundary, on the N_max boundary and half-way between (geometric mean),
overlays the fig3 boundary M(omega) of every order, and reports the cost (time per
evaluation of the whole chain, gamma solve included) against N.
"""
from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

from .. import chain, coefficients_and_lambda
from ..parameters import DEFAULT_ORDER
from ._common import FigureResult, Series, agg_figure, draw, finish

FIG2_PEAK = dict(phi=0.0, alpha=0.7, alpha0=0.7, omega=1.6)
FIG3 = dict(phi=0.1, alpha=0.8)
FIG3_OMEGAS = (2.0, 3.0)
OMEGA = (0.5, 5.0)
M_RANGE = (0.1, 100.0)
NAMES = ("D0_star", "D_star", "DT_star", "Lambda")


def _lam(M, omega, N, phi=FIG3["phi"], alpha=FIG3["alpha"]):
    return coefficients_and_lambda(3, M, omega, phi, alpha, None, 0.0, N)[1]


def fig3_boundary(omega: float, N: int) -> float:
    """M on the fig3 boundary Lambda = 0 at fixed omega (the lowest sign change in M_RANGE)."""
    Ms = np.geomspace(*M_RANGE, 200)
    L = np.asarray(_lam(Ms, omega, N))
    idx = np.flatnonzero(np.sign(L[:-1]) != np.sign(L[1:]))
    if idx.size == 0:
        return math.nan
    i = int(idx[0])
    return float(brentq(lambda m: float(_lam(m, omega, N)), Ms[i], Ms[i + 1], xtol=1e-10))


def points(orders) -> dict[str, dict]:
    """{label: parameters} of the study points (the fig3 ones depend on the boundaries)."""
    pts = {"fig2 peak": dict(FIG2_PEAK, M=FIG2_PEAK["omega"] ** 3)}
    for w in FIG3_OMEGAS:
        lo, hi = fig3_boundary(w, orders[0]), fig3_boundary(w, orders[-1])
        for tag, M in ((f"N={orders[0]} boundary", lo), ("between", math.sqrt(lo * hi)),
                       (f"N={orders[-1]} boundary", hi)):
            pts[f"fig3 omega={w:g}, {tag}"] = dict(FIG3, alpha0=FIG3["alpha"], omega=w, M=M)
    return pts


def table(orders=None) -> tuple[dict, dict]:
    """({point: {name: [value per order]}}, parameters per point)."""
    orders = tuple(chain.orders(3) if orders is None else orders)
    pts = points(orders)
    out = {}
    for label, p in pts.items():
        rows = {k: [] for k in NAMES}
        for N in orders:
            c, lam = coefficients_and_lambda(3, p["M"], p["omega"], p["phi"], p["alpha"], p["alpha0"], 0.0, N)
            for k in NAMES[:3]:
                rows[k].append(getattr(c, k))
            rows["Lambda"].append(float(lam))
        out[label] = rows
    return out, pts


def cost(orders, n: int = 20_000, seed: int = 0) -> list[float]:
    """Seconds per evaluation of the whole chain (gamma solve included) for each order,
    measured in one run on the same random points (compile time excluded)."""
    rng = np.random.default_rng(seed)
    M, w = 10 ** rng.uniform(-1, 1.5, n), 10 ** rng.uniform(-0.5, 0.7, n)
    phi, a = rng.uniform(0, 0.5, n), rng.uniform(0.3, 1.0, n)
    out = []
    for N in orders:
        coefficients_and_lambda(3, M[:10], w[:10], phi[:10], a[:10], None, 0.0, N)
        best = math.inf
        for _ in range(3):
            t = time.perf_counter()
            coefficients_and_lambda(3, M, w, phi, a, None, 0.0, N)
            best = min(best, time.perf_counter() - t)
        out.append(best / n)
    return out


def build_convergence(out: Path, budget: str = "fast", progress=None) -> FigureResult:
    res = FigureResult("convergence")
    orders = tuple(chain.orders(3))
    tab, pts = table(orders)
    fig, (ax_l, ax_c, ax_b, ax_t) = agg_figure(4, width=4.2)
    series = []
    N = np.array(orders, dtype=float)
    for i, (label, rows) in enumerate(tab.items()):
        series.append(Series(f"Lambda, {label}", N, np.array(rows["Lambda"]), panel=0,
                             style=dict(marker="o", color=f"C{i}")))
        for k, ls in zip(NAMES[:3], ("-", "--", ":")):
            v = np.array(rows[k])
            series.append(Series(f"{k}/{k}[N_max], {label}", N, v / v[-1], panel=1,
                                 style=dict(marker=".", ls=ls, color=f"C{i}")))
    w = np.linspace(*OMEGA, 31)
    bounds = {}
    for j, n in enumerate(orders):
        b = np.array([fig3_boundary(x, n) for x in w])
        bounds[n] = {x: fig3_boundary(x, n) for x in FIG3_OMEGAS}
        series.append(Series(f"fig3 boundary, N={n}", w, b, panel=2,
                             style=dict(color=f"C{j}", lw=1.0 if n > 1 else 2.0)))
    t = np.array(cost(orders)) * 1e6
    series.append(Series("time per evaluation [us]", N, t, panel=3, style=dict(marker="s", color="k")))
    for s in series:
        draw((ax_l, ax_c, ax_b, ax_t)[s.panel], s)
    ax_l.set(xlabel="Sonine order N", ylabel=r"$\Lambda$", title=r"$\Lambda[N]$, $g^*=0$")
    ax_c.set(xlabel="Sonine order N", ylabel=r"$X[N]/X[N_{max}]$", title=r"$D_0^*$ (-), $D^*$ (--), $D^{T*}$ (:)")
    ax_b.set(xlabel=r"$\sigma_0/\sigma$", ylabel=r"$m_0/m$", yscale="log",
             title=r"fig3 boundary: $\phi=0.1$, $\alpha=0.8$, $g^*=0$")
    ax_t.set(xlabel="Sonine order N", ylabel=r"$\mu$s per evaluation (whole chain)", title="cost")
    ax_l.legend(fontsize=5)
    ax_b.legend(fontsize=6)
    for n in orders:
        res.numbers[f"fig3 boundary N={n}"] = {f"omega={x:g}": bounds[n][x] for x in FIG3_OMEGAS}
    res.numbers["table"] = tab
    res.numbers["seconds_per_evaluation"] = dict(zip(orders, t * 1e-6))
    peak = tab["fig2 peak"]["Lambda"]
    res.key = (f"fig2 peak Lambda: N=1 {peak[0]:.4f}, N=2 {peak[1]:.4f}, N={orders[-1]} {peak[-1]:.4f}; "
               f"fig3 boundary at omega=2: " + ", ".join(f"{bounds[n][2.0]:.3f}" for n in orders))
    rows = []
    for label, tr in tab.items():
        p = pts[label]
        for i, n in enumerate(orders):
            rows.append(("table", label, p["M"], p["omega"], p["phi"], p["alpha"], n,
                         *(tr[k][i] for k in NAMES)))
    for n in orders:
        for x in FIG3_OMEGAS:
            rows.append(("fig3 boundary", f"omega={x:g}", bounds[n][x], x, FIG3["phi"], FIG3["alpha"], n,
                         *([math.nan] * 4)))
    for n, s in zip(orders, t * 1e-6):
        rows.append(("cost", "seconds per evaluation", math.nan, math.nan, math.nan, math.nan, n,
                     *([math.nan] * 3), s))
    header = ["convergence: D0*, D*, D^T*, Lambda vs Sonine order N (d = 3, g* = 0, alpha0 = alpha)",
              f"orders {orders[0]}..{orders[-1]}; package default order {DEFAULT_ORDER} "
              "(converged to 1 % in Lambda over the windows of fig2-fig6, see README)",
              "cost rows: seconds per evaluation of the whole chain (gamma solve included), last column"]
    return finish(res, Path(out), fig, series,
                  ("block", "point", "M", "omega", "phi", "alpha", "order", *NAMES), header, rows)
