"""Bisection of the Enskog slab's elastic Fourier-flow conductivity (check 3 of
tests/test_enskog_slab.py; docs/FINDINGS.md F16): the long check's run with one knob changed
at a time.

    python -m tools.enskog_fourier [--variants base,dilute,...] [--out PATH] [--list]

Variants (VARIANTS; "base" is the former slow test's run at phi = 0.1: L = 20 lambda_ref,
60 cells, walls 1/0.25, 20 000 particles, dt = 0.02/nu, 8/nu + 200/nu, seed 41): the time
step, the cell size, the particles per cell, the slab length halved or doubled once, other
seeds, the dilute slab (Boltzmann collisions) in the same geometry with the same knobs and
with the wall temperature ratio halved (T_top = 0.5: the gradient halved at the same L), and
phi = 0.2. "length_double" and "phi02_length_double" are the slow test's runs now. Every
run appends a row (scene, seed, cost, the bulk profiles) to PATH (default
granseg/data/enskog_fourier.json) when it ends; a variant already there is not re-run
(resumable by variant). Findings: docs/FINDINGS.md F16.

Each row holds, over the run's bulk (bulk_margin = 3 wall-cell mean free paths):
* ``ratio``: measured over Enskog conductivity at the local phi(z), chi(z)
  (SlabResult.kappa_enskog_ratio; dilute: kappa'/kappa_CE, kappa_CE = 1.0252 x first
  Sonine), error from the batch jackknife;
* ``kinetic_ratio``, ``collisional_ratio``: the same with the cells' kinetic flux
  (q_snapshot) against the kinetic part K (1 + 3/5 y)/chi of kappa_E, and the rest
  (q_planes - q_snapshot) against the collisional parts;
* ``thirds``: the ratio over the hot, middle and cold third of the bulk (the reduced gradient
  lambda |d ln T/dz| grows towards the hot wall; a Knudsen layer shows at both ends);
* ``margins``: the ratio with the bulk cut 3, 4.5, 6 and 9 wall-cell mean free paths from
  the walls. Sub-range errors are propagated from the cells' temperature errors (the flux's
  own error is common to all and small);
* ``snapshot_timing_offset``: the predicted (q_snapshot - q_crossing)/q_planes =
  -(5/4) dt d(n T^2)/dz / q_planes of a kinetic flux sampled after the free flight rather
  than during it, and the kinetic and collisional ratios with q_snapshot corrected by it
  (``*_timed``; rows made before this field was added lack it).
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

LAM_REF = 1.0 / (math.sqrt(2.0) * math.pi)  # lambda_ref in the kernel's length unit
#: The long check's run (tests/test_enskog_slab.py, test_fourier_flow_conductivity_long).
BASE = {"phi": 0.1, "length": 20.0, "cells": 60, "particles": 20000, "dt": 0.02,
        "equilibration": 8.0, "duration": 200.0, "seed": 41, "dense": True, "T_top": 0.25}
#: name -> changes to BASE
VARIANTS: dict[str, dict[str, Any]] = {
    "base": {},
    "dilute": {"phi": 0.0, "dense": False},
    "dt_half": {"dt": 0.01},
    "cells_double": {"cells": 120},
    "particles_half": {"particles": 10000, "duration": 400.0},
    "length_double": {"length": 40.0, "cells": 120, "particles": 40000, "equilibration": 30.0},
    "dilute_length_double": {"phi": 0.0, "dense": False, "length": 40.0, "cells": 120,
                             "particles": 40000, "equilibration": 30.0},
    "base_seed42": {"seed": 42},
    "base_seed43": {"seed": 43},
    "dilute_long": {"phi": 0.0, "dense": False, "duration": 2000.0, "seed": 42},
    "length_double_long": {"length": 40.0, "cells": 120, "particles": 40000,
                           "equilibration": 30.0, "duration": 800.0, "seed": 42},
    "dilute_cells_double_long": {"phi": 0.0, "dense": False, "cells": 120, "duration": 2000.0,
                                 "seed": 42},
    "dilute_dt_half_long": {"phi": 0.0, "dense": False, "dt": 0.01, "duration": 2000.0,
                            "seed": 42},
    "dilute_gradient_half_long": {"phi": 0.0, "dense": False, "T_top": 0.5, "duration": 2000.0,
                                  "seed": 42},
    "dilute_length_double_long": {"phi": 0.0, "dense": False, "length": 40.0, "cells": 120,
                                  "particles": 40000, "equilibration": 30.0,
                                  "duration": 1000.0, "seed": 42},
    "dilute_long_seed43": {"phi": 0.0, "dense": False, "duration": 2000.0, "seed": 43},
    "dilute_dt_half_long_seed43": {"phi": 0.0, "dense": False, "dt": 0.01, "duration": 2000.0,
                                   "seed": 43},
    "dt_half_long": {"dt": 0.01, "duration": 800.0, "seed": 42},
    "phi02": {"phi": 0.2, "dt": 0.015},
    "phi02_length_double": {"phi": 0.2, "dt": 0.015, "length": 40.0, "cells": 120,
                            "particles": 40000, "equilibration": 30.0},
}
DEFAULT_OUT = Path(__file__).resolve().parents[1] / "granseg" / "data" / "enskog_fourier.json"
MARGINS = (3.0, 4.5, 6.0, 9.0)


def scene(name: str, **kw: Any) -> dict[str, Any]:
    """The Fourier-flow slab of check 3 with BASE changed by kw."""
    p = {**BASE, **kw}
    return {"name": f"fourier_{name}", "system": {"d": 3, "phi": p["phi"], "alpha": 1.0},
            "effects": {"dense": p["dense"], "thermostat": False},
            "observables": {"gamma": False},
            "geometry": {"kind": "slab", "length": p["length"], "cells": p["cells"],
                         "bulk_margin": 3.0},
            "walls": {"T_bottom": 1.0, "T_top": p["T_top"]},
            "budget": {"particles": p["particles"], "intruders": 0, "dt": p["dt"],
                       "sample_every": 0.2, "equilibration": p["equilibration"],
                       "duration": p["duration"], "batches": 16, "seed": p["seed"],
                       "checkpoint_every": 1e9}}


def ratio_over(pr: dict[str, np.ndarray], phi_ref: float, cells: np.ndarray, dz: float,
               flux: str = "total") -> tuple[float, float]:
    """Measured over Enskog conductivity between the first and last of the given cells
    (as enskog_slab.conductivity_ratio), with the error propagated from the two end cells'
    temperatures; flux "total" (planes), "kinetic" (q_snapshot against the kinetic part) or
    "collisional" (the difference against the collisional parts)."""
    from granseg.gas_transport import enskog_conductivity_parts

    n, T, Te = pr["n"][cells], pr["T"][cells], pr["T_err"][cells]
    kin, coll = enskog_conductivity_parts(phi_ref * 0.5 * (n[1:] + n[:-1]))
    kap = {"total": kin + coll, "kinetic": kin, "collisional": coll}[flux]
    planes = cells[:-1] + 1  # the planes between the cells
    qp = float(pr["q_planes"][planes].mean())
    qs = float(pr["q_snapshot"][cells].mean())
    q = {"total": qp, "kinetic": qs, "collisional": qp - qs}[flux]
    drive = float(np.sum(kap * (2.0 / 3.0) * np.diff(T ** 1.5)))
    r = -q * (cells[-1] - cells[0]) * dz / drive
    # d drive / d T at the two ends: the local conductivity times sqrt(T)
    e = math.hypot(kap[0] * math.sqrt(T[0]) * Te[0], kap[-1] * math.sqrt(T[-1]) * Te[-1])
    return float(r), float(abs(r) * e / abs(drive))


def analyse(sc: dict[str, Any], res: Any) -> dict[str, Any]:
    """The row of one run (module docstring)."""
    from granseg.gas_transport import enskog_conductivity

    pr = res.profiles
    phi = sc["system"]["phi"]
    L = sc["geometry"]["length"]
    dz = L * LAM_REF / sc["geometry"]["cells"]
    z, lam = pr["z"], pr["lambda"]  # in lambda_ref

    def cells_within(margin: float) -> np.ndarray:
        return np.flatnonzero((z >= margin * lam[0]) & (z <= L - margin * lam[-1]))

    bulk = cells_within(3.0)
    # the cells' kinetic flux is sampled after the free flight, the plane crossings during
    # it: for a flight of dt, q_snapshot - q_crossing = -(dt/2) d/dz int v^2/2 v_z^2 f
    # = -(5/4) dt d(n T^2)/dz (local Maxwellian); this is that offset over q_planes
    zc = z[bulk] * LAM_REF
    slope = float(np.polynomial.polynomial.polyfit(zc - zc.mean(),
                                                   (pr["n"] * pr["T"] ** 2)[bulk], 1)[1])
    timing = -1.25 * sc["budget"]["dt"] * slope / res.q_planes
    if phi > 0:
        ratio, err = res.kappa_enskog_ratio, res.kappa_enskog_ratio_err
    else:
        ce = float(enskog_conductivity(np.array([0.0]))[0])  # kappa_CE: the dilute limit
        ratio, err = res.kappa / ce, res.kappa_err / ce
    thirds = np.array_split(bulk, 3)
    kin = ratio_over(pr, phi, bulk, dz, "kinetic")[0]
    coll = ratio_over(pr, phi, bulk, dz, "collisional")[0] if phi > 0 else math.nan
    return {
        "ratio": ratio, "ratio_err": err,
        "ratio_propagated_err": ratio_over(pr, phi, bulk, dz)[1],
        "kinetic_ratio": kin,
        "collisional_ratio": coll if phi > 0 else None,
        "snapshot_timing_offset": timing,
        "kinetic_ratio_timed": kin * (1.0 - timing * res.q_planes / res.q_snapshot),
        "collisional_ratio_timed": coll * (1.0 + timing * res.q_planes
                                           / (res.q_planes - res.q_snapshot)) if phi > 0 else None,
        "q_snapshot_over_planes": res.q_snapshot / res.q_planes,
        "q_snapshot_over_planes_err": math.hypot(res.q_snapshot_err, res.q_planes_err) / res.q_planes,
        "q_walls_over_planes": [res.q_wall_bottom / res.q_planes, res.q_wall_top / res.q_planes],
        "thirds": [ratio_over(pr, phi, np.arange(t[0], t[-1] + 1), dz) for t in thirds],
        "thirds_z": [[float(z[t[0]]), float(z[t[-1]])] for t in thirds],
        "margins": {str(m): ratio_over(pr, phi, cells_within(m), dz) for m in MARGINS
                    if cells_within(m).size >= 4},
        "phi_bulk": res.phi_bulk, "bulk": list(res.bulk), "lambda_grad_max": res.lambda_grad_max,
        "collisions": res.collisions, "exceedances": res.exceedances,
        "acceptance": res.acceptance,
        "profiles": {k: [float(x) for x in pr[k]] for k in ("z", "n", "T", "T_err", "q_snapshot")}
        | {"q_planes": [float(x) for x in pr["q_planes"]]},
    }


def _load(path: Path) -> dict[str, Any]:
    return json.loads(path.read_text()) if path.exists() else {"rows": []}


def main(argv: list[str] | None = None) -> int:
    from granseg.dsmc import simulate

    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--variants", default="base,dilute,dt_half,cells_double,particles_half",
                    help="comma-separated names of VARIANTS")
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    ap.add_argument("--list", action="store_true", help="print the variants and exit")
    a = ap.parse_args(argv)
    if a.list:
        for k, v in VARIANTS.items():
            print(k, v)
        return 0
    names = [v for v in a.variants.split(",") if v]
    bad = [v for v in names if v not in VARIANTS]
    if bad:
        print(f"granseg: error: --variants: unknown {bad}; allowed {sorted(VARIANTS)}",
              file=sys.stderr)
        return 2
    store = _load(a.out)
    done = {r["variant"] for r in store["rows"]}
    for name in names:
        if name in done:
            print(f"{name}: stored, skipped", flush=True)
            continue
        sc = scene(name, **VARIANTS[name])
        t0 = time.process_time()
        res = simulate(sc, progress=False)
        row = {"variant": name, "changes": VARIANTS[name], "scene": sc,
               "seed": sc["budget"]["seed"], "cpu_s": time.process_time() - t0,
               **analyse(sc, res)}
        store["rows"].append(row)
        a.out.parent.mkdir(parents=True, exist_ok=True)
        a.out.write_text(json.dumps(store, indent=1, default=float) + "\n")
        print(f"{name}: ratio {row['ratio']:.4f} +- {row['ratio_err']:.4f}, kinetic "
              f"{row['kinetic_ratio']:.4f}, thirds "
              + ", ".join(f"{r:.4f}+-{e:.4f}" for r, e in row["thirds"])
              + f", cpu {row['cpu_s']:.0f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
