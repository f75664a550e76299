"""Do the DSMC error bars mean what they say? ``python -m tools.dsmc_coverage [--replicas R]``.

Runs R independent seeds of a short homogeneous DSMC run at two state points, plus one long
run per point (the reference mean at the same N and dt), and reports for gamma and D0*:
the fraction of replicas whose +-1 sigma interval covers the reference, and the replicas'
chi^2/dof about their own mean. Each run's time series is stored (``--out``, default
``./granseg-runs/coverage``) and reused, so the tool resumes and re-analyses for free.
The short runs record many sub-ensembles (48), so that the estimator with K = 6, 8, ...
sub-ensembles can be evaluated from the same runs (sub-ensembles are intruder index mod K,
and 48 is divisible by every K evaluated).
"""
from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np

#: (label, system) of the two state points: d = 3, omega = 2, phi = 0.2.
POINTS = {
    "M2_a0.5": {"d": 3, "M": 2.0, "omega": 2.0, "phi": 0.2, "alpha": 0.5},
    "M0.125_a0.5": {"d": 3, "M": 0.125, "omega": 2.0, "phi": 0.2, "alpha": 0.5},
}
K_RECORD = 48


def scene(system: dict, particles: int, duration: float, seed: int, K: int = K_RECORD,
          segment: float = 4.0, fit_from: float = 1.5) -> dict:
    """A short homogeneous run (the fast budget's dt) as a scene dict."""
    return {"name": "coverage", "system": dict(system),
            "observables": {"gamma": True, "D0": True, "cooling_rate": False, "a2": False,
                            "msd_segment": segment, "msd_fit_from": fit_from,
                            "subensembles": K},
            "budget": {"particles": particles, "intruders": particles, "dt": 2.5e-4,
                       "sample_every": 0.25, "equilibration": 5.0, "duration": duration,
                       "seed": seed, "batches": 6}}


def run_stored(sc: dict, path: Path):
    """Run ``sc`` unless ``path`` (npz of its Result's series) exists; return (series, wall)."""
    from granseg.dsmc import simulate
    from granseg.dsmc.scene import load_scene
    if path.exists():
        z = np.load(path, allow_pickle=False)
        if json.loads(str(z["_scene"])) == load_scene(sc).to_dict():
            return {k: z[k] for k in z.files if not k.startswith("_")}, float(z["_wall"])
    res = simulate(sc, progress=False)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp.npz")
    np.savez(tmp, _scene=json.dumps(res.scene), _wall=res.wall_time, **res.timeseries)
    tmp.replace(path)
    return res.timeseries, res.wall_time


#: The estimators compared: (label, batches for gamma, sub-ensembles for D0*). "before" is
#: the fast budget's (6 batches, 6 sub-ensembles) with the batch count taken as given.
ESTIMATORS = (("before", 6, 6, False), ("after", 6, 16, True))


def estimate(ts: dict, sc: dict, batches: int, K: int, floor: bool) -> dict[str, tuple[float, float]]:
    """gamma and D0* of one stored run with a given batch count and sub-ensemble count
    (K divides the recorded sub-ensembles: groups k mod K are merged)."""
    from granseg.dsmc.scene import load_scene
    from granseg.dsmc.homogeneous.analysis import d0_star
    from granseg.dsmc.homogeneous.setup import setup
    from granseg.dsmc.statistics import batch_mean, batch_ratio, production_batches
    scn = load_scene(sc)
    su = setup(scn)
    ne = su.n_equil
    T, T0, msd = ts["T"][ne:], ts["T0"][ne:], ts["msd"][ne:]
    nb = production_batches(batches, T.size, su.sample_every) if floor else batches
    kr = msd.shape[1]
    msd = msd.reshape(msd.shape[0], kr // K, K).mean(axis=1)
    T_err = batch_mean(T, nb)[1]
    d0 = d0_star(msd, T, su.M, su.d, su.sample_every, su.blocks_per_segment,
                 scn["observables"]["msd_fit_from"], T_err)
    return {"gamma": batch_ratio(T0, T, nb), "D0_star": d0[:2]}


def coverage_report(reps: list[dict], scenes: list[dict], long_ts: dict, long_sc: dict) -> dict:
    """Coverage and chi^2/dof of gamma and D0* for each estimator of ESTIMATORS, against the
    long run (evaluated with the final estimator and its own 8 sub-ensembles)."""
    from granseg.dsmc.statistics import replica_consistency
    ref = estimate(long_ts, long_sc, 10, 8, True)
    out = {"reference": {q: list(v) for q, v in ref.items()}}
    for label, nb, K, floor in ESTIMATORS:
        est = [estimate(ts, sc, nb, K, floor) for ts, sc in zip(reps, scenes)]
        out[label] = {q: replica_consistency([e[q][0] for e in est], [e[q][1] for e in est],
                                             ref[q][0]) for q in ("gamma", "D0_star")}
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--replicas", type=int, default=30)
    ap.add_argument("--particles", type=int, default=4000)
    ap.add_argument("--duration", type=float, default=20.0)
    ap.add_argument("--long-factor", type=int, default=20, help="long run = factor x duration")
    ap.add_argument("--out", default="granseg-runs/coverage")
    args = ap.parse_args(argv)
    out = Path(args.out)
    for label, system in POINTS.items():
        base = f"{label}_N{args.particles}_t{args.duration:g}"
        scenes = [scene(system, args.particles, args.duration, 1000 + i)
                  for i in range(args.replicas)]
        reps = [run_stored(sc, out / base / f"seed{1000 + i}.npz")[0]
                for i, sc in enumerate(scenes)]
        long_sc = scene(system, args.particles, args.duration * args.long_factor, 7, K=8)
        long_ts, _ = run_stored(long_sc, out / base / "long.npz")
        rep = coverage_report(reps, scenes, long_ts, long_sc)
        print(f"{label} (N = {args.particles}, {args.duration:g}/nu, {args.replicas} seeds; "
              f"reference: {args.long_factor}x longer run)")
        for est in ("before", "after"):
            for q in ("gamma", "D0_star"):
                r = rep[est][q]
                print(f"  {est:>6} {q:>8}: coverage {r['coverage']:.2f}  chi2/dof "
                      f"{r['chi2_dof']:.2f}  sd/rms(err) {r['scatter_ratio']:.2f}  "
                      f"mean {r['mean']:.6g}  reference {r['reference']:.6g}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
