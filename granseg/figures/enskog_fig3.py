"""Figure ``fig3-dsmc``: the fig3 phase diagram (phi = 0.1, alpha = alpha0 = 0.8, g* = 0)
with the sign of Lambda measured by the Enskog slab DSMC at eight points.

Markers on the first and second Sonine boundaries, coloured by the measured sign (BNE,
Lambda > 0: blue; RBNE, Lambda < 0: red, as the shading of the second Sonine's regions; undecided within two standard errors or not
measured: open grey). Budget "paper": the stored long runs
(granseg/data/enskog_fig3.csv, made by ``python -m tools.enskog_fig3``); budget "fast": the
four points where the two Sonine orders disagree in sign, re-run with few particles (errors
~2x larger), beside the stored ones.

Right panel: every stored run's Lambda with its error against the Lambda of the kinetic
equation it simulated (its scene's, granseg.dsmc.slab.sections.kinetic_equation: the stored
runs read chi0 at the midpoint, the standard equation), Sonine order 6 at the run's bulk
phi; the other equation's value beside it (open), so the distance between the two theories
shows against the error bars.
"""
from __future__ import annotations

import csv
from importlib import resources
from pathlib import Path

import numpy as np

from ..campaigns.enskog_fig3 import ALPHA, POINTS, row, scene_for
from ..parameters import HIGHEST_ORDER, KINETIC_EQUATIONS


def stored_points() -> list[dict]:
    """Rows of granseg/data/enskog_fig3.csv (empty if absent)."""
    path = resources.files("granseg") / "data" / "enskog_fig3.csv"
    if not path.is_file():
        return []
    with path.open() as fh:
        return [{k: (v if k == "status" else (float(v) if v else np.nan)) for k, v in r.items()}
                for r in csv.DictReader(fh)]


def against_theory() -> list[dict]:
    """The stored runs (granseg/data/enskog_fig3.json) with the equation each simulated and
    Lambda[HIGHEST_ORDER] of both equations at its bulk phi (g* = 0)."""
    from .. import thermal_diffusion_factor
    from ..dsmc.campaign import load_points
    from ..dsmc.slab.sections import kinetic_equation

    data = load_points("enskog_fig3")
    out = []
    for p in data["points"]:
        if "digest" not in p or p.get("Lambda") is None:
            continue
        eq = kinetic_equation(data["scenes"][p["digest"]])
        th = {e: float(thermal_diffusion_factor(d=3, M=p["M"], omega=p["omega"],
                                                phi=p["phi_bulk"], alpha=ALPHA, gstar=0.0,
                                                order=HIGHEST_ORDER, enskog=e))
              for e in KINETIC_EQUATIONS}
        other = next(e for e in KINETIC_EQUATIONS if e != eq)
        out.append({**p, "equation": eq, "theory": th[eq], "theory_other": th[other],
                    "sigmas": (p["Lambda"] - th[eq]) / p["Lambda_err"],
                    "sigmas_other": (p["Lambda"] - th[other]) / p["Lambda_err"]})
    return out


def verdict(row: dict) -> str:
    """'BNE' / 'RBNE' when the measured Lambda is two standard errors from 0, else
    'undecided'; 'not measured' when the simulator says so."""
    if row["status"] != "measured":
        return "not measured"
    lam, err = row["Lambda"], row["Lambda_err"]
    if abs(lam) < 2.0 * err:
        return "undecided"
    return "BNE" if lam > 0 else "RBNE"


#: Marker colours by verdict.
_COLOURS = {"BNE": "#2166ac", "RBNE": "#c0392b", "undecided": "0.5", "not measured": "0.5"}
#: The points of the fast budget: where the two Sonine orders disagree in sign.
FAST_POINTS = POINTS[:4]


def fast_points(progress=None) -> list[dict]:
    """Run the fast budget at FAST_POINTS (one process, minutes; larger errors; scenes of
    granseg.campaigns.enskog_fig3)."""
    from ..dsmc import simulate

    rows = []
    for i, (w, m) in enumerate(FAST_POINTS):
        sc = scene_for(w, m, "fast", POINTS.index((w, m)))
        rows.append(row(sc, simulate(sc, progress=False)))
        if progress:
            progress(i + 1, len(FAST_POINTS))
    return rows


def build_fig3_dsmc(out: Path, budget: str = "fast", progress=None):
    """fig3's boundaries (first Sonine with and without dgamma, second Sonine) with the DSMC
    markers coloured by the measured sign of Lambda."""
    from ._common import agg_figure, finish, note_missing
    from .dsmc_points import check_budget
    from .phase import FIGURES, PHASE_COLUMNS, diagrams, phase_rows, plot

    from ._common import FigureResult
    check_budget(budget)
    res = FigureResult("fig3-dsmc")
    dias = diagrams("fig3")
    _title, _params, curves = FIGURES["fig3"]
    fig, (ax, bx) = agg_figure(ncols=2, width=5.4, height=4.9)
    plot(ax, dias, curves, shade=list(dias)[-1])
    sets = [("stored long runs", stored_points(), "o")]
    if budget == "fast":
        sets.append(("fast budget", fast_points(progress), "s"))
    if not sets[0][1]:
        res.missing.append("DSMC long runs: granseg/data/enskog_fig3.csv absent "
                           "(python -m tools.enskog_fig3)")
    lines = []
    for label, rows, mk in sets:
        for r in rows:
            v = verdict(r)
            filled = v in ("BNE", "RBNE")
            c = _COLOURS[v]
            ax.plot(r["omega"] + (0.04 if mk == "s" else 0.0), r["M"], mk, ms=6, color=c,
                    mfc=c if filled else "none", mew=1.2, zorder=5)
            res.numbers[f"{label} omega={r['omega']:g} M={r['M']:g}"] = (
                float(r["Lambda"]), float(r["Lambda_err"]), v)
            lines.append(f"DSMC {label}: omega={r['omega']:g}, M={r['M']:g}: Lambda = "
                         f"{r['Lambda']:+.3f} ± {r['Lambda_err']:.3f} -> {v} ({r['status']})")
    for v in ("BNE", "RBNE", "undecided"):
        ax.plot([], [], "o", color=_COLOURS[v], mfc=_COLOURS[v] if v != "undecided" else "none",
                label=f"DSMC: {v}" + (" / not measured" if v == "undecided" else ""))
    ax.set_title("fig3 with Enskog DSMC: $\\phi = 0.1$, $g^* = 0$, $\\alpha = \\alpha_0 = 0.8$",
                 fontsize=9)
    comp = against_theory()
    for r in comp:
        filled = r.get("status") == "measured" and not r.get("error_flag")
        bx.errorbar(r["theory"], r["Lambda"], yerr=r["Lambda_err"], fmt="o", ms=5,
                    color="k", mfc="k" if filled else "none", capsize=2, zorder=5)
        bx.plot([r["theory"], r["theory_other"]], [r["Lambda"]] * 2, "-", color="0.6", lw=0.8)
        bx.plot(r["theory_other"], r["Lambda"], "o", ms=5, color="0.6", mfc="none")
        res.numbers[f"{r['equation']} omega={r['omega']:g} M={r['M']:g} seed={r['seed']:g}"] = (
            float(r["Lambda"]), float(r["Lambda_err"]), r["theory"], r["theory_other"])
        lines.append(f"DSMC seed {r['seed']:g} ({r['equation']} equation): omega={r['omega']:g}, "
                     f"M={r['M']:g}, phi_bulk={r['phi_bulk']:.4f}: Lambda = {r['Lambda']:+.3f} ± "
                     f"{r['Lambda_err']:.3f}; Lambda[{HIGHEST_ORDER}] of that equation "
                     f"{r['theory']:+.3f} ({r['sigmas']:+.1f} sigma), of the other "
                     f"{r['theory_other']:+.3f} ({r['sigmas_other']:+.1f} sigma)"
                     + f"; {r.get('status')}"
                     + (f"; {r['error_flag']}" if r.get("error_flag") else ""))
    if comp:
        lo = min(min(r["theory"], r["theory_other"], r["Lambda"] - r["Lambda_err"]) for r in comp)
        hi = max(max(r["theory"], r["theory_other"], r["Lambda"] + r["Lambda_err"]) for r in comp)
        pad = 0.05 * (hi - lo)
        bx.plot([lo - pad, hi + pad], [lo - pad, hi + pad], "--", color="0.4", lw=0.8)
    bx.plot([], [], "o", color="k", label="measured vs its equation (open: not measured or "
                                          "error flagged)")
    bx.plot([], [], "o", color="0.6", mfc="none", label="... vs the other equation")
    bx.set_xlabel(f"$\\Lambda$ of the simulated equation (Sonine {HIGHEST_ORDER}, bulk $\\phi$)")
    bx.set_ylabel("$\\Lambda$ measured (Enskog slab DSMC)")
    bx.set_title("stored runs against the theory of their kinetic equation", fontsize=9)
    fig.legend(fontsize=7, loc="outside lower center", ncols=2, frameon=False)
    note_missing(fig, res.missing)
    res.key = "; ".join(f"({k.split('omega=')[1]}): {v[2]}" for k, v in res.numbers.items()
                        if k.startswith("stored")) or "no stored DSMC points"
    header = ["figure fig3-dsmc: fig3's Lambda = 0 boundaries and the sign of Lambda measured by "
              "the Enskog slab DSMC (verdict: |Lambda| > 2 standard errors)"] + lines + [
              "columns: " + ", ".join(PHASE_COLUMNS)]
    return finish(res, out, fig, [], PHASE_COLUMNS, header, rows=phase_rows(dias))
