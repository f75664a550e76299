"""Long runs of the slab DSMC's checks 3, 5 and 6 (scenes: granseg.dsmc.slab_checks).

    python -m tools.slab_checks [--budget long|fast] [--runs DIR] [--data DIR] [--only 3,5,6]

Check 3: the elastic light tracer from two starting profiles on either side of the answer,
Lambda_start = 0 and 2 Lambda[6]; both must end at the same Lambda (the steady state does not
depend on the start, the transient does). Its relaxation time comes from a fit of both runs'
per-batch traces to Lambda_inf + A_k exp(-t/tau) with a common Lambda_inf and tau.
Check 5: the same tracer with half the log temperature ratio (start 0). Check 6: the gravity
pair. Each run is written to granseg/data/slab_checks.{csv,json} (scenes and seeds included)
as it completes; runs are resumable (--runs keeps the checkpoints) and a stored scene is not
re-run.
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from granseg.dsmc import simulate  # noqa: E402
from granseg.dsmc import slab_checks as sc  # noqa: E402

COLUMNS = ("check", "name", "M", "omega", "alpha", "alpha0", "T_bottom", "T_top", "g", "start",
           "Lambda", "Lambda_err", "status", "Lambda_first", "Lambda_first_err", "Lambda_last",
           "Lambda_last_err", "curvature", "curvature_err", "gstar", "gstar_err", "gamma",
           "gamma_err", "gamma_theory", "dlnT", "lambda_grad_max", "bulk_lo", "bulk_hi",
           "Lambda_sonine2", "Lambda_sonine6", "seed", "wall_time", "Lambda_blocks", "error_flag")


def scenes(budget: str) -> list[tuple[str, dict]]:
    lam6 = sc.theory(sc.LIGHT_TRACER, sc.CONVERGED_ORDER)
    out = [("3", sc.elastic_tracer(budget, seed=8301, start=0.0)),
           ("3", sc.elastic_tracer(budget, seed=8302, start=round(2 * lam6, 4))),
           ("5", sc.elastic_tracer(budget, seed=8303, start=0.0, walls=sc.HALF_WALLS))]
    for k in range(len(sc.GRAVITY_PAIR)):
        out.append(("6", sc.strong_gravity(k, budget, seed=8304 + k, start=0.0)))
    return out


def row_of(check: str, scene: dict, r) -> dict:
    sy = scene["system"]
    g = r.gstar if math.isfinite(r.gstar) else 0.0
    return {"check": check, "name": scene["name"], **{k: sy[k] for k in
                                                       ("M", "omega", "alpha", "alpha0")},
            "T_bottom": scene["walls"]["T_bottom"], "T_top": scene["walls"]["T_top"],
            "g": scene["field"]["g"], "start": scene["geometry"]["intruder_start_lambda"],
            "Lambda": r.Lambda, "Lambda_err": r.Lambda_err, "status": r.Lambda_status,
            "Lambda_first": r.Lambda_first, "Lambda_first_err": r.Lambda_first_err,
            "Lambda_last": r.Lambda_last, "Lambda_last_err": r.Lambda_last_err,
            "curvature": r.curvature, "curvature_err": r.curvature_err, "gstar": r.gstar,
            "gstar_err": r.gstar_err, "gamma": r.gamma, "gamma_err": r.gamma_err,
            "gamma_theory": r.gamma_theory, "dlnT": r.dlnT,
            "lambda_grad_max": r.lambda_grad_max, "bulk_lo": r.bulk[0], "bulk_hi": r.bulk[1],
            "Lambda_sonine2": sc.theory(sy, 2, g),
            "Lambda_sonine6": sc.theory(sy, sc.CONVERGED_ORDER, g),
            "seed": scene["budget"]["seed"], "wall_time": r.wall_time,
            "Lambda_blocks": r.Lambda_blocks, "error_flag": r.Lambda_error_flag,
            "Lambda_trace": r.Lambda_trace}


def relaxation_fit(rows: list[dict], batch_time: float) -> dict:
    """Common Lambda_inf and tau of the check-3 traces (least squares over a tau grid; the
    amplitudes and Lambda_inf are linear given tau)."""
    tr = [np.asarray(r["Lambda_trace"], float) for r in rows]
    t = [(np.arange(x.size) + 0.5) * batch_time for x in tr]
    best = None
    for tau in np.geomspace(1.0, 300.0, 400):
        cols = [np.concatenate([np.exp(-tk / tau) if j == k else np.zeros_like(tk)
                                for j, tk in enumerate(t)]) for k in range(len(t))]
        A = np.column_stack([np.ones(sum(x.size for x in tr))] + cols)
        y = np.concatenate(tr)
        coef, res, *_ = np.linalg.lstsq(A, y, rcond=None)
        ssr = float(np.sum((A @ coef - y) ** 2))
        if best is None or ssr < best[0]:
            best = (ssr, float(tau), coef)
    return {"tau": best[1], "Lambda_inf": float(best[2][0]),
            "amplitudes": [float(a) for a in best[2][1:]]}


def write(rows: list[dict], scenes_: list[dict], data: Path, extra: dict) -> None:
    data.mkdir(parents=True, exist_ok=True)
    with open(data / "slab_checks.csv.tmp", "w", newline="") as fh:
        w = csv.DictWriter(fh, COLUMNS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    (data / "slab_checks.csv.tmp").replace(data / "slab_checks.csv")
    (data / "slab_checks.json.tmp").write_text(json.dumps(
        {"points": rows, "scenes": scenes_, **extra}, indent=1, sort_keys=True))
    (data / "slab_checks.json.tmp").replace(data / "slab_checks.json")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--budget", choices=sorted(sc.BUDGETS), default="long")
    ap.add_argument("--runs", default="granseg-runs/slab_checks")
    ap.add_argument("--data", default=str(ROOT / "granseg" / "data"))
    ap.add_argument("--only", default="3,5,6", help="which checks to run")
    args = ap.parse_args(argv)
    data = Path(args.data) if args.budget == "long" else Path(args.runs)
    old = {}
    if (data / "slab_checks.json").exists():
        prev = json.loads((data / "slab_checks.json").read_text())
        old = {json.dumps(s, sort_keys=True): (s, r) for s, r in zip(prev["scenes"],
                                                                     prev["points"])}
    wanted = set(args.only.split(","))
    for check, scene in scenes(args.budget):
        key = json.dumps(scene, sort_keys=True)
        if check not in wanted or key in old:
            continue
        r = simulate(scene, out=args.runs, resume=True, progress=True)
        old[key] = (scene, row_of(check, scene, r))
        print(json.dumps({k: v for k, v in old[key][1].items() if k != "Lambda_trace"}),
              flush=True)
        pairs = list(old.values())
        extra = {}
        three = [(s, r) for s, r in pairs if r["check"] == "3"]
        if len(three) == 2:
            b = three[0][0]["budget"]
            extra["check3_relaxation"] = relaxation_fit([r for _, r in three],
                                                        b["duration"] / b["batches"])
            print(json.dumps(extra), flush=True)
        write([r for _, r in pairs], [s for s, _ in pairs], data, extra)
    return 0


if __name__ == "__main__":
    sys.exit(main())
