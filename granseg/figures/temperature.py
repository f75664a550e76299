"""The temperature ratio gamma = T0/T: figures ``fign1`` (Delta = -phi d gamma/d phi) and ``fign2``.

gamma solves gamma zeta0* = M zeta* (n4.1) and d gamma/d phi comes from (n7); neither
depends on the Sonine order, so these figures have one theory line per case.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import coefficients
from . import dsmc_points
from ._common import FigureResult, Series, agg_figure, draw, finish, note_missing

FIGN1 = dict(M=8.0, omega=2.0, alphas=(0.9, 0.8, 0.5), phi=(0.0, 0.5))
FIGN2 = dict(omega=2.0, phi=0.2, Ms=(2.0, 0.125), alpha=(0.5, 1.0))


def delta_curves(phi: np.ndarray | None = None) -> dict[float, tuple[np.ndarray, np.ndarray]]:
    """{alpha: (phi, Delta)} with Delta = -phi d gamma/d phi, M = 8, omega = 2 (fig. fign1)."""
    if phi is None:
        phi = np.linspace(*FIGN1["phi"], 101)
    out = {}
    for a in FIGN1["alphas"]:
        c = coefficients(3, FIGN1["M"], FIGN1["omega"], phi, a)
        out[a] = (phi, -phi * np.asarray(c.dgamma_dphi))
    return out


def gamma_curves(alpha: np.ndarray | None = None) -> dict[float, tuple[np.ndarray, np.ndarray]]:
    """{M: (alpha, gamma)} at omega = 2, phi = 0.2, alpha0 = alpha (fig. fign2)."""
    if alpha is None:
        alpha = np.linspace(*FIGN2["alpha"], 101)
    return {M: (alpha, np.asarray(coefficients(3, M, FIGN2["omega"], FIGN2["phi"], alpha).gamma))
            for M in FIGN2["Ms"]}


def build_fign1(out: Path, budget: str = "fast", progress=None) -> FigureResult:
    """fign1: Delta = -phi d gamma/d phi vs phi (the caption's -phi d_gamma phi is erratum E3)."""
    res = FigureResult("fign1")
    curves = delta_curves()
    styles = {0.9: "-", 0.8: "--", 0.5: "-."}
    series = [Series(f"alpha = alpha0 = {a:g}", phi, delta, style=dict(color="k", ls=styles[a]))
              for a, (phi, delta) in curves.items()]
    fig, (ax,) = agg_figure()
    for s in series:
        draw(ax, s)
    ax.set(xlabel=r"$\phi$", ylabel=r"$\Delta = -\phi\,\partial_\phi\gamma$",
           title=r"fign1: $m_0/m = 8$, $\sigma_0/\sigma = 2$, $d = 3$")
    ax.legend(frameon=False)
    for phi_k in (0.1, 0.3, 0.5):
        i = int(np.argmin(np.abs(curves[0.5][0] - phi_k)))
        res.numbers[f"Delta(phi={phi_k:g})"] = {a: float(c[1][i]) for a, c in curves.items()}
    d5 = res.numbers["Delta(phi=0.5)"]
    res.key = "Delta(phi=0.5): " + ", ".join(f"a={a:g}: {v:.4f}" for a, v in d5.items())
    header = ["figure fign1: Delta = -phi dgamma/dphi vs phi; d=3, M=8, omega=2, alpha0=alpha",
              "columns: panel, series, x = phi, y = Delta, yerr (empty)"]
    return finish(res, out, fig, series, ("panel", "series", "phi", "Delta", "yerr"), header)


def _dsmc_series(rows, field: str, Ms, styles) -> list[Series]:
    out = []
    for M in Ms:
        sel = sorted((r for r in rows if np.isclose(r["M"], M)), key=lambda r: r["alpha"])
        if sel:
            out.append(Series(f"DSMC, M = {M:g}", np.array([r["alpha"] for r in sel]),
                              np.array([r[field] for r in sel]),
                              yerr=np.array([r[field + "_err"] for r in sel]), style=styles[M]))
    return out


def build_fign2(out: Path, budget: str = "fast", progress=None) -> FigureResult:
    """fign2: gamma vs alpha = alpha0 at omega = 2, phi = 0.2, M = 2 and 1/8; DSMC symbols."""
    res = FigureResult("fign2")
    rows, why = dsmc_points.points("fign2", budget, progress)
    if why:
        res.missing.append(why)
    lo = min([FIGN2["alpha"][0]] + [r["alpha"] for r in rows])
    curves = gamma_curves(np.linspace(lo, 1.0, 101))
    line = {2.0: dict(color="k", ls="-"), 0.125: dict(color="k", ls="--")}
    sym = {2.0: dict(marker="o", color="C0", mfc="none"), 0.125: dict(marker="s", color="C3", mfc="none")}
    series = [Series(f"theory (n4.1), M = {M:g}", a, g, style=line[M]) for M, (a, g) in curves.items()]
    series += _dsmc_series(rows, "gamma", FIGN2["Ms"], sym)
    stored, source = dsmc_points.stored_points(FIGN2["omega"], FIGN2["phi"])
    for s in _dsmc_series(stored, "gamma", FIGN2["Ms"], {M: dict(st, mfc=st["color"], ms=4)
                                                         for M, st in sym.items()}):
        s.name = s.name.replace("DSMC", "DSMC, stored long run")
        series.append(s)
    fig, (ax,) = agg_figure()
    for s in series:
        draw(ax, s)
    ax.axhline(1.0, color="0.8", lw=0.8, zorder=0)
    ax.set(xlabel=r"$\alpha = \alpha_0$", ylabel=r"$\gamma = T_0/T$",
           title=r"fign2: $\sigma_0/\sigma = 2$, $\phi = 0.2$, $d = 3$")
    ax.legend(frameon=False, fontsize=8)
    note_missing(fig, res.missing)
    g_lo = {M: float(g[0]) for M, (a, g) in curves.items()}
    res.numbers["gamma(alpha_min)"] = g_lo
    res.numbers["alpha_min"] = float(lo)
    res.key = f"gamma(alpha={lo:g}): " + ", ".join(f"M={M:g}: {v:.4f}" for M, v in g_lo.items())
    if rows:
        dev = [abs(r["gamma"] / float(coefficients(3, r["M"], r["omega"], r["phi"], r["alpha"],
                                                   r["alpha0"]).gamma) - 1) for r in rows]
        res.numbers["dsmc_max_rel_dev"] = float(np.nanmax(dev))
        res.key += f"; DSMC max |dev| {100 * np.nanmax(dev):.2f}%"
    header = ["figure fign2: gamma = T0/T vs alpha = alpha0; d=3, omega=2, phi=0.2, M in {2, 1/8}",
              f"DSMC budget: {budget}" + (f"; 'stored long run' series from {source}" if stored else ""),
              "columns: panel, series, x = alpha, y = gamma, yerr (DSMC standard error)"]
    return finish(res, out, fig, series, ("panel", "series", "alpha", "gamma", "gamma_err"), header)
