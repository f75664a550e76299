"""What every figure shares: series, results, CSV output, Agg figures, missing-series notes."""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

#: Approximation names used in legends, CSV and the summary.
SONINE1_NO_DGAMMA = "first Sonine, d gamma/d phi = 0 [G08]"
SONINE1 = "first Sonine"
SONINE2 = "second Sonine"


@dataclass
class Series:
    """One plotted series: a theory line (yerr None) or DSMC symbols (yerr given)."""

    name: str
    x: np.ndarray
    y: np.ndarray
    yerr: np.ndarray | None = None
    panel: int = 0
    style: dict = field(default_factory=dict)


@dataclass
class FigureResult:
    """Outcome of one figure: files written, status ok|partial|failed, a key number."""

    name: str
    png: Path | None = None
    csv: Path | None = None
    status: str = "ok"
    key: str = ""
    missing: list[str] = field(default_factory=list)
    numbers: dict = field(default_factory=dict)
    seconds: float = 0.0


def agg_figure(ncols: int = 1, width: float = 5.2, height: float = 4.0):
    """A matplotlib figure on the Agg canvas (no display, no global pyplot state)."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width * ncols, height), dpi=150, layout="constrained")
    axes = [fig.add_subplot(1, ncols, i + 1) for i in range(ncols)]
    return fig, axes


def draw(ax, s: Series) -> None:
    """Plot one series: a line, or symbols with error bars."""
    if s.yerr is None:
        ax.plot(s.x, s.y, label=s.name, **s.style)
    else:
        ax.errorbar(s.x, s.y, yerr=s.yerr, label=s.name, linestyle="none", capsize=2, **s.style)


def note_missing(fig, missing: Sequence[str]) -> None:
    """Print the missing series under the axes, so the PNG says what it lacks."""
    if missing:
        fig.supxlabel("missing: " + "\n".join(missing), fontsize=6.5, color="0.3")


def save_png(fig, path: Path) -> Path:
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    fig.savefig(path)
    return path


def write_csv(path: Path, columns: Sequence[str], rows: Iterable[Sequence], header: Sequence[str]) -> Path:
    """CSV with '#' comment lines (figure, parameters, missing series) then a header row."""
    with open(path, "w", newline="") as fh:
        for line in header:
            fh.write(f"# {line}\n")
        w = csv.writer(fh)
        w.writerow(columns)
        for row in rows:
            w.writerow([_fmt(v) for v in row])
    return path


def series_rows(series: Iterable[Series], panel_names: Sequence[str] | None = None):
    """Rows (panel, series, x, y, yerr) of every point of every series."""
    for s in series:
        panel = panel_names[s.panel] if panel_names else s.panel
        err = s.yerr if s.yerr is not None else np.full(np.shape(s.x), np.nan)
        for x, y, e in zip(np.ravel(s.x), np.ravel(s.y), np.ravel(err)):
            yield (panel, s.name, x, y, e)


def _fmt(v):
    if isinstance(v, (float, np.floating)):
        return "" if math.isnan(v) else repr(float(v))
    return v


def finish(result: FigureResult, out: Path, fig, series: Sequence[Series], columns, header,
           rows=None) -> FigureResult:
    """Write PNG + CSV, set status partial when a series is missing."""
    out.mkdir(parents=True, exist_ok=True)
    result.png = save_png(fig, out / f"{result.name}.png")
    header = list(header) + [f"missing: {m}" for m in result.missing]
    result.csv = write_csv(out / f"{result.name}.csv", columns,
                           series_rows(series) if rows is None else rows, header)
    if result.missing:
        result.status = "partial"
    return result
