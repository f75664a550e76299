"""A tracer in a stratified elastic gas at rest: its measured profile against the
equilibrium of the Enskog-Lorentz equation the slab simulates (docs/findings/F17.md).

    python -m tools.enskog_tracer_equilibrium [--phi 0.1] [--g 0.3] [--omega 2] [--M 1]
        [--contact0 0.5|consistent] [--length 10] [--dilute] [--dt 0.01]
        [--cells-per-lambda 4] [--equilibration 40] [--duration 40] [--seed 5]
        [--periodic] [--replicas K]

Walls at T = 1/2, gravity g along -z, no thermostat. At equilibrium the tracer's
collisions with the gas balance its weight and its density gradient:
d ln n0/dz = -M g/T - K (chi0 + c0 phi dchi0/dphi) d ln n/dz, K = 2^d phi ((1 + omega)/2)^d,
c0 the contact rule (granseg.dsmc.slab.enskog: "consistent" runs the revised equation, c0 =
c*(phi) of each cell); K = 0 in the dilute slab (--dilute).
Printed, over the bulk (2 sigma12 from each wall):

* theory ratio: the fitted ratio of the measured ln(n0/n) to that prediction integrated
  over the measured n(z) (1 if the simulator realises the equilibrium);
* for omega = 1 the closure-free ratio: the fitted slope of ln(n0/n) over -(M - 1) g/T
  (same size, same excess chemical potential: n0/n ~ exp(-(M - 1) g z/T) whatever the
  equation of state; the two ratios differ where the gas's own stratification differs from
  the closures' equation of state, see the gas ratio);
* gas ratio: the fitted slope of the measured ln n against the closures' hydrostatic
  prediction d ln n/dz = -g/(T (1 + K1 (chi + phi dchi/dphi / 2))), K1 = 2^d phi
  (d(p/nT)/dn, the isothermal compressibility of the equation of state of (7.2));
* T0/T, the tracer's temperature ratio in the bulk (1 at equilibrium): the ratio of the
  cells' plain means and (``T0_over_T_weighted``) of their tracer-weighted means.

With ``--g 0`` (walls at one temperature, no gravity) or ``--periodic`` (no walls, no
gravity) only T and T0/T are printed: they separate what the walls, gravity and the
collisions do to T0/T.
"""
from __future__ import annotations

import argparse
import math
import sys
from typing import Any

import numpy as np


def scene(phi: float = 0.1, g: float = 0.3, omega: float = 2.0, M: float = 1.0,
          contact0: Any = 0.5, length: float = 10.0, dilute: bool = False, dt: float = 0.01,
          cells_per_lambda: float = 4.0, equilibration: float = 40.0,
          duration: float = 40.0, seed: int = 5, periodic: bool = False) -> dict[str, Any]:
    """The tracer-equilibrium slab: elastic gas and tracer between walls at T = 1/2 under
    gravity g, 400 gas particles and 800 tracers per lambda_ref of length (periodic: the
    same box with z periodic, no walls and no gravity)."""
    L = length
    sc = {"name": "tracer_equilibrium",
            "system": {"d": 3, "phi": phi, "alpha": 1.0, "M": M, "omega": omega},
            "effects": {"dense": not dilute, "thermostat": False},
            "observables": {"gamma": True},
            "geometry": {"kind": "slab", "length": L, "cells": int(round(cells_per_lambda * L)),
                         "bulk_margin": 1.0, "intruder_margin": 1.0},
            "walls": {"T_bottom": 0.5, "T_top": 0.5}, "field": {"g": g},
            # "consistent": the revised equation (c* of each cell's phi); a number: fixed
            "enskog": {"equation": "revised"} if contact0 == "consistent"
            else {"contact0": contact0},
            "budget": {"particles": int(400 * L), "intruders": int(800 * L), "dt": dt,
                       "sample_every": 0.2, "equilibration": equilibration,
                       "duration": duration, "batches": 16, "seed": seed,
                       "checkpoint_every": 1e9}}
    if dilute:  # the enskog table belongs to the dense slab only
        del sc["enskog"]
    if periodic:
        sc["geometry"]["kind"] = "periodic"
        sc["field"]["g"] = 0.0
        del sc["walls"]
    return sc


def _slope_ratio(x: np.ndarray, y: np.ndarray, w: np.ndarray) -> float:
    """Weighted least-squares coefficient b of y = a + b x."""
    return _slope(x, y, w)[0]


def _slope(x: np.ndarray, y: np.ndarray, w: np.ndarray) -> tuple[float, float]:
    """Weighted least-squares slope of y = a + b x and its standard error (weights w =
    1/variance of each y; the cells taken as independent)."""
    A = np.vstack([np.ones_like(x), x]).T * np.sqrt(w)[:, None]
    cov = np.linalg.inv(A.T @ A)
    return float((cov @ A.T @ (y * np.sqrt(w)))[1]), float(math.sqrt(cov[1, 1]))


def analyse(sc: dict[str, Any], pr: dict[str, np.ndarray]) -> dict[str, float]:
    """The ratios of the module docstring from a run's profiles."""
    from granseg import chain
    from granseg.dsmc.slab.enskog import contact0_consistent
    from granseg.dsmc.units import reduced_diameter

    sy = sc["system"]
    phi, om, M, g = sy["phi"], sy["omega"], sy["M"], sc["field"]["g"]
    dense = sc["effects"]["dense"]
    c0 = sc.get("enskog", {}).get("contact0", "consistent")
    L = sc["geometry"]["length"]
    lam = 1.0 / (math.sqrt(2.0) * math.pi)
    z = pr["z"] * lam  # the kernel's length unit
    s12 = reduced_diameter(3, phi) * (1.0 + om) / 2.0 if dense else 0.0
    idx = np.flatnonzero((z > 2 * s12) & (z < L * lam - 2 * s12)) if dense else \
        np.arange(len(z))
    T = float(np.mean(pr["T"][idx]))
    # T0/T of the cells' means (as printed since F17) and of the tracer-weighted means
    ratios = {"T0_over_T": float(np.mean(pr["T0"][idx]) / T),
              "T0_over_T_weighted": float(np.sum(pr["n0"][idx] * pr["T0"][idx])
                                          / np.sum(pr["n0"][idx] * pr["T"][idx]))}
    if g == 0.0:  # no stratification: only the temperatures mean anything
        return {"T": T, **ratios}
    n = pr["n"][idx]
    zb = z[idx]
    y = np.log(pr["n0"][idx] / n)
    w = 1.0 / (pr["n0_err"][idx] ** 2 / pr["n0"][idx] ** 2 + pr["n_err"][idx] ** 2 / n ** 2)
    wn = n ** 2 / pr["n_err"][idx] ** 2
    mod = chain.kernels(3)

    def couplings(nn: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        F, G = [], []
        for x in phi * 0.5 * (nn[1:] + nn[:-1]):
            if not dense:
                F.append(0.0)
                G.append(0.0)
                continue
            chi, dchi, chi0, dchi0, _mu = mod.closures(float(x), om)
            cc = contact0_consistent(3, float(x), om) if c0 == "consistent" else c0
            F.append(2.0 ** 3 * x * ((1 + om) / 2) ** 3 * (chi0 + cc * x * dchi0))
            G.append(2.0 ** 3 * x * (chi + 0.5 * x * dchi))
        return np.array(F), np.array(G)

    def predicted(nn: np.ndarray) -> np.ndarray:
        F, _G = couplings(nn)
        return np.concatenate([[0.0], np.cumsum(-M * g / T * dz
                                                - (F + 1.0) * np.diff(np.log(nn)))])

    dz = zb[1] - zb[0]
    F, G = couplings(n)
    pred = predicted(n)
    # the same with ln n smoothed by a weighted cubic: the cells' noise in n, multiplied by
    # (1 + F) in pred, would otherwise dilute the fitted ratio towards 0 (errors in x)
    cub = np.polynomial.polynomial.Polynomial.fit(zb, np.log(n), 3, w=np.sqrt(wn))
    pred_s = predicted(np.exp(cub(zb)))
    gas = np.concatenate([[0.0], np.cumsum(-g / T * dz / (1.0 + G))])
    out = {"phi_bulk": float(phi * n.mean()), "T": T, **ratios,
           "predicted_change": float(pred[-1] - pred[0]),
           "theory_ratio": _slope_ratio(pred, y, w),
           "theory_ratio_smooth_n": _slope_ratio(pred_s, y, w),
           "gas_ratio": _slope_ratio(gas, np.log(n), wn)}
    if om == 1.0 and M != 1.0:
        b, e = _slope(zb, y, w)
        out["closure_free_ratio"] = b / (-(M - 1.0) * g / T)
        out["closure_free_err"] = e / ((M - 1.0) * g / T)
    if om == 1.0 and M == 1.0:  # the tracer is the gas: ln(n0/n) flat
        out["identical_slope"], out["identical_slope_err"] = _slope(zb, y, w)
        out["gas_slope"] = _slope_ratio(zb, np.log(n), wn)
    return out


def main(argv=None) -> int:
    from granseg.dsmc import simulate

    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--phi", type=float, default=0.1)
    ap.add_argument("--g", type=float, default=0.3)
    ap.add_argument("--omega", type=float, default=2.0)
    ap.add_argument("--M", type=float, default=1.0)
    ap.add_argument("--contact0", default="0.5")
    ap.add_argument("--length", type=float, default=10.0)
    ap.add_argument("--dilute", action="store_true", help="no Enskog collisions (Boltzmann)")
    ap.add_argument("--dt", type=float, default=0.01)
    ap.add_argument("--cells-per-lambda", type=float, default=4.0)
    ap.add_argument("--equilibration", type=float, default=40.0)
    ap.add_argument("--duration", type=float, default=40.0)
    ap.add_argument("--seed", type=int, default=5)
    ap.add_argument("--periodic", action="store_true",
                    help="z periodic: no walls, no gravity (T0/T of the collisions alone)")
    ap.add_argument("--replicas", type=int, default=1,
                    help="independent runs (seeds seed, seed+1, ...): mean +- their scatter")
    a = ap.parse_args(argv)
    c0 = a.contact0 if a.contact0 == "consistent" else float(a.contact0)
    rows = []
    for k in range(a.replicas):
        sc = scene(a.phi, a.g, a.omega, a.M, c0, a.length, a.dilute, a.dt,
                   a.cells_per_lambda, a.equilibration, a.duration, a.seed + k, a.periodic)
        rows.append(analyse(sc, simulate(sc, progress=False).profiles))
        print(f"seed {a.seed + k}: " + " ".join(f"{q} = {v:.4f}" for q, v in rows[-1].items()),
              flush=True)
    if a.replicas > 1:
        # the replicas' scatter, not the cells' (the profile's slow modes correlate them)
        for q in rows[0]:
            v = np.array([r[q] for r in rows])
            print(f"{q}: {v.mean():.4f} +- {v.std(ddof=1) / math.sqrt(len(v)):.4f} "
                  f"(scatter {v.std(ddof=1):.4f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
