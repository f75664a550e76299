"""Bisection of the Enskog slab's elastic Fourier-flow conductivity (check 3 of
tests/test_enskog_slab.py; docs/findings/F16.md): the long check's run with one knob changed
at a time.

    python -m tools.enskog_fourier [--variants base,dilute,...] [--data DIR] [--runs DIR]
                                   [--list] [--workers K]

Scenes: granseg.campaigns.enskog_fourier (VARIANTS; "length_double" and
"phi02_length_double" are the slow test's runs now). Every run adds a row (variant, changes,
seed, cost, the bulk profiles) to granseg/data/enskog_fourier.json when it ends; a variant
whose scene is stored is not re-run.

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
Rows made before the campaign object hold ``cpu_s`` (the run's CPU seconds), later ones
``wall_time``.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np

from granseg.campaigns.enskog_fourier import DESCRIPTION, VARIANTS, scene
from granseg.dsmc.campaign import Campaign

ROOT = Path(__file__).resolve().parents[1]
LAM_REF = 1.0 / (math.sqrt(2.0) * math.pi)  # lambda_ref in the kernel's length unit
MARGINS = (3.0, 4.5, 6.0, 9.0)


def ratio_over(pr: dict[str, np.ndarray], phi_ref: float, cells: np.ndarray, dz: float,
               flux: str = "total") -> tuple[float, float]:
    """Measured over Enskog conductivity between the first and last of the given cells
    (as granseg.dsmc.slab.enskog.conductivity_ratio), with the error propagated from the two end cells'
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


def row(sc: dict[str, Any], res: Any) -> dict[str, Any]:
    """The stored row of one variant's run."""
    name = sc["name"].removeprefix("fourier_")
    return {"variant": name, "changes": VARIANTS[name], "seed": sc["budget"]["seed"],
            "wall_time": res.wall_time, **analyse(sc, res)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--variants", default="base,dilute,dt_half,cells_double,particles_half",
                    help="comma-separated names of VARIANTS")
    ap.add_argument("--data", default=str(ROOT / "granseg" / "data"))
    ap.add_argument("--runs", default="granseg-runs/enskog_fourier")
    ap.add_argument("--workers", type=int, default=1)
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
    Campaign("enskog_fourier", DESCRIPTION, [scene(n, **VARIANTS[n]) for n in names],
             row).run(a.data, a.runs, workers=a.workers, progress=True)  # rows in run order
    return 0


if __name__ == "__main__":
    sys.exit(main())
