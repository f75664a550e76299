"""BNE/RBNE phase diagrams: figures ``fig3``, ``fig4``, ``fig5``, ``fig6`` and ``granseg phase``.

Each figure overlays the Lambda = 0 boundaries of several approximations (from
:func:`granseg.phase_boundary.phase_diagram`), shades the regions of the most accurate one
and labels them by the computed sign of Lambda. The window (the paper does not
print its axes) is sigma0/sigma in [0.5, 5], m0/m in [0.1, 100] on a log axis.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..parameters import DEFAULT_ENSKOG, DEFAULT_ORDER, ENSKOG_LABELS
from ..phase_boundary import PhaseDiagram, phase_diagram
from ._common import (SONINE1, SONINE1_NO_DGAMMA, SONINE2, FigureResult, agg_figure, finish,
                      note_missing, save_png, write_csv)

OMEGA_RANGE = (0.5, 5.0)
M_RANGE = (0.1, 100.0)
GRID = (400, 400)
#: omega values at which the figures report the boundary M (their key numbers).
KEY_OMEGAS = (2.0, 3.0)


@dataclass(frozen=True)
class Curve:
    """One approximation of a phase-diagram figure."""

    name: str
    order: int
    dgamma: bool = True
    equipartition: bool = False
    alpha: float | None = None  # None: the figure's alpha
    style: tuple = ()

    def kw(self) -> dict:
        return dict(order=self.order, dgamma=self.dgamma, equipartition=self.equipartition)


_DOTTED = (("color", "C2"), ("ls", ":"), ("lw", 1.8))
_DASHED = (("color", "C1"), ("ls", "--"), ("lw", 1.5))
_SOLID = (("color", "k"), ("ls", "-"), ("lw", 1.5))
THREE = (Curve(SONINE1_NO_DGAMMA, 1, dgamma=False, style=_DOTTED), Curve(SONINE1, 1, style=_DASHED),
         Curve(SONINE2, 2, style=_SOLID))

#: figure -> (title, physical parameters, curves)
FIGURES = {
    "fig3": ("fig3: $\\phi = 0.1$, $g^* = 0$, $\\alpha = 0.8$", dict(phi=0.1, gstar=0.0, alpha=0.8), THREE),
    "fig4": ("fig4: $\\phi = 0.5$, $g^* = 0$, $\\alpha = 0.8$", dict(phi=0.5, gstar=0.0, alpha=0.8), THREE),
    "fig5": ("fig5: $\\phi = 0.2$, $|g^*| \\to \\infty$, $\\alpha = 0.9$",
             dict(phi=0.2, gstar=-math.inf, alpha=0.9), THREE),
    "fig6": ("fig6: $\\phi = 0.1$, $g^* = 0$ (second Sonine)", dict(phi=0.1, gstar=0.0, alpha=0.5), (
        Curve(f"{SONINE2}, alpha = 0.9", 2, alpha=0.9, style=(("color", "C0"), ("ls", "-"), ("lw", 1.5))),
        Curve(f"{SONINE2}, alpha = 0.5", 2, alpha=0.5, style=_SOLID),
        Curve(f"{SONINE2}, alpha = 0.5, T0 = T", 2, alpha=0.5, equipartition=True, style=_DASHED),
    )),
}


def diagrams(name: str, *, grid=GRID) -> dict[str, PhaseDiagram]:
    """{curve name: PhaseDiagram} of figure ``name``."""
    _, params, curves = FIGURES[name]
    out = {}
    for c in curves:
        kw = dict(params, alpha=params["alpha"] if c.alpha is None else c.alpha)
        out[c.name] = phase_diagram(3, **kw, **c.kw(), omega_range=OMEGA_RANGE, M_range=M_RANGE, grid=grid)
    return out


def boundary_spread(dias: dict[str, PhaseDiagram], omegas) -> tuple[float, float]:
    """max over omegas of (max M - min M)/min M among the curves' lowest boundary; (spread, omega)."""
    worst, at = 0.0, math.nan
    for w in omegas:
        roots = [pd.boundary_at(w) for pd in dias.values()]
        if any(r.size == 0 for r in roots) or len(roots) < 2:
            continue
        lows = np.array([r[0] for r in roots])
        s = float((lows.max() - lows.min()) / lows.min())
        if s > worst:
            worst, at = s, float(w)
    return worst, at


def _style(name: str, curves) -> dict:
    """The style of the curve called ``name`` (black if it is not one of ``curves``)."""
    for c in curves:
        if c.name == name:
            return dict(c.style)
    return dict(color="k", lw=1.5)


def plot(ax, dias: dict[str, PhaseDiagram], curves=(), shade: str | None = None) -> None:
    """Boundaries of every diagram; the regions of ``shade`` (default: the last) shaded and labelled."""
    from matplotlib.colors import ListedColormap

    if dias:
        ref = dias[shade] if shade else list(dias.values())[-1]
        ax.pcolormesh(ref.omega, ref.M, ref.sign.T, cmap=ListedColormap(["#f4d6d6", "#ffffff", "#d6e4f4"]),
                      vmin=-1.5, vmax=1.5, shading="nearest", rasterized=True, zorder=0)
        for label, w, m in ref.label_points():
            ax.text(w, m, label, ha="center", va="center", fontsize=11, color="0.25")
    for name, pd in dias.items():
        style = _style(name, curves)
        for k, b in enumerate(pd.branches):
            ax.plot(b.omega, b.M, label=name if k == 0 else None, **style)
        if pd.empty:
            ax.plot([], [], label=f"{name}: no boundary in window", **style)
    ax.set_xlim(*OMEGA_RANGE if not dias else (list(dias.values())[0].omega[[0, -1]]))
    if dias:
        first = list(dias.values())[0]
        ax.set_ylim(first.M[0], first.M[-1])
        if first.log_M:
            ax.set_yscale("log")
    ax.set(xlabel=r"$\sigma_0/\sigma$", ylabel=r"$m_0/m$")


def phase_rows(dias: dict[str, PhaseDiagram]):
    for name, pd in dias.items():
        for k, b in enumerate(pd.branches):
            for w, m, r, above in zip(b.omega, b.M, b.refined, b.labels):
                yield (name, k, w, m, int(r), above)


PHASE_COLUMNS = ("series", "branch", "omega", "M", "refined", "above")
_REFINED_NOTE = "refined: 1 = brentq in M at fixed omega (|dM| <= 1e-9), 2 = in omega at fixed M (turning point), 0 = contour estimate"


def _header(name: str, params: dict, dias: dict[str, PhaseDiagram], d: int = 3) -> list[str]:
    equations = sorted({pd.settings["enskog"] for pd in dias.values()}) or [DEFAULT_ENSKOG]
    lines = [f"figure {name}: Lambda = 0 boundaries in the (omega = sigma0/sigma, M = m0/m) plane; "
             f"d={d}, " + ("alpha0=alpha, " if "alpha0" not in params else "")
             + ", ".join(f"{k}={v:g}" for k, v in params.items()),
             "kinetic equation: " + "; ".join(ENSKOG_LABELS[e] for e in equations),
             "columns: series, branch, omega, M, refined, above (the region just above this point: the sign "
             "of Lambda at (omega, M (1 + 1e-6)))",
             _REFINED_NOTE]
    lines += [f"{n}: {pd.describe()}; region fractions {pd.region_fractions()}" for n, pd in dias.items()]
    return lines


def build(name: str, out: Path, budget: str = "fast", progress=None) -> FigureResult:
    """Figure fig3, fig4, fig5 or fig6."""
    title, params, curves = FIGURES[name]
    res = FigureResult(name)
    dias = diagrams(name)
    fig, (ax,) = agg_figure(width=5.4, height=4.9)
    plot(ax, dias, curves, shade=list(dias)[-1])
    ax.set_title(title, fontsize=10)
    fig.legend(fontsize=7, loc="outside lower center", ncols=2, frameon=False)
    note_missing(fig, res.missing)
    for n, pd in dias.items():
        res.numbers[n] = {f"M(omega={w:g})": pd.boundary_at(w).tolist() for w in KEY_OMEGAS}
        res.numbers[n]["region_fractions"] = pd.region_fractions()
    if name == "fig5":
        spread, at = boundary_spread({n: d for n, d in dias.items()}, np.linspace(*OMEGA_RANGE, 46))
        res.numbers["collapse_spread"] = dict(relative=spread, omega=at)
        res.key = f"collapse spread {100 * spread:.2f}% (at omega {at:.3g}); "
    if name == "fig6":
        res.key += "BNE fraction " + ", ".join(f"{n}: {v['region_fractions']['BNE']:.3f}"
                                               for n, v in res.numbers.items() if "region_fractions" in v)
    else:
        res.key += "; ".join(f"{n}: M(2)={_fmt_roots(v['M(omega=2)'])}, M(3)={_fmt_roots(v['M(omega=3)'])}"
                             for n, v in res.numbers.items() if "region_fractions" in v)
    return finish(res, out, fig, [], PHASE_COLUMNS, _header(name, params, dias), rows=phase_rows(dias))


def _fmt_roots(r: list) -> str:
    return "/".join(f"{x:.4g}" for x in r) if r else "none"


def build_fig3(out, budget="fast", progress=None):
    return build("fig3", out, budget, progress)


def build_fig4(out, budget="fast", progress=None):
    return build("fig4", out, budget, progress)


def build_fig5(out, budget="fast", progress=None):
    return build("fig5", out, budget, progress)


def build_fig6(out, budget="fast", progress=None):
    return build("fig6", out, budget, progress)


def build_phase(out: Path, *, phi: float, alpha: float, alpha0=None, gstar: float = 0.0,
                order: int = DEFAULT_ORDER, dgamma: bool = True, equipartition: bool = False,
                grid=GRID, d: int = 3, enskog: str = DEFAULT_ENSKOG,
                omega_range: tuple[float, float] = OMEGA_RANGE,
                M_range: tuple[float, float] = M_RANGE) -> tuple[PhaseDiagram, Path, Path]:
    """``granseg phase``: one diagram, PNG + CSV named by its parameters (d = 2: "_d2" in the
    name; the standard Enskog equation: "_standard"; a window other than the figures':
    "_w<lo>-<hi>_M<lo>-<hi>"). out must be a directory (or not exist yet): checked before the
    diagram is computed."""
    if out.exists() and not out.is_dir():
        raise ValueError(f"--out {str(out)!r} is a file, not a directory")
    pd = phase_diagram(d, phi, alpha, alpha0, gstar, order, dgamma=dgamma, equipartition=equipartition,
                       enskog=enskog, omega_range=omega_range, M_range=M_range, grid=grid)
    s = pd.settings
    g = "-inf" if math.isinf(s["gstar"]) else f"{s['gstar']:g}"
    stem = (f"phase{'' if d == 3 else f'_d{d}'}_phi{s['phi']:g}_alpha{s['alpha']:g}_alpha0{s['alpha0']:g}_g{g}_order{order}"
            f"{'' if dgamma else '_nodgamma'}{'_equipartition' if equipartition else ''}"
            f"{'' if enskog == DEFAULT_ENSKOG else f'_{enskog}'}")
    if (tuple(omega_range), tuple(M_range)) != (OMEGA_RANGE, M_RANGE):
        stem += f"_w{omega_range[0]:g}-{omega_range[1]:g}_M{M_range[0]:g}-{M_range[1]:g}"
    label = "Lambda = 0 (" + {1: SONINE1, 2: SONINE2}.get(order, f"Sonine {order}")
    if not dgamma:
        label += ", d gamma/d phi = 0"
    if equipartition:
        label += ", T0 = T"
    if enskog != DEFAULT_ENSKOG:
        label += f", {ENSKOG_LABELS[enskog]}"
    label += ")"
    dias = {label: pd}
    fig, (ax,) = agg_figure(width=5.4, height=4.9)
    plot(ax, dias)
    ax.set_title(("" if d == 3 else f"d = {d}, ") + fr"$\phi = {s['phi']:g}$, $\alpha = {s['alpha']:g}$, $\alpha_0 = {s['alpha0']:g}$, "
                 fr"$g^* = {g}$", fontsize=10)
    fig.legend(fontsize=7, loc="outside lower center", ncols=2, frameon=False)
    if pd.empty:
        note_missing(fig, [pd.describe()])
    out.mkdir(parents=True, exist_ok=True)
    png = save_png(fig, out / f"{stem}.png")
    params = dict(phi=s["phi"], alpha=s["alpha"], alpha0=s["alpha0"], gstar=s["gstar"], order=order)
    header = _header("phase", params, dias, d) + [
        f"Sonine order {order} (package default {DEFAULT_ORDER}: the lowest converged to 1 % in Lambda "
        "over the windows of fig2-fig6; see `granseg convergence`)"]
    csv = write_csv(out / f"{stem}.csv", PHASE_COLUMNS, phase_rows(dias), header)
    return pd, png, csv
