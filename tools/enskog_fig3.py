"""Lambda measured by the Enskog slab DSMC at points of fig3 (phi = 0.1, alpha = alpha0 = 0.8).

    python -m tools.enskog_fig3 [--budget fast|long|long_relax|long_blocks] [--runs DIR] [--data DIR] [--resume]
                                [--points 2:2.5,3:5,...] [--workers K]

d = 3, g* = 0, sigma0/sigma = 2 with m0/m in {1, 2.5, 3.5, 6} and sigma0/sigma = 3 with
m0/m in {1.5, 5, 10, 20}: on each side of the first (4.68, 13.7) and second (1.62, 2.21)
Sonine boundaries. Each point is a slab between diffuse walls (T_bottom = 0.65, T_top = 0.4:
the bulk solid fraction stays within ~0.08-0.12 of the mean 0.1) with the local thermostat
balancing the measured cooling and spatial Enskog collisions (granseg.dsmc.enskog_slab).
The intruders restart half-way through the equilibration from n0 ~ n T^(-guess) with the
guess the *mean* of Lambda[1] and Lambda[2] (favouring neither), and the first-vs-last-third
test reports points that have not relaxed. Results of the long budget go to
granseg/data/enskog_fig3.{csv,json} after every point (scenes, seeds); resumable.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

from granseg.figures.enskog_fig3 import BUDGETS, POINTS, scene_for, write_rows  # noqa: E402


def _run(args: tuple) -> tuple[dict, dict]:
    from granseg.dsmc import simulate
    from granseg.figures.enskog_fig3 import row_of
    sc, runs, resume = args
    t0 = time.time()
    r = simulate(sc, out=runs, resume=resume, progress=False)
    row = row_of(sc, r)
    row["wall_time"] = time.time() - t0
    return sc, row


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--budget", choices=sorted(BUDGETS), default="long")
    ap.add_argument("--runs", default="granseg-runs/enskog_fig3")
    ap.add_argument("--data", default=str(ROOT / "granseg" / "data"))
    ap.add_argument("--resume", action="store_true")
    ap.add_argument("--points", default=",".join(f"{w:g}:{m:g}" for w, m in POINTS))
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args(argv)
    pts = [tuple(float(x) for x in p.split(":")) for p in args.points.split(",")]
    index = {p: i for i, p in enumerate(POINTS)}  # seeds follow the point, not the list
    data = Path(args.data) if args.budget.startswith("long") else Path(args.runs)
    rows: dict[tuple, tuple[dict, dict]] = {}
    if (data / "enskog_fig3.json").exists():  # keep every stored point, by (omega, M)
        prev = json.loads((data / "enskog_fig3.json").read_text())
        rows = {(r["omega"], r["M"]): (s, r) for s, r in zip(prev["scenes"], prev["points"])}
    todo = []
    for w, m in pts:
        sc = scene_for(w, m, args.budget, index.get((w, m), len(POINTS)))
        old = rows.get((w, m))
        if old is None or json.dumps(old[0], sort_keys=True) != json.dumps(sc, sort_keys=True):
            todo.append((sc, args.runs, args.resume))
    with ProcessPoolExecutor(max_workers=max(1, args.workers)) as ex:
        for sc, row in ex.map(_run, todo):
            rows[(row["omega"], row["M"])] = (sc, row)
            print(f"omega={row['omega']:g} M={row['M']:g}: Lambda = {row['Lambda']:.4f} ± "
                  f"{row['Lambda_err']:.4f} ({row['status']}); theory 1: "
                  f"{row['Lambda_sonine1']:.4f}, 2: {row['Lambda_sonine2']:.4f}; phi_bulk = "
                  f"{row['phi_bulk']:.4f}; {row['wall_time']:.0f} s", flush=True)
            got = [rows[k] for k in sorted(rows, key=lambda k: index.get(k, len(POINTS)))]
            write_rows([r for _s, r in got], [s for s, _r in got], data)
    return 0


if __name__ == "__main__":
    sys.exit(main())
