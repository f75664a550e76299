"""A tracer in a stratified elastic Enskog gas at rest: its measured profile against the
equilibrium of the Enskog-Lorentz equation the slab simulates (docs/FINDINGS.md F17).

    python -m tools.enskog_tracer_equilibrium [--phi 0.1] [--g 0.3] [--omega 2] [--M 1]
                                              [--contact0 0.5|consistent] [--length 10]

Walls at T = 1/2, gravity g along -z, no thermostat. At equilibrium the tracer's
collisions with the gas balance its weight and its density gradient:
d ln n0/dz = -M g/T - K (chi0 + c0 phi dchi0/dphi) d ln n/dz, K = 2^d phi ((1 + omega)/2)^d,
c0 the contact rule (granseg.dsmc.enskog_slab). The prediction is integrated over the
measured n(z) in the bulk (2 sigma12 from each wall); printed: the fitted ratio of the
measured ln(n0/n) to it (1 if the simulator realises that equilibrium).
"""
from __future__ import annotations

import argparse
import math
import sys

import numpy as np


def main(argv=None) -> int:
    from granseg import chain
    from granseg.dsmc import simulate
    from granseg.dsmc.enskog_slab import contact0_consistent, reduced_diameter

    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--phi", type=float, default=0.1)
    ap.add_argument("--g", type=float, default=0.3)
    ap.add_argument("--omega", type=float, default=2.0)
    ap.add_argument("--M", type=float, default=1.0)
    ap.add_argument("--contact0", default="0.5")
    ap.add_argument("--length", type=float, default=10.0)
    ap.add_argument("--seed", type=int, default=5)
    a = ap.parse_args(argv)
    c0 = a.contact0 if a.contact0 == "consistent" else float(a.contact0)
    L = a.length
    sc = {"name": "tracer_equilibrium",
          "system": {"d": 3, "phi": a.phi, "alpha": 1.0, "M": a.M, "omega": a.omega},
          "effects": {"dense": True, "thermostat": False}, "observables": {"gamma": True},
          "geometry": {"kind": "slab", "length": L, "cells": int(4 * L), "bulk_margin": 1.0,
                       "intruder_margin": 1.0},
          "walls": {"T_bottom": 0.5, "T_top": 0.5}, "field": {"g": a.g},
          "enskog": {"contact0": c0},
          "budget": {"particles": int(400 * L), "intruders": int(800 * L), "dt": 0.01,
                     "sample_every": 0.2, "equilibration": 40.0, "duration": 40.0,
                     "batches": 16, "seed": a.seed, "checkpoint_every": 1e9}}
    r = simulate(sc, progress=False)
    pr = r.profiles
    lam = 1.0 / (math.sqrt(2.0) * math.pi)
    z = pr["z"] * lam
    s12 = reduced_diameter(3, a.phi) * (1.0 + a.omega) / 2.0
    idx = np.flatnonzero((z > 2 * s12) & (z < L * lam - 2 * s12))
    T = float(np.mean(pr["T"][idx]))
    n = pr["n"][idx]
    y = np.log(pr["n0"][idx] / n)
    w = 1.0 / (pr["n0_err"][idx] ** 2 / pr["n0"][idx] ** 2 + pr["n_err"][idx] ** 2 / n ** 2)
    mod = chain.kernels(3)
    F = []
    for x in a.phi * 0.5 * (n[1:] + n[:-1]):
        _c, _dc, chi0, dchi0, _mu = mod.closures(float(x), a.omega)
        cc = contact0_consistent(3, float(x), a.omega) if c0 == "consistent" else c0
        F.append(2.0 ** 3 * x * ((1 + a.omega) / 2) ** 3 * (chi0 + cc * x * dchi0))
    dz = z[1] - z[0]
    pred = np.concatenate([[0.0], np.cumsum(-a.M * a.g / T * dz
                                            - (np.array(F) + 1.0) * np.diff(np.log(n)))])
    A = np.vstack([np.ones_like(pred), pred]).T * np.sqrt(w)[:, None]
    coef = np.linalg.lstsq(A, y * np.sqrt(w), rcond=None)[0]
    print(f"phi_bulk = {a.phi * n.mean():.4f}, T = {T:.4f}: predicted change of ln(n0/n) "
          f"across the bulk {pred[-1] - pred[0]:.4f}, measured/predicted = {coef[1]:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
