"""What accuracy costs in time at one state point: ``granseg cost``.

For one point (d, M, omega, phi, alpha, alpha0, g*) this measures

* the **theory** in every Sonine order ``granseg.chain.orders(d)`` offers: warm time per
  evaluation (one scalar call; one point of a vectorised call), cold time (a fresh
  interpreter: import, numba cache load or JIT, first call), and how far D0*, D*, D^T*
  and Lambda (4) lie from the highest order and D0* from the longest DSMC run;
* the **homogeneous DSMC** (gamma, D0*) on a ladder of budgets (particles x duration x
  time step): wall time, statistical error (one standard error), deviation from the
  longest run; the time-step bias (dt x 4, x 10) and the finite-N bias (fewer particles,
  same particles x duration) are separate rows, set against the reference rung of the same
  statistics, and never folded into an error bar.

The result is a table on stdout, ``cost_<scene>.csv`` and one log-log chart
``cost_<scene>.png`` (relative error against seconds, every method on it). DSMC rungs run
through ``granseg.dsmc.simulate`` with checkpoints under ``OUT/runs/<scene>/`` and a ledger
``OUT/runs/<scene>/ledger.json`` written after every rung, so an interrupted report
resumes and a repeated one (``--quick`` in particular) reuses what it has.
"""
from __future__ import annotations

import csv
import json
import math
import os
import subprocess
import sys
import time
import zlib
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from . import chain
from .campaigns.cost_ladder import rung_scene, slab_scene
from .coefficients import coefficients_and_lambda
from .dsmc.outputs import replace_atomic

#: Built-in scenes: the point where the Sonine orders differ most for D0* (dense, light
#: intruder) and the fig2 peak of Lambda (phi = 0, g* = 0, alpha = alpha0 = 0.7,
#: sigma0/sigma = 1.6, M = omega^3: docs/findings/F4.md).
SCENES: dict[str, dict[str, Any]] = {
    "sonine-gap": dict(d=3, M=0.125, omega=2.0, phi=0.2, alpha=0.5, alpha0=None, gstar=0.0),
    "fig2-peak": dict(d=3, M=1.6 ** 3, omega=1.6, phi=0.0, alpha=0.7, alpha0=0.7, gstar=0.0),
}
THEORY_FIELDS = ("D0_star", "D_star", "DT_star", "Lambda")
DT_REF = 2.5e-4  # the paper's time step (1/nu); docs/findings/F5.md


@dataclass(frozen=True)
class Rung:
    """One DSMC budget: gas particles (= intruders), MSD segments of production, dt."""

    role: str  # "stat" (the ladder), "dt" (time-step bias), "N" (finite-N bias)
    particles: int
    segments: int
    dt: float = DT_REF

    @property
    def key(self) -> str:
        return f"{self.role}_N{self.particles}_s{self.segments}_dt{self.dt:g}"


def ladder(quick: bool) -> list[Rung]:
    """The budgets: a x4-cost statistical ladder, and bias rungs (dt x 10, x 4; fewer
    particles for longer) at the statistics of one stat rung, which they are compared with."""
    stat = [Rung("stat", 1000, 4), Rung("stat", 2000, 8), Rung("stat", 4000, 16)]
    if quick:
        return stat + [Rung("dt", 2000, 8, 10 * DT_REF), Rung("N", 500, 32)]
    # the full report resolves biases of ~1 %: set against the longest rung's statistics
    return stat + [Rung("stat", 8000, 32), Rung("dt", 8000, 32, 10 * DT_REF),
                   Rung("dt", 8000, 32, 4 * DT_REF), Rung("N", 1000, 256)]


def rung_seed(rung: Rung) -> int:
    """A seed fixed by the rung itself, so the quick and full ladders share their common
    rungs (and their stored runs): the position in the full ladder, then the quick-only
    rungs; any other rung by a hash of its key."""
    canon = ladder(False) + [r for r in ladder(True) if r not in ladder(False)]
    if rung in canon:
        return 11 + canon.index(rung)
    return 100 + zlib.crc32(rung.key.encode()) % 100_000


def resolve_point(scene: str | None = None, **given: Any) -> tuple[str, dict[str, Any]]:
    """(name, point) from a built-in scene name or explicit parameters, validated by the
    theory's own checks (ValueError naming the parameter and its range)."""
    if scene is not None:
        if scene not in SCENES:
            raise ValueError(f"scene = {scene!r} is not a built-in cost scene; allowed: "
                             f"{', '.join(SCENES)} (or give --M --omega --phi --alpha)")
        name, point = scene, dict(SCENES[scene])
    else:
        missing = [k for k in ("M", "omega", "phi", "alpha") if given.get(k) is None]
        if missing:
            raise ValueError(f"give a scene ({', '.join(SCENES)}) or all of --M --omega --phi "
                             f"--alpha (missing: {', '.join('--' + m for m in missing)})")
        point = dict(d=int(given.get("d") or 3), M=float(given["M"]), omega=float(given["omega"]),
                     phi=float(given["phi"]), alpha=float(given["alpha"]),
                     alpha0=None if given.get("alpha0") is None else float(given["alpha0"]),
                     gstar=float(given.get("gstar") or 0.0))
        name = "point_" + "_".join(f"{k}{v:g}" for k, v in point.items() if v is not None)
    if not math.isfinite(point["gstar"]):
        raise ValueError("gstar must be finite for the cost report (Lambda at |g*| -> inf is a "
                         "limit, not a value to time)")
    chain.validate(point["d"], point["M"], point["omega"], point["phi"], point["alpha"],
                   point["alpha0"], point["gstar"], 1)
    return name, point


# ---------------------------------------------------------------------------- theory

def _best_time(fn: Callable[[], Any], calls: int, repeat: int = 5) -> float:
    """Best-of-`repeat` seconds per call over `calls` calls."""
    best = math.inf
    for _ in range(repeat):
        t = time.perf_counter()
        for _ in range(calls):
            fn()
        best = min(best, (time.perf_counter() - t) / calls)
    return best


_COLD = """
import time; t0 = time.perf_counter()
import granseg
granseg.coefficients_and_lambda(**{kw})
print(time.perf_counter() - t0)
"""


def cold_time(point: dict[str, Any], order: int) -> float:
    """Seconds from a fresh interpreter's ``import granseg`` to the first result (import,
    numba cache load or JIT, one call), measured inside a subprocess."""
    kw = {k: v for k, v in point.items()} | {"order": order}
    out = subprocess.run([sys.executable, "-c", _COLD.format(kw=repr(kw))], capture_output=True,
                         text=True, timeout=600, env=os.environ.copy())
    if out.returncode != 0:
        raise OSError(f"cold-start subprocess failed: {out.stderr.strip().splitlines()[-1:]}")
    return float(out.stdout.strip().splitlines()[-1])


def theory(point: dict[str, Any], vector_points: int = 20000) -> list[dict[str, Any]]:
    """One row per Sonine order: timings and the values of THEORY_FIELDS (and gamma)."""
    rows = []
    for order in chain.orders(point["d"]):
        kw = dict(point, order=order)
        c, lam = coefficients_and_lambda(**kw)
        warm = _best_time(lambda: coefficients_and_lambda(**kw), calls=200)
        vec = {k: (np.full(vector_points, v) if isinstance(v, float) and k != "gstar" else v)
               for k, v in kw.items()}
        per_point = _best_time(lambda: coefficients_and_lambda(**vec), calls=1, repeat=3) / vector_points
        rows.append(dict(order=order, warm_scalar_s=warm, warm_vector_s=per_point,
                         cold_s=cold_time(point, order), gamma=float(c.gamma),
                         D0_star=float(c.D0_star), D_star=float(c.D_star),
                         DT_star=float(c.DT_star), Lambda=float(lam)))
    top = rows[-1]
    for r in rows:
        for f in THEORY_FIELDS:
            r[f"dev_{f}"] = abs(r[f] - top[f]) / abs(top[f]) if top[f] else math.nan
    return rows


# ---------------------------------------------------------------------------- DSMC

class Ledger:
    """OUT/runs/<scene>/ledger.json: {rung key: {scene, seconds, result}}, rewritten
    atomically after every rung."""

    def __init__(self, root: Path) -> None:
        self.path = root / "ledger.json"
        self.data: dict[str, Any] = json.loads(self.path.read_text()) if self.path.exists() else {}

    def get(self, key: str, scene: dict[str, Any]) -> dict[str, Any] | None:
        entry = self.data.get(key)
        return entry if entry and entry.get("scene") == scene else None

    def put(self, key: str, entry: dict[str, Any]) -> None:
        self.data[key] = entry
        replace_atomic(self.path, json.dumps(self.data, indent=1, sort_keys=True))


def _blocks_done(ckpt: Path) -> int:
    if not ckpt.exists():
        return 0
    with np.load(ckpt, allow_pickle=False) as z:
        return int(z["block"])


def dsmc(point: dict[str, Any], name: str, rungs: list[Rung], root: Path,
         log: Callable[[str], None] = print) -> list[dict[str, Any]]:
    """Run (or reuse) every rung; one row per rung with its wall seconds and statistics.

    Seconds of a resumed rung are scaled from the blocks this process ran to the whole run.
    """
    from .dsmc import simulate
    from .dsmc.outputs import RunFiles
    from .dsmc.scene import load_scene

    root.mkdir(parents=True, exist_ok=True)
    ledger = Ledger(root)
    rows = []
    for rung in rungs:
        sc = load_scene(rung_scene(point, rung, name, seed=rung_seed(rung)))
        sd = sc.to_dict()
        entry = ledger.get(rung.key, sd)
        if entry is None:
            _warm_kernel(sc)
            files = RunFiles.for_scene(root, sc)
            done = _blocks_done(files.checkpoint)
            try:
                res = simulate(sc, out=root, resume=True, progress=False)
            except ValueError:  # a checkpoint of another scene under this rung's name
                files.checkpoint.unlink()
                done = 0
                res = simulate(sc, out=root, resume=False, progress=False)
            total = int(res.timeseries["t"].size)
            seconds = res.wall_time * total / max(1, total - done)
            entry = {"scene": sd, "seconds": seconds, "result": res.summary()}
            ledger.put(rung.key, entry)
            log(f"  ran {rung.key}: {seconds:.1f} s")
        r = entry["result"]
        rows.append(dict(asdict(rung), key=rung.key, duration=sd["budget"]["duration"],
                         seconds=entry["seconds"], gamma=r["gamma"], gamma_err=r["gamma_err"],
                         D0_star=r["D0_star"], D0_star_err=r["D0_star_err"]))
    return rows


_WARMED: set[str] = set()


def _warm_kernel(sc) -> None:
    """Compile (or load from numba's cache) the rung's kernel outside the timed run, by one
    block of the same scene without output: JIT is a one-off cost, not the rung's."""
    from .dsmc import simulate
    from .dsmc.homogeneous.spec import spec_for
    spec = repr(spec_for(sc))
    if spec not in _WARMED:
        simulate(sc, progress=False, max_blocks=1)
        _WARMED.add(spec)


def compare(rows: list[dict[str, Any]]) -> None:
    """Add deviations in place: stat rungs from the longest stat rung; bias rungs from the
    reference rung (with the combined error of the two, so a bias can be read in sigma)."""
    stat = [r for r in rows if r["role"] == "stat"]
    work = lambda r: r["particles"] * r["segments"]  # noqa: E731  (particles x duration)
    longest = max(stat, key=work)
    for r in rows:
        same = [s for s in stat if work(s) == work(r) and s["dt"] == DT_REF]
        base = longest if r["role"] == "stat" else (same[0] if same else longest)
        for q in ("gamma", "D0_star"):
            r[f"dev_{q}"] = r[q] - base[q]
            r[f"dev_{q}_err"] = (math.hypot(r[f"{q}_err"], base[f"{q}_err"])
                                 if r is not base else 0.0)


# ---------------------------------------------------------------------------- slab
#: The slab ladder for Lambda (phi = 0 only: the dilute slab): (gas particles = intruders,
#: production duration in 1/nu), x4 in production cost per rung, on the geometry and
#: equilibration of the fig2 slab runs (scenes: granseg.campaigns.cost_ladder).
SLAB_RUNGS = ((1500, 25.0), (3000, 50.0), (6000, 100.0))


def slab(point: dict[str, Any], name: str, root: Path, quick: bool,
         log: Callable[[str], None] = print) -> list[dict[str, Any]]:
    """Run (or reuse) the slab rungs for Lambda; one row per rung (empty where no slab applies)."""
    from .dsmc import simulate
    from .dsmc.scene import load_scene

    rungs = SLAB_RUNGS[:1] if quick else SLAB_RUNGS
    if slab_scene(point, *rungs[0], name) is None:
        log("  slab DSMC: not run (the slab measures Lambda at phi = 0, g* = 0, d = 3 only)")
        return []
    root.mkdir(parents=True, exist_ok=True)
    ledger = Ledger(root)
    rows = []
    for particles, duration in rungs:
        sc = load_scene(slab_scene(point, particles, duration, name))
        sd, key = sc.to_dict(), f"slab_N{particles}_t{duration:g}"
        entry = ledger.get(key, sd)
        if entry is None:
            simulate(sc, progress=False, max_blocks=1)  # JIT outside the timed run
            res = simulate(sc, out=root, resume=False, progress=False)
            entry = {"scene": sd, "seconds": res.wall_time, "result": res.summary()}
            ledger.put(key, entry)
            log(f"  ran {key}: {res.wall_time:.1f} s")
        r = entry["result"]
        rows.append(dict(particles=particles, duration=duration, seconds=entry["seconds"],
                         Lambda=r["Lambda"], Lambda_err=r["Lambda_err"], status=r["Lambda_status"]))
    return rows


# ---------------------------------------------------------------------------- report

def report(point: dict[str, Any], name: str, out: Path, quick: bool,
           log: Callable[[str], None] = print, rungs: list[Rung] | None = None) -> dict[str, Any]:
    """Measure theory and DSMC, write CSV and PNG, print the table; return everything.

    rungs: the DSMC budgets (default :func:`ladder`); bias rungs are compared with the
    stat rung of the same particles x segments at the reference dt.
    """
    out.mkdir(parents=True, exist_ok=True)
    log(f"granseg cost {name}: {point}")
    th = theory(point)
    rows = dsmc(point, name, rungs or ladder(quick), out / "runs" / name, log=log)
    compare(rows)
    best = max((r for r in rows if r["role"] == "stat"), key=lambda r: r["particles"] * r["segments"])
    for t in th:
        t["dsmc_dev_D0_star"] = (t["D0_star"] - best["D0_star"]) / best["D0_star"]
    slab_rows = slab(point, name, out / "runs" / name, quick, log=log)
    table = pareto(th, rows, best, slab_rows)
    csv_path = out / f"cost_{name}.csv"
    _write_csv(csv_path, table)
    png_path = out / f"cost_{name}.png"
    chart(table, png_path, name, point)
    log(format_table(table))
    log(f"{csv_path}\n{png_path}")
    return {"point": point, "theory": th, "dsmc": rows, "slab": slab_rows, "table": table,
            "csv": str(csv_path), "png": str(png_path)}


def pareto(th: list[dict[str, Any]], rows: list[dict[str, Any]], best: dict[str, Any],
           slab_rows: list[dict[str, Any]] = ()) -> list[dict[str, Any]]:
    """The Pareto table: (method, quantity, seconds, relative error, what the error is).

    Theory: error of D0* against the longest DSMC run (its bias, with the DSMC error as the
    floor of what can be resolved) and of Lambda against the highest order. DSMC: the
    statistical error; bias rungs: |deviation| from the reference rung. Slab DSMC: the
    statistical error of Lambda (relative to |Lambda|) and its deviation from the longest rung.
    """
    out = []
    for t in th:
        for timing in ("warm_scalar_s", "warm_vector_s", "cold_s"):
            lab = {"warm_scalar_s": "warm scalar", "warm_vector_s": "warm vector/pt",
                   "cold_s": "cold"}[timing]
            out.append(dict(method=f"Sonine {t['order']} ({lab})", quantity="D0*",
                            seconds=t[timing], value=t["D0_star"],
                            rel_error=abs(t["dsmc_dev_D0_star"]),
                            error_kind=f"theory vs longest DSMC (DSMC +- {best['D0_star_err'] / best['D0_star']:.1e})"))
            if t is not th[-1]:
                out.append(dict(method=f"Sonine {t['order']} ({lab})", quantity="Lambda",
                                seconds=t[timing], value=t["Lambda"], rel_error=t["dev_Lambda"],
                                error_kind=f"order {t['order']} vs order {th[-1]['order']}"))
    for r in rows:
        for q, lab in (("D0_star", "D0*"), ("gamma", "gamma")):
            tag = f"DSMC N={r['particles']} t={r['duration']:g} dt={r['dt']:g}"
            if r["role"] == "stat":
                out.append(dict(method=tag, quantity=lab, seconds=r["seconds"], value=r[q],
                                rel_error=r[f"{q}_err"] / abs(r[q]),
                                error_kind=f"stat. (dev. from longest {r[f'dev_{q}'] / abs(r[q]):+.1e})"))
            else:
                what = "time-step bias" if r["role"] == "dt" else "finite-N bias"
                out.append(dict(method=tag, quantity=lab, seconds=r["seconds"], value=r[q],
                                rel_error=abs(r[f"dev_{q}"]) / abs(r[q]),
                                error_kind=f"{what} {r[f'dev_{q}'] / abs(r[q]):+.1e} "
                                           f"+- {r[f'dev_{q}_err'] / abs(r[q]):.1e}"))
    if slab_rows:
        top = max(slab_rows, key=lambda r: r["particles"] * r["duration"])
        for r in slab_rows:
            out.append(dict(method=f"slab DSMC N={r['particles']} t={r['duration']:g}",
                            quantity="Lambda", seconds=r["seconds"], value=r["Lambda"],
                            rel_error=r["Lambda_err"] / abs(r["Lambda"]),
                            error_kind=f"stat. (dev. from longest {r['Lambda'] - top['Lambda']:+.1e}; "
                                       f"{r['status']})"))
    return out


def format_table(table: list[dict[str, Any]]) -> str:
    lines = [f"{'method':<38} {'qty':<7} {'seconds':>10} {'value':>12} {'rel.err':>9}  what"]
    for r in table:
        lines.append(f"{r['method']:<38} {r['quantity']:<7} {r['seconds']:>10.3g} "
                     f"{r['value']:>12.6g} {r['rel_error']:>9.2e}  {r['error_kind']}")
    return "\n".join(lines)


def _write_csv(path: Path, table: list[dict[str, Any]]) -> None:
    tmp = path.with_name(path.name + ".tmp")
    with tmp.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(table[0]))
        w.writeheader()
        w.writerows(table)
    os.replace(tmp, path)


def chart(table: list[dict[str, Any]], path: Path, name: str, point: dict[str, Any]) -> None:
    """Log-log relative error against seconds: theory orders (marker = timing: x warm vector
    per point, o warm scalar, s cold start; filled D0* against DSMC, open Lambda against the
    top order), DSMC statistical errors (lines) and DSMC biases (|deviation| +- its error)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(10.5, 5))  # the right third holds the legend
    timing_marker = {"warm vector/pt": "x", "warm scalar": "o", "cold": "s"}
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    seen: set[str] = set()

    def label(text: str) -> str | None:
        if text in seen:
            return None
        seen.add(text)
        return text

    stat: dict[str, list[tuple[float, float]]] = {}
    for r in table:
        x, y = r["seconds"], r["rel_error"]
        if not (y > 0 and math.isfinite(y)):
            continue
        m = r["method"]
        if m.startswith("Sonine"):
            order = int(m.split()[1])
            timing = m.split("(")[1].rstrip(")")
            c = colors[(order - 1) % len(colors)]
            if r["quantity"] == "D0*":
                ax.plot(x, y, timing_marker[timing], color=c, label=label(f"Sonine {order}: D0* vs DSMC"))
            else:
                ax.plot(x, y, timing_marker[timing], color=c, mfc="none",
                        label=label(f"Sonine {order}: Lambda vs top order"))
        elif r["error_kind"].startswith("stat"):
            stat.setdefault(r["quantity"], []).append((x, y))
        else:
            kind = r["error_kind"].split(" bias")[0]
            err = float(r["error_kind"].split("+-")[1])
            ax.errorbar(x, y, yerr=[[min(err, 0.9 * y)], [err]], fmt="^" if kind == "time-step" else "v",
                        color="0.35" if r["quantity"] == "D0*" else "0.65", capsize=2,
                        label=label(f"DSMC {r['quantity']}: {kind} bias"))
    for i, (q, pts) in enumerate(sorted(stat.items())):
        xs, ys = zip(*sorted(pts))
        ax.plot(xs, ys, "-D", ms=4, color=colors[(4 + i) % len(colors)], label=f"DSMC {q}: stat. error")
        ref = np.array([xs[0], xs[-1]])
        ax.plot(ref, ys[0] * np.sqrt(xs[0] / ref), "k:", lw=0.8,
                label=label(r"$\propto$ seconds$^{-1/2}$"))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("seconds (wall, this machine): x warm vectorised per point, o warm scalar, s cold")
    ax.set_ylabel("relative error")
    ax.set_title(f"{name}: d={point.get('d') or 3}, " + ", ".join(
        f"{k}={v:.4g}" for k, v in point.items() if v is not None and k != "d"), fontsize=9)
    # the legend beside the axes, off the markers
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    tmp = path.with_name(path.stem + ".tmp.png")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)


# ---------------------------------------------------------------------------- docs/COST.md

#: The opening of the Markdown report (``granseg cost SCENE --markdown PATH``): what the
#: tables measure. Each scene's section below it is replaced when that scene is rerun.
MARKDOWN_INTRO = """\
# What accuracy costs in time (`granseg cost`)

Written by `granseg cost SCENE --markdown docs/COST.md` (granseg/cost.py); do not edit by
hand: rerunning a scene replaces its section and its chart. Wall seconds on the machine and
under the load stated in each section, so read the ratios rather than the seconds.

For one state point (d, M = m0/m, ω = σ0/σ, φ, α, α0, g*) the report answers which method
reaches a given accuracy fastest. Theory, in every Sonine order `granseg.chain.orders(d)`
provides: warm time (one scalar call; one point of a vectorised call) and cold time (a
fresh interpreter's import, numba cache load and first call); its error is D0* against the
longest homogeneous DSMC rung and Λ against the highest order. Homogeneous DSMC (γ, D0*):
a ladder of budgets (particles × duration, ×4 in cost per rung) with the statistical error
(one standard error) and the deviation from the longest rung; the time-step bias (dt × 4,
× 10) and the finite-N bias (fewer particles run longer) are separate rows, each set against
the rung of the same statistics with the combined error, never folded into an error bar.
At φ = 0, g* = 0, d = 3 a ladder of dilute slab DSMC runs for Λ is added (statistical error
of Λ relative to |Λ|; the Enskog slab is not in the ladder). Built-in scenes: `sonine-gap`
(d, M, ω, φ, α) = (3, 1/8, 2, 0.2, 0.5), where the Sonine orders differ most for D0*, and
`fig2-peak` (φ = 0, g* = 0, α = α0 = 0.7, ω = 1.6, M = ω³), the peak of Λ in `fig2`.
DSMC rungs checkpoint under `OUT/runs/<scene>/` with a ledger: a repeated report reuses
its runs (the theory is timed again).
"""


def _markdown_markers(name: str) -> tuple[str, str]:
    return f"<!-- granseg cost: {name} -->", f"<!-- /granseg cost: {name} -->"


def markdown_section(rep: dict[str, Any], name: str) -> str:
    """One scene's section of docs/COST.md: when, where and under which load it was
    measured, the point, the chart and the table rows of :func:`pareto` (``rep["table"]``)."""
    import platform
    from datetime import datetime, timezone

    load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
    point = ", ".join(f"{k} = {v:g}" for k, v in rep["point"].items() if v is not None)
    lines = [f"## `{name}`", "",
             f"{point}. Measured {datetime.now(timezone.utc):%Y-%m-%d %H:%M} UTC on "
             f"{os.cpu_count()} cores ({platform.machine()}, NUMBA_NUM_THREADS = "
             f"{os.environ.get('NUMBA_NUM_THREADS', 'all')}), load average at the end "
             f"{load} (1, 5, 15 min).", "",
             f"![cost of accuracy at {name}](cost_{name}.png)", "",
             "| method | quantity | seconds | value | rel. error | what the error is |",
             "|---|---|---|---|---|---|"]
    for r in rep["table"]:
        lines.append(f"| {r['method']} | {r['quantity']} | {r['seconds']:.3g} | {r['value']:.6g} "
                     f"| {r['rel_error']:.2e} | {r['error_kind']} |")
    return "\n".join(lines) + "\n"


def write_markdown(rep: dict[str, Any], name: str, path: Path) -> Path:
    """Put one scene's section into the Markdown report at `path` (created with
    :data:`MARKDOWN_INTRO` if absent; the scene's earlier section replaced, other scenes
    kept) and copy its chart beside it; written atomically."""
    import shutil

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    begin, end = _markdown_markers(name)
    block = f"{begin}\n{markdown_section(rep, name)}{end}\n"
    text = path.read_text() if path.exists() else MARKDOWN_INTRO
    if begin in text and end in text:
        head, rest = text.split(begin, 1)
        text = head + block + rest.split(end, 1)[1].lstrip("\n")
    else:
        text = text.rstrip("\n") + "\n\n" + block
    png = path.parent / f"cost_{name}.png"
    if Path(rep["png"]).resolve() != png.resolve():
        shutil.copyfile(rep["png"], png)
    replace_atomic(path, text)
    return path
