"""The picture of one slab run (``granseg plot RUN_DIR``): its profiles n, n0, T, T0 against
z, and ln(n0/n) against ln T with the bulk's fitted line, whose slope is -Lambda by (1),
-Lambda d ln T = d ln(n0/n).

Reads only the run's files: profiles.csv (the cells, '#' lines skipped) and result.json
(Lambda, its error and the bulk's z range); writes RUN_DIR/profiles.png.
"""
from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np

from ..parameters import DEFAULT_ORDER
from ._common import agg_figure, save_png


def read_profiles(path: Path) -> dict[str, np.ndarray]:
    """The columns of a profiles.csv as float arrays."""
    with open(path) as fh:
        rows = list(csv.DictReader(line for line in fh if not line.startswith("#")))
    if not rows:
        raise ValueError(f"{path} holds no profile rows")
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def bulk_line(pr: dict[str, np.ndarray], bulk: tuple[float, float], Lambda: float):
    """(ln T, ln(n0/n), in-bulk mask, the line's intercept): the line of slope -Lambda
    through the bulk cells' mean."""
    x, y = np.log(pr["T"]), np.log(pr["n0"] / pr["n"])
    inb = (pr["z"] >= bulk[0]) & (pr["z"] <= bulk[1]) & np.isfinite(y)
    return x, y, inb, float(np.mean(y[inb] + Lambda * x[inb]))


def plot_run(run_dir: "str | Path") -> Path:
    """profiles.png of a finished slab run directory (ValueError naming what is missing)."""
    root = Path(run_dir)
    prof, res = root / "profiles.csv", root / "result.json"
    for f in (prof, res):
        if not f.is_file():
            raise ValueError(f"RUN_DIR {str(root)!r} holds no {f.name} (a slab run's directory "
                             "under --out, e.g. granseg-runs/slab-demo)")
    pr, r = read_profiles(prof), json.loads(res.read_text())
    lam, err = r.get("Lambda"), r.get("Lambda_err")
    bulk = tuple(r.get("bulk") or (math.nan, math.nan))
    fig, (a, b) = agg_figure(ncols=2, width=5.0, height=4.2)
    a.errorbar(pr["z"], pr["n"], pr["n_err"], color="C0", lw=1, label="n (gas)")
    a.errorbar(pr["z"], pr["n0"] / np.nanmean(pr["n0"]), pr["n0_err"] / np.nanmean(pr["n0"]),
               color="C1", lw=1, label="n0 / mean n0 (intruders)")
    t = a.twinx()
    t.plot(pr["z"], pr["T"], color="C3", lw=1.2, label="T")
    t.plot(pr["z"], pr["T0"], color="C3", ls="--", lw=1.2, label="T0")
    for z in bulk:
        if math.isfinite(z):
            a.axvline(z, color="0.6", lw=0.8, ls=":")
    a.set(xlabel=r"$z/\lambda_{ref}$", ylabel="density (mean gas density = 1)")
    t.set_ylabel("temperature")
    h1, l1 = a.get_legend_handles_labels()
    h2, l2 = t.get_legend_handles_labels()
    a.legend(h1 + h2, l1 + l2, fontsize=7, loc="upper center")
    a.set_title(f"{r.get('scene', {}).get('name', root.name)}: profiles (dotted: the bulk)", fontsize=9)
    if lam is not None and all(math.isfinite(v) for v in bulk):
        x, y, inb, c = bulk_line(pr, bulk, lam)
        b.plot(x[~inb], y[~inb], "o", ms=3, color="0.7", label="cells near the walls")
        b.plot(x[inb], y[inb], "o", ms=3, color="C0", label="bulk cells")
        xs = np.array([x[inb].min(), x[inb].max()])
        shown = f"{lam:.4g}" + (f" ± {err:.2g}" if err is not None else "")
        b.plot(xs, c - lam * xs, "-", color="k", label=rf"fit: $\Lambda$ = {shown}")
        theory = (r.get("Lambda_theory") or {})
        if theory:
            order = str(DEFAULT_ORDER) if str(DEFAULT_ORDER) in theory else max(theory, key=int)
            lt = theory[order]
            b.plot(xs, np.mean(y[inb] + lt * x[inb]) - lt * xs, "--", color="C3",
                   label=rf"theory [{order}]: $\Lambda$ = {lt:.4g}")
        b.legend(fontsize=7)
    else:
        b.text(0.5, 0.5, "no Lambda in result.json", ha="center", transform=b.transAxes)
    b.set(xlabel=r"$\ln T$", ylabel=r"$\ln(n_0/n)$")
    b.set_title(r"(1): $-\Lambda\, d\ln T = d\ln(n_0/n)$; " + str(r.get("Lambda_status", "")),
                fontsize=8)
    return save_png(fig, root / "profiles.png")
