"""The kinetic diffusion coefficient D0(alpha)/D0(1): figures ``mu2`` and ``mu15``.

omega = 2, phi = 0.2, alpha0 = alpha; left panel the lighter intruder. Each theory curve
is divided by its own elastic value (the paper: "consistently obtained in each Sonine
approximation"); DSMC points by the DSMC elastic point when the scene has one, else by
the most accurate theory's elastic value (said in the CSV header).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import coefficients
from . import dsmc_points
from ._common import SONINE1, SONINE2, FigureResult, Series, agg_figure, draw, finish, note_missing

OMEGA, PHI = 2.0, 0.2
PANELS = {"mu2": (0.125, 2.0), "mu15": (0.2, 0.5)}
ALPHA = (0.5, 1.0)


def d0_ratio(M: float, alpha: np.ndarray, order: int) -> np.ndarray:
    """D0*(alpha)/D0*(1) at omega = 2, phi = 0.2, alpha0 = alpha, in Sonine order ``order``."""
    d0 = np.asarray(coefficients(3, M, OMEGA, PHI, alpha, order=order).D0_star)
    return d0 / coefficients(3, M, OMEGA, PHI, 1.0, order=order).D0_star


def _build(name: str, out: Path, budget: str, progress) -> FigureResult:
    res = FigureResult(name)
    norm_notes: list[str] = []
    rows, why = dsmc_points.points(name, budget, progress)
    if why:
        res.missing.append(why)
    lo = min([ALPHA[0]] + [r["alpha"] for r in rows])
    alpha = np.linspace(lo, 1.0, 101)
    best = 2
    stored, source = dsmc_points.stored_points(OMEGA, PHI)
    if stored:
        norm_notes.append(f"'DSMC, stored long run' from {source} (each M divided by its alpha = 1 point)")
    fig, axes = agg_figure(2, width=4.6)
    series: list[Series] = []
    for panel, (M, ax) in enumerate(zip(PANELS[name], axes)):
        mine = []
        for order, label, ls in ((2, SONINE2, "-"), (1, SONINE1, "--")):
            mine.append(Series(label, alpha, d0_ratio(M, alpha, order), panel=panel,
                               style=dict(color="k", ls=ls)))
        sel = sorted((r for r in rows if np.isclose(r["M"], M)), key=lambda r: r["alpha"])
        if sel:
            a = np.array([r["alpha"] for r in sel])
            d0 = np.array([r["D0_star"] for r in sel])
            err = np.array([r["D0_star_err"] for r in sel])
            if np.isclose(a[-1], 1.0):
                ref, how = d0[-1], "the DSMC point at alpha = 1"
            else:
                ref = coefficients(3, M, OMEGA, PHI, 1.0, order=best).D0_star
                how = f"the Sonine-{best} elastic value"
            norm_notes.append(f"DSMC M = {M:g} divided by {how}")
            mine.append(Series("DSMC", a, d0 / ref, yerr=err / ref, panel=panel,
                               style=dict(marker="o", color="C0", mfc="none")))
            for order, label in ((1, SONINE1), (2, SONINE2)):
                dev = np.max(np.abs(d0 / ref / d0_ratio(M, a, order) - 1))
                res.numbers[f"M={M:g} DSMC max dev vs {label}"] = float(dev)
        kept = sorted((r for r in stored if np.isclose(r["M"], M)), key=lambda r: r["alpha"])
        if kept:
            mine.append(Series("DSMC, stored long run", np.array([r["alpha"] for r in kept]),
                               np.array([r["D0_ratio"] for r in kept]),
                               yerr=np.array([r["D0_ratio_err"] for r in kept]), panel=panel,
                               style=dict(marker="s", color="C3", ms=4)))
            for order, label in ((1, SONINE1), (2, SONINE2)):
                dev = np.max(np.abs(mine[-1].y / d0_ratio(M, mine[-1].x, order) - 1))
                res.numbers[f"M={M:g} stored DSMC max dev vs {label}"] = float(dev)
        for s in mine:
            draw(ax, s)
        ax.set(xlabel=r"$\alpha = \alpha_0$", ylabel=r"$D_0(\alpha)/D_0(1)$",
               title=fr"{name}: $M = {M:g}$, $\omega = 2$, $\phi = 0.2$")
        ax.legend(frameon=False, fontsize=8)
        series += mine
        for s in mine:
            if s.yerr is None:
                res.numbers[f"M={M:g} {s.name} at alpha={lo:g}"] = float(s.y[0])
            else:
                res.numbers[f"M={M:g} {s.name} at alpha={s.x[0]:g}"] = float(s.y[0])
    note_missing(fig, res.missing)
    res.key = "; ".join(_key(M, lo, res.numbers) for M in PANELS[name])
    header = [f"figure {name}: D0(alpha)/D0(1) vs alpha = alpha0; d=3, omega=2, phi=0.2, "
              f"M in {PANELS[name]} (panels 0, 1)", f"DSMC budget: {budget}", *norm_notes,
              "columns: panel (M), series, x = alpha, y = D0(alpha)/D0(1), yerr (DSMC)"]
    return finish(res, out, fig, series, ("M", "series", "alpha", "D0_ratio", "D0_ratio_err"),
                  header, rows=_rows(series, PANELS[name]))


def _key(M: float, lo: float, n: dict) -> str:
    """'M=..: D0 ratio at alpha_min S1/S2/DSMC, DSMC max dev vs S2' from the numbers dict."""
    parts = [f"{lab} {n[k]:.4f}" for lab, k in (("S1", f"M={M:g} {SONINE1} at alpha={lo:g}"),
                                                ("S2", f"M={M:g} {SONINE2} at alpha={lo:g}"),
                                                ("DSMC", f"M={M:g} DSMC at alpha={lo:g}"),
                                                ("DSMC stored", f"M={M:g} DSMC, stored long run at alpha={lo:g}"))
             if k in n]
    dev = n.get(f"M={M:g} DSMC max dev vs {SONINE2}", n.get(f"M={M:g} DSMC max dev vs {SONINE1}"))
    vs = "S2" if f"M={M:g} DSMC max dev vs {SONINE2}" in n else "S1"
    tail = f" (DSMC max dev vs {vs} {100 * dev:.1f}%)" if dev is not None else ""
    return f"M={M:g} ratio at alpha={lo:g}: " + " ".join(parts) + tail


def _rows(series, Ms):
    from ._common import series_rows

    return series_rows(series, [f"{M:g}" for M in Ms])


def build_mu2(out: Path, budget: str = "fast", progress=None) -> FigureResult:
    """mu2: D0(alpha)/D0(1), M = 1/8 (left) and M = 2 (right)."""
    return _build("mu2", out, budget, progress)


def build_mu15(out: Path, budget: str = "fast", progress=None) -> FigureResult:
    """mu15: D0(alpha)/D0(1), M = 1/5 (left) and M = 1/2 (right)."""
    return _build("mu15", out, budget, progress)
