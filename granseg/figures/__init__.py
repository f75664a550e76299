"""The paper's figures, each as a PNG and a CSV of every plotted series.

    make(name, out, budget="fast") -> FigureResult       one figure
    NAMES                                                 the figure labels, paper order, then
                                                          ``convergence`` (beyond the paper: the Sonine order study)

Figure labels are the paper's: ``fign1``, ``fign2`` (temperature ratio), ``mu2``, ``mu15``
(D0 vs DSMC), ``fig2`` (dilute Lambda), ``fig2-dsmc`` (fig2's Lambda measured by the slab
DSMC, beyond the paper), ``fig3``-``fig6`` (BNE/RBNE phase diagrams), ``fig3-dsmc`` (fig3 with
the sign of Lambda measured by the Enskog slab DSMC, beyond the paper), ``fig34-enskog`` (the
fig3/fig4 boundaries under the revised and the standard Enskog equation, beyond the paper).
A series that was not computed (the DSMC symbols when a caller skips the simulation) is
named as missing on the plot, in the CSV header and in the result's status ("partial").
"""
from __future__ import annotations

import time
from pathlib import Path
from typing import Callable

from . import convergence, diffusion, dilute_lambda, enskog_fig3, enskog_phase, phase, slab_lambda, temperature
from ._common import FigureResult
from .dsmc_points import check_budget

#: name -> (builder(out, budget, progress), one-line description)
REGISTRY: dict[str, tuple[Callable[..., FigureResult], str]] = {
    "fign1": (temperature.build_fign1, "Delta = -phi d gamma/d phi vs phi (M = 8, omega = 2)"),
    "fign2": (temperature.build_fign2, "gamma vs alpha, theory and DSMC (omega = 2, phi = 0.2)"),
    "mu2": (diffusion.build_mu2, "D0(alpha)/D0(1), M = 1/8 and 2: Sonine 1, 2 and DSMC"),
    "mu15": (diffusion.build_mu15, "D0(alpha)/D0(1), M = 1/5 and 1/2: Sonine 1, 2 and DSMC"),
    "fig2": (dilute_lambda.build_fig2, "Lambda (second Sonine) vs omega, phi = 0, g* = 0, M = omega^3"),
    "fig2-dsmc": (slab_lambda.build_fig2_dsmc,
                  "Lambda vs omega measured by the slab DSMC over the Sonine 1, 2 curves"),
    "fig3": (phase.build_fig3, "phase diagram phi = 0.1, g* = 0, alpha = 0.8"),
    "fig3-dsmc": (enskog_fig3.build_fig3_dsmc,
                  "fig3 with the sign of Lambda measured by the Enskog slab DSMC"),
    "fig4": (phase.build_fig4, "phase diagram phi = 0.5, g* = 0, alpha = 0.8"),
    "fig5": (phase.build_fig5, "phase diagram phi = 0.2, |g*| -> inf, alpha = 0.9"),
    "fig6": (phase.build_fig6, "phase diagrams phi = 0.1, g* = 0, alpha = 0.5, 0.9, and T0 = T"),
    # beyond the paper
    "fig34-enskog": (enskog_phase.build_fig34_enskog,
                     "fig3/fig4 boundaries, phi = 0.1, 0.3, 0.5, under the revised and the standard Enskog equation"),
    "convergence": (convergence.build_convergence, "D0*, D*, D^T*, Lambda vs Sonine order N; fig3 boundary per N; cost"),
}
NAMES = tuple(REGISTRY)


def make(name: str, out: str | Path = "granseg-figures", budget: str = "fast",
         progress: Callable[[int, int], None] | None = None) -> FigureResult:
    """Build figure ``name`` into directory ``out``; returns paths, status and key numbers."""
    if name not in REGISTRY:
        raise ValueError(f"figure {name!r} is not known; allowed: {', '.join(NAMES)}")
    check_budget(budget)
    t0 = time.perf_counter()
    result = REGISTRY[name][0](Path(out), budget, progress)
    result.seconds = time.perf_counter() - t0
    return result


__all__ = ["FigureResult", "NAMES", "REGISTRY", "make"]
