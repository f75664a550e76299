"""Figure ``fig2-dsmc``: fig2's Lambda(sigma0/sigma) measured by the slab DSMC.

d = 3, phi = 0, g* = 0, M = omega^3, (alpha, alpha0) = (0.7, 0.7) (and (0.5, 0.9) where
data exist): DSMC points with one-standard-error bars over the first and second Sonine
curves and the converged series (order 6). Budget "paper": the stored long runs (budget "long" of the tool) (granseg/data/slab_fig2.csv, made by
``python -m tools.slab_fig2``); budget "fast": the same points re-run with 6000 + 6000
particles and shorter runs (a few minutes in all; errors ~3x larger), drawn beside the
stored ones. Points the simulator reports as not measured (not relaxed, curved profile)
are drawn open and named in the CSV.
"""
from __future__ import annotations

import csv
from importlib import resources
from pathlib import Path

import numpy as np

from .. import thermal_diffusion_factor
from ._common import SONINE1, SONINE2, FigureResult, Series, agg_figure, draw, finish, note_missing
from .dilute_lambda import CASES, lambda_curves
from .dsmc_points import check_budget
from ..campaigns.slab_fig2 import OMEGAS, scene_for, seed_for

def stored_points() -> list[dict]:
    """Rows of granseg/data/slab_fig2.csv (empty if absent), one per (alpha, alpha0, omega):
    where a point was re-run in a longer slab or for longer, the longest run (largest
    length, then duration) stands for it; the others stay in the file."""
    path = resources.files("granseg") / "data" / "slab_fig2.csv"
    if not path.is_file():
        return []
    with path.open() as fh:
        rows = [{k: (v if k == "status" else (float(v) if v else np.nan)) for k, v in r.items()}
                for r in csv.DictReader(fh)]
    best: dict[tuple, dict] = {}
    for r in rows:
        key = (r["alpha"], r["alpha0"], r["omega"])
        size = (r.get("length", 50.0), r.get("duration", 250.0))
        if key not in best or size > (best[key].get("length", 50.0),
                                      best[key].get("duration", 250.0)):
            best[key] = r
    return list(best.values())


def chi2_against(order: int, rows: list[dict]) -> tuple[float, int]:
    """(chi^2, number of points) of the rows' measured Lambda against the Sonine order
    `order` at g* = 0: sum of ((Lambda - Lambda[order]) / Lambda_err)^2 over the rows whose
    status is "measured" (each a degree of freedom: the theory has no fitted parameter)."""
    meas = [r for r in rows if r["status"] == "measured"]
    chi2 = sum(((r["Lambda"] - float(thermal_diffusion_factor(
        d=3, M=r["omega"] ** 3, omega=r["omega"], phi=0.0, alpha=r["alpha"],
        alpha0=r["alpha0"], gstar=0.0, order=order))) / r["Lambda_err"]) ** 2 for r in meas)
    return float(chi2), len(meas)


def fast_points(progress=None) -> list[dict]:
    """Run the fast budget at (0.7, 0.7) (one process, a few minutes; scenes of
    granseg.campaigns.slab_fig2)."""
    from ..dsmc import simulate

    rows = []
    for i, w in enumerate(OMEGAS):
        r = simulate(scene_for(w, 0.7, 0.7, 0.0, "fast", seed_for(0.7, 0.7, i)), progress=False)
        rows.append({"alpha": 0.7, "alpha0": 0.7, "omega": w, "Lambda": r.Lambda,
                     "Lambda_err": r.Lambda_err, "status": r.Lambda_status})
        if progress:
            progress(i + 1, len(OMEGAS))
    return rows


def build_fig2_dsmc(out: Path, budget: str = "fast", progress=None) -> FigureResult:
    res = FigureResult("fig2-dsmc")
    styles = {CASES[0]: "-", CASES[1]: "--"}
    colors = {CASES[0]: "C0", CASES[1]: "C3"}
    series = []
    names = {1: SONINE1, 2: SONINE2, 6: "Sonine order 6 (converged)"}
    colors_th = {1: "0.6", 2: "k", 6: "C2"}
    for order in (1, 2, 6):
        for (a, a0), (w, lam) in lambda_curves(order).items():
            series.append(Series(f"{names[order]}, alpha = {a:g}, alpha0 = {a0:g}", w, lam,
                                 style=dict(color=colors_th[order],
                                            lw=0.8 if order == 1 else 1.0, ls=styles[(a, a0)])))
    check_budget(budget)
    sets = [("DSMC long run (stored)", stored_points())]
    if budget == "fast":
        sets.append(("DSMC fast budget", fast_points(progress)))
    if not sets[0][1]:
        res.missing.append("DSMC long run: granseg/data/slab_fig2.csv absent "
                           "(python -m tools.slab_fig2)")
    for label, rows in sets:
        for case in CASES:
            pts = [r for r in rows if (r["alpha"], r["alpha0"]) == case]
            for ok in (True, False):
                sel = [r for r in pts if (r["status"] == "measured") == ok]
                if not sel:
                    continue
                c = colors[case]
                mk = "o" if label.startswith("DSMC long") else "s"
                series.append(Series(
                    f"{label}, alpha = {case[0]:g}, alpha0 = {case[1]:g}"
                    + ("" if ok else " (not measured: not relaxed or curved)"),
                    np.array([r["omega"] for r in sel]), np.array([r["Lambda"] for r in sel]),
                    yerr=np.array([r["Lambda_err"] for r in sel]),
                    style=dict(color=c, marker=mk, ms=4, mfc=c if ok else "none")))
                if ok:
                    for r in sel:
                        res.numbers[f"{label} omega={r['omega']:g} alpha={case[0]:g}"] = (
                            float(r["Lambda"]), float(r["Lambda_err"]))
    long = [r for r in sets[0][1] if r["status"] == "measured"]
    res.key = ("; ".join(f"alpha {r['alpha']:g}/{r['alpha0']:g} omega {r['omega']:g}: "
                         f"{r['Lambda']:+.3f} ± {r['Lambda_err']:.3f}"
                         for r in sorted(long, key=lambda r: (-r["alpha"], r["omega"])))
               or "no stored DSMC points")
    if long:
        chi2, n = chi2_against(6, long)
        res.numbers["DSMC long run chi2 against Sonine order 6"] = {"chi2": chi2, "points": n}
        res.key += f"; chi2 against Sonine order 6: {chi2:.1f} for {n} points"
    fig, (ax,) = agg_figure()
    for s in series:
        draw(ax, s)
    ax.axhline(0.0, color="0.85", lw=0.6, zorder=0)
    ax.set(xlabel=r"$\sigma_0/\sigma$", ylabel=r"$\Lambda$",
           title=r"fig2 with DSMC: $\phi = 0$, $g^* = 0$, $m_0/m = (\sigma_0/\sigma)^3$")
    ax.legend(frameon=False, fontsize=5, loc="lower right")
    note_missing(fig, res.missing)
    if res.missing:
        res.status = "partial"
    header = ["figure fig2-dsmc: Lambda vs omega; d=3, phi=0, g*=0, M=omega^3; theory lines and "
              "slab-DSMC points (yerr: one standard error)",
              "columns: panel, series, x = omega, y = Lambda, yerr"]
    return finish(res, out, fig, series, ("panel", "series", "omega", "Lambda", "yerr"), header)
