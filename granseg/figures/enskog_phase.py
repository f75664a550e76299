"""Figure ``fig34-enskog``: the BNE/RBNE boundaries of fig3/fig4 under both kinetic equations.

Beyond the paper. The boundary Lambda = 0 in the (sigma0/sigma, m0/m) plane (d = 3,
alpha = alpha0 = 0.8, g* = 0, the window of fig3-fig6) at phi = 0.1, 0.3, 0.5, for the
revised Enskog equation (the paper's: D* through the chemical potential (7.4)) and the
standard one (chi0 read at the midpoint of the centres), at the package's default Sonine
order and at the second (the paper's best). The two equations differ only in D*, and
coincide at sigma0 = sigma (derivations/contact_rule.py); the figure shows how far apart
they put the boundary, and shades where the sign of Lambda differs between them.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..parameters import DEFAULT_ORDER, ENSKOG_LABELS, KINETIC_EQUATIONS
from ..phase_boundary import PhaseDiagram, phase_diagram
from ._common import FigureResult, agg_figure, finish
from .phase import GRID, KEY_OMEGAS, M_RANGE, OMEGA_RANGE, PHASE_COLUMNS

NAME = "fig34-enskog"
PHIS = (0.1, 0.3, 0.5)
ALPHA = 0.8
ORDERS = (DEFAULT_ORDER, 2)
#: omega nodes on which the largest boundary shift is searched.
SHIFT_OMEGAS = np.linspace(*OMEGA_RANGE, 91)
_STYLE = {("revised", DEFAULT_ORDER): dict(color="k", ls="-", lw=1.6),
          ("standard", DEFAULT_ORDER): dict(color="C3", ls="--", lw=1.6),
          ("revised", 2): dict(color="0.45", ls=":", lw=1.1),
          ("standard", 2): dict(color="C1", ls=":", lw=1.1)}


def series_name(phi: float, enskog: str, order: int) -> str:
    return f"phi = {phi:g}, {enskog}, Sonine {order}"


def diagrams(grid=GRID, phis=PHIS, orders=ORDERS) -> dict[tuple[float, str, int], PhaseDiagram]:
    """{(phi, enskog, order): PhaseDiagram} of the figure."""
    return {(ph, e, n): phase_diagram(3, ph, ALPHA, ALPHA, 0.0, n, enskog=e, omega_range=OMEGA_RANGE,
                                      M_range=M_RANGE, grid=grid)
            for ph in phis for n in orders for e in KINETIC_EQUATIONS}


def _lowest(pd: PhaseDiagram, omega: float) -> float:
    r = pd.boundary_at(omega)
    return float(r[0]) if r.size else math.nan


def boundary_shifts(dias: dict, phi: float, order: int, omegas=KEY_OMEGAS) -> dict:
    """The boundary under each equation at ``omegas`` (every root in the window), and the
    largest shift of the lowest boundary, max over SHIFT_OMEGAS of |ln(M_standard/M_revised)|,
    reported as the ratio M_standard/M_revised at that omega."""
    rev, std = dias[phi, "revised", order], dias[phi, "standard", order]
    out: dict = {f"M(omega={w:g})": {e: dias[phi, e, order].boundary_at(w).tolist() for e in KINETIC_EQUATIONS}
                 for w in omegas}
    ratio = np.array([_lowest(std, w) / _lowest(rev, w) for w in SHIFT_OMEGAS])
    k = int(np.nanargmax(np.abs(np.log(ratio))))
    out["largest_shift"] = dict(omega=float(SHIFT_OMEGAS[k]), ratio=float(ratio[k]))
    out["branches"] = {e: len(dias[phi, e, order].branches) for e in KINETIC_EQUATIONS}
    out["sign_differs_fraction"] = float(np.mean(rev.sign != std.sign))
    return out


def _fmt(r: list) -> str:
    return "/".join(f"{x:.4g}" for x in r) if r else "none"


def build_fig34_enskog(out: Path, budget: str = "fast", progress=None) -> FigureResult:
    """Three panels (phi = 0.1, 0.3, 0.5): both equations at orders DEFAULT_ORDER and 2."""
    from matplotlib.colors import ListedColormap

    res = FigureResult(NAME)
    dias = diagrams()
    fig, axes = agg_figure(ncols=len(PHIS), width=4.3, height=4.4)
    for ax, ph in zip(axes, PHIS):
        rev, std = dias[ph, "revised", DEFAULT_ORDER], dias[ph, "standard", DEFAULT_ORDER]
        differ = (rev.sign != std.sign).astype(float)
        ax.pcolormesh(rev.omega, rev.M, differ.T, cmap=ListedColormap(["#ffffff", "#f6e3a1"]), vmin=0, vmax=1,
                      shading="nearest", rasterized=True, zorder=0)
        for (p, e, n), pd in dias.items():
            if p != ph:
                continue
            for k, b in enumerate(pd.branches):
                ax.plot(b.omega, b.M, label=f"{ENSKOG_LABELS[e]}, Sonine {n}" if k == 0 and ph == PHIS[0] else None,
                        **_STYLE[e, n])
        for label, w, m in rev.label_points():
            both = std.Lambda_at(w, m) * rev.Lambda_at(w, m) > 0
            ax.text(w, m, label if both else f"{label} (revised only)", ha="center", va="center",
                    fontsize=10 if both else 7, color="0.3")
        ax.set_yscale("log")
        ax.set(xlim=OMEGA_RANGE, ylim=M_RANGE, xlabel=r"$\sigma_0/\sigma$", ylabel=r"$m_0/m$")
        ax.set_title(fr"$\phi = {ph:g}$, $\alpha = \alpha_0 = {ALPHA:g}$, $g^* = 0$", fontsize=9)
        sh = boundary_shifts(dias, ph, DEFAULT_ORDER)
        res.numbers[f"phi={ph:g}"] = {n: boundary_shifts(dias, ph, n) for n in ORDERS}
        res.key += (f"phi {ph:g}: M(2) {_fmt(sh['M(omega=2)']['revised'])} -> {_fmt(sh['M(omega=2)']['standard'])}, "
                    f"M(3) {_fmt(sh['M(omega=3)']['revised'])} -> {_fmt(sh['M(omega=3)']['standard'])}; ")
    fig.legend(fontsize=7, loc="outside lower center", ncols=2, frameon=False)
    fig.suptitle("BNE/RBNE boundary under the revised and the standard Enskog equation "
                 "(shaded: the sign of Lambda differs)", fontsize=9)
    res.key = res.key.rstrip("; ") + f" (revised -> standard, Sonine {DEFAULT_ORDER})"
    header = [f"figure {NAME}: Lambda = 0 boundaries in the (omega = sigma0/sigma, M = m0/m) plane; d=3, "
              f"alpha=alpha0={ALPHA:g}, gstar=0, phi in {', '.join(f'{p:g}' for p in PHIS)}",
              "kinetic equations: " + "; ".join(f"{e} = {ENSKOG_LABELS[e]}" for e in KINETIC_EQUATIONS),
              "series: 'phi = F, EQUATION, Sonine N'; columns as in fig3: branch, omega, M, refined, above",
              f"shifts (revised -> standard), Sonine {DEFAULT_ORDER}: {res.key}"]
    for ph in PHIS:
        for n in ORDERS:
            ls = res.numbers[f"phi={ph:g}"][n]["largest_shift"]
            header.append(f"phi = {ph:g}, Sonine {n}: largest shift of the lowest boundary M_standard/M_revised = "
                          f"{ls['ratio']:.4f} at omega = {ls['omega']:.3g}")
    rows = ((series_name(p, e, n), k, w, m, int(r), lab)
            for (p, e, n), pd in dias.items() for k, b in enumerate(pd.branches)
            for w, m, r, lab in zip(b.omega, b.M, b.refined, b.labels))
    return finish(res, out, fig, [], PHASE_COLUMNS, header, rows=rows)
