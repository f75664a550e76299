"""Figure ``fig2``: Lambda vs sigma0/sigma in a dilute gas without gravity, equal mass density.

phi = 0, g* = 0, M = omega^3. The first Sonine approximation gives Lambda = 0 identically
there ((7.1) with g* = 0); the paper's point is that the second Sonine does not.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import thermal_diffusion_factor
from ._common import SONINE1, SONINE2, FigureResult, Series, agg_figure, draw, finish, note_missing

CASES = ((0.7, 0.7), (0.5, 0.9))  # (alpha, alpha0): solid, dashed
OMEGA = (0.5, 5.0)


def lambda_curves(order: int = 2, omega: np.ndarray | None = None) -> dict[tuple, tuple]:
    """{(alpha, alpha0): (omega, Lambda)} at phi = 0, g* = 0, M = omega^3 (fig. fig2)."""
    if omega is None:
        omega = np.linspace(*OMEGA, 181)
    return {(a, a0): (omega, np.asarray(thermal_diffusion_factor(3, omega**3, omega, 0.0, a, a0,
                                                                 0.0, order)))
            for a, a0 in CASES}


def build_fig2(out: Path, budget: str = "fast", progress=None) -> FigureResult:
    res = FigureResult("fig2")
    styles = {CASES[0]: "-", CASES[1]: "--"}
    series = []
    for (a, a0), (w, lam) in lambda_curves(2).items():
        series.append(Series(f"{SONINE2}, alpha = {a:g}, alpha0 = {a0:g}", w, lam,
                             style=dict(color="k", ls=styles[(a, a0)])))
        i = int(np.argmax(lam))
        s = np.sign(lam)
        zeros = [float(w[j] - lam[j] * (w[j + 1] - w[j]) / (lam[j + 1] - lam[j]))
                 for j in np.flatnonzero(s[:-1] * s[1:] < 0)]
        res.numbers[f"alpha={a:g},alpha0={a0:g}"] = dict(omega_peak=float(w[i]), Lambda_peak=float(lam[i]),
                                                         zeros=zeros)
    res.key = "; ".join(f"{k}: peak Lambda {v['Lambda_peak']:+.4f} at omega {v['omega_peak']:.3g}, "
                        f"zeros at omega {', '.join(f'{z:.3f}' for z in v['zeros'])}"
                        for k, v in res.numbers.items())
    for (a, a0), (w, lam) in lambda_curves(1).items():  # the reference: zero identically
        series.append(Series(f"{SONINE1}, alpha = {a:g}, alpha0 = {a0:g} (Lambda = 0, (7.1))", w, lam,
                             style=dict(color="0.6", lw=0.8, ls=styles[(a, a0)])))
        res.numbers[f"max |Lambda| {SONINE1} alpha={a:g},alpha0={a0:g}"] = float(np.max(np.abs(lam)))
    fig, (ax,) = agg_figure()
    for s in series:
        draw(ax, s)
    ax.axhline(0.0, color="0.85", lw=0.6, zorder=0)
    ax.set(xlabel=r"$\sigma_0/\sigma$", ylabel=r"$\Lambda$",
           title=r"fig2: $\phi = 0$, $g^* = 0$, $m_0/m = (\sigma_0/\sigma)^3$")
    ax.legend(frameon=False, fontsize=7)
    note_missing(fig, res.missing)
    header = ["figure fig2: Lambda vs omega; d=3, phi=0, g*=0, M=omega^3, (alpha, alpha0) in "
              "{(0.7, 0.7), (0.5, 0.9)}",
              "columns: panel, series, x = omega, y = Lambda, yerr (empty)"]
    return finish(res, out, fig, series, ("panel", "series", "omega", "Lambda", "yerr"), header)
