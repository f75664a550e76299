"""DSMC symbols for ``fign2``, ``mu2`` and ``mu15``, from the built-in scenes of granseg.dsmc.

granseg.dsmc is imported on first use (it compiles kernels). ``budget`` picks the
statistics: "fast" (the default, a few seconds per point; the whole ``reproduce`` in
minutes) or "paper" (the paper's dt = 2.5e-4/nu and 2e6 particles per species).
"""
from __future__ import annotations

import json
import math
import re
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


def points(scene: str, budget: str = "fast", progress=None) -> tuple[list[dict], str | None]:
    """(rows, why): DSMC points of built-in scene ``scene`` at ``budget``, one row (FIELDS)
    per point, and a note naming the DSMC series as missing when there are none (None here;
    a caller that skips the simulation, as the fast figure tests do, returns one).

    progress(done, total), if given, is called after every point.
    """
    from .. import dsmc as mod

    check_budget(budget)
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


def stored_points(omega: float = 2.0, phi: float = 0.2) -> tuple[list[dict], str]:
    """The stored long DSMC run granseg/data/dsmc_paper_points.json at (omega, phi), if any.

    Returns (rows, source); rows have FIELDS plus D0_ratio, D0_ratio_err (each at its own
    M's alpha = 1 point). Empty when the file is absent or is for another (omega, phi).
    """
    path = resources.files("granseg") / "data" / "dsmc_paper_points.json"
    if not path.is_file():
        return [], ""
    try:
        data = json.loads(path.read_text())
    except ValueError:
        return [], ""
    desc = str(data.get("description", ""))
    m = re.search(r"omega\s*=\s*([0-9.]+),\s*phi\s*=\s*([0-9.]+)", desc)
    rows = []
    for pt in data.get("points", []):
        w = _num(pt.get("omega", m.group(1) if m else None))
        ph = _num(pt.get("phi", m.group(2) if m else None))
        if not (math.isclose(w, omega) and math.isclose(ph, phi)):
            continue
        row = {k: _num(pt.get(k)) for k in FIELDS + ("D0_ratio", "D0_ratio_err")}
        row.update(omega=w, phi=ph)
        rows.append(row)
    return rows, "granseg/data/dsmc_paper_points.json"


def _num(v) -> float:
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan
