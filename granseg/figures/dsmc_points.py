"""DSMC symbols for ``fign2``, ``mu2`` and ``mu15``, from the built-in scenes of granseg.dsmc.

granseg.dsmc is imported lazily and feature-detected: when it (or the scene) is absent the
figure draws its theory lines and says the DSMC series is missing. ``budget`` picks the
statistics: "fast" (the default, a few seconds per point; the whole ``reproduce`` in
minutes) or "paper" (the paper's dt = 2.5e-4/nu and 2e6 particles per species).
"""
from __future__ import annotations

import csv
import importlib
import math
from importlib import resources

#: Budget overrides (scene keys) per --budget choice; "fast" keeps each point to seconds.
BUDGETS = {
    # dt stays the paper's: at dt = 2.5e-3 D0 of M = 2 came out 2-3 % high (the NTC
    # collision-sampling error grows like nu_D* dt), so "fast" trims particles and time only.
    "fast": {"budget.particles": 10000, "budget.intruders": 10000, "budget.dt": 2.5e-4,
             "budget.equilibration": 5.0, "budget.duration": 30.0, "budget.batches": 6,
             "observables.subensembles": 6},
    "paper": {"budget.particles": 2_000_000, "budget.intruders": 2_000_000, "budget.dt": 2.5e-4},
}

#: Columns every DSMC point carries (NaN when the scene does not measure it).
FIELDS = ("M", "omega", "phi", "alpha", "alpha0", "gamma", "gamma_err", "D0_star", "D0_star_err")


def check_budget(budget: str) -> str:
    if budget not in BUDGETS:
        raise ValueError(f"budget = {budget!r} is not known; allowed: {', '.join(BUDGETS)}")
    return budget


def _dsmc():
    """The granseg.dsmc module, or a reason it cannot be used."""
    try:
        mod = importlib.import_module("granseg.dsmc")
    except ImportError as exc:
        return None, f"DSMC: granseg.dsmc not importable ({exc})"
    for name in ("simulate", "load_scene", "builtin_names"):
        if not hasattr(mod, name):
            return None, f"DSMC: granseg.dsmc has no {name}() yet"
    return mod, None


def points(scene: str, budget: str = "fast", progress=None) -> tuple[list[dict], str | None]:
    """DSMC points of built-in scene ``scene``: (rows, None), or ([], why they are missing).

    Each row has FIELDS. progress(done, total), if given, is called after every point.
    """
    check_budget(budget)
    mod, why = _dsmc()
    if mod is None:
        return [], why
    try:
        names = mod.builtin_names()
    except Exception as exc:  # a half-built package must not take the figure down
        return [], f"DSMC: cannot list built-in scenes ({exc})"
    if scene not in names:
        return [], f"DSMC: no built-in scene {scene!r} (built-ins: {', '.join(names) or 'none'})"
    sc = mod.load_scene(scene)
    pts = list(sc.points())
    rows = []
    for i, pt in enumerate(pts):
        res = mod.simulate(pt, overrides=BUDGETS[budget], progress=False)
        sy = pt.system()
        rows.append({**{k: float(sy[k]) for k in ("M", "omega", "phi", "alpha", "alpha0")},
                     **{k: float(getattr(res, k, math.nan)) for k in FIELDS[5:]}})
        if progress is not None:
            progress(i + 1, len(pts))
    return rows, None


def stored_points(scene: str) -> list[dict]:
    """Rows of granseg/data/dsmc_paper_points.csv for ``scene`` (empty if there is none)."""
    path = resources.files("granseg") / "data" / "dsmc_paper_points.csv"
    if not path.is_file():
        return []
    rows = []
    with path.open() as fh:
        reader = csv.DictReader(line for line in fh if not line.startswith("#"))
        for r in reader:
            if r.get("scene", r.get("figure")) != scene:
                continue
            rows.append({k: _num(r.get(k)) for k in FIELDS})
    return rows


def _num(v) -> float:
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan
