"""Benchmark: collisions per second per core, specialized numba kernel vs NumPy baseline.

    python -m tools.bench_dsmc [--particles N] [--seconds S]

For each scene (the paper's heated dense point with D0 observed, and an elastic free gas
without thermostat) both implementations run the same scene in this process, one core,
and the ratio is printed. Also the JIT compile time of the kernel, cold (empty
GRANSEG_CACHE) and cached (second process on the same cache), in fresh subprocesses.
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from granseg.dsmc.kernels import load, spec_for
from granseg.dsmc.layout import COUNTS
from granseg.dsmc.scene import load_scene
from granseg.dsmc.setup import initial_state, setup
from tools import dsmc_baseline_numpy

ROOT = Path(__file__).resolve().parents[1]


def scenes(n: int) -> dict[str, dict]:
    budget = {"particles": n, "intruders": n}
    return {
        "heated dense, D0 (M=2, alpha=0.8, phi=0.2, omega=2)": {
            "system": {"d": 3, "M": 2.0, "omega": 2.0, "phi": 0.2, "alpha": 0.8},
            "observables": {"D0": True}, "budget": budget},
        "heated dense, gamma only (M=1/8, alpha=0.8)": {
            "system": {"d": 3, "M": 0.125, "omega": 2.0, "phi": 0.2, "alpha": 0.8},
            "budget": budget},
        "free elastic gas + intruders, no thermostat": {
            "system": {"d": 3, "M": 2.0, "omega": 2.0, "phi": 0.2, "alpha": 1.0},
            "effects": {"thermostat": False}, "observables": {"cooling_rate": False},
            "budget": budget},
    }


def kernel_rate(scene: dict, seconds: float) -> float:
    sc = load_scene(scene)
    su, spec = setup(sc), spec_for(sc)
    st = initial_state(sc, su)
    k = load(spec)
    args = lambda: (st["gas"], st["intr"], st["rng"], st["carry"], st["counts"],  # noqa: E731
                    su.params)
    step = k.advance(400, 0, *args())  # compile/warm up, reach the majorants
    coll = lambda: int(st["counts"][COUNTS.coll_gg] + st["counts"][COUNTS.coll_ig])  # noqa: E731
    c0 = coll()
    n, t0 = 2000, time.process_time()
    while time.process_time() - t0 < seconds:
        step = k.advance(n, step, *args())
    el = time.process_time() - t0
    return (coll() - c0) / el


def slab_rate(n: int, seconds: float, raw: dict | None = None) -> float:
    """Collisions per CPU-second of the slab kernel at the fig2 point omega = 1.6 (the
    shipped geometry: L = 50 mean free paths, 250 cells, walls 0.8/0.25, dt = 0.025/nu),
    or at the slab scene raw."""
    from granseg.dsmc import slab_run as sr
    from granseg.dsmc.slab_layout import TALLY
    from granseg.figures.slab_lambda import scene_for

    raw = raw or scene_for(1.6, 0.7, 0.7, 0.0, "long", 1)
    raw["budget"].update(particles=n, intruders=n)
    sc = load_scene(raw)
    su, spec = sr.setup(sc), sr.spec_for(sc)
    st = sr.initial_state(sc, su, spec)
    k = sr.load(spec)
    work = sr._work(su, st)
    args = lambda: (st["gas"], st["intr"], st["rng"], st["cells"], st["tally"],  # noqa: E731
                    st["counts"], su.params, *work)
    step = k.advance(200, 0, *args())
    coll = lambda: float(st["tally"][:, [TALLY["coll_gg"], TALLY["coll_ig"]]].sum())  # noqa: E731
    c0 = coll()
    t0 = time.process_time()
    while time.process_time() - t0 < seconds:
        step = k.advance(100, step, *args())
    return (coll() - c0) / (time.process_time() - t0)


def baseline_rate(scene: dict, seconds: float) -> float:
    dsmc_baseline_numpy.run(scene, 20)
    steps, coll, el = 50, 0, 0.0
    while el < seconds:
        c, s = dsmc_baseline_numpy.run(scene, steps)
        coll, el = coll + c, el + s
        steps *= 2
    return coll / el


COMPILE = r"""
import time, sys
t = time.perf_counter()
from granseg.dsmc import simulate
r = simulate({"system": {"d": 3, "M": 2.0, "omega": 2.0, "phi": 0.2, "alpha": 0.8},
              "observables": {"D0": True, "msd_segment": 0.5, "msd_fit_from": 0.25},
              "budget": {"particles": 200, "intruders": 200, "duration": 0.5,
                         "equilibration": 0.0}}, progress=False)
print(time.perf_counter() - t, time.process_time())
"""


def compile_times() -> tuple[tuple[float, float], tuple[float, float]]:
    """(wall, cpu) seconds of import + render + compile/load + a tiny run, cold then cached."""
    with tempfile.TemporaryDirectory() as tmp:
        env = {**os.environ, "GRANSEG_CACHE": tmp}

        def run():
            out = subprocess.run([sys.executable, "-c", COMPILE], env=env, capture_output=True,
                                 text=True, check=True, cwd=ROOT).stdout.split()
            return float(out[-2]), float(out[-1])
        return run(), run()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--particles", type=int, default=20000, help="per species")
    ap.add_argument("--seconds", type=float, default=3.0, help="timing per measurement")
    ap.add_argument("--no-compile", action="store_true")
    args = ap.parse_args(argv)
    try:
        load_avg = os.getloadavg()[0]
    except OSError:
        load_avg = float("nan")
    print(f"# DSMC throughput, one core, {args.particles} particles per species, "
          f"dt = 2.5e-4/nu; load average at start {load_avg:.2f} on {os.cpu_count()} cores")
    print("# rates are collisions per CPU-second of this process (robust to other load)")
    print(f"{'scene':55s} {'kernel coll/s':>14s} {'numpy coll/s':>13s} {'ratio':>7s}")
    for name, sc in scenes(args.particles).items():
        k = kernel_rate(sc, args.seconds)
        b = baseline_rate(sc, args.seconds)
        print(f"{name:55s} {k:14.3g} {b:13.3g} {k / b:7.0f}", flush=True)
    hom = {"system": {"d": 3, "M": 1.6 ** 3, "omega": 1.6, "phi": 0.0, "alpha": 0.7},
           "effects": {"dense": False}, "budget": {"particles": args.particles,
                                                   "intruders": args.particles}}
    h = kernel_rate(hom, args.seconds)
    sl = slab_rate(args.particles, args.seconds)
    print(f"{'homogeneous kernel, dilute, omega = 1.6, M = omega^3':55s} {h:14.3g}")
    print(f"{'slab kernel, same point (dt = 0.025/nu, 250 cells)':55s} {sl:14.3g} "
          f"{'':13s} {sl / h:7.2f} (slab / homogeneous)")
    from granseg.figures.enskog_fig3 import scene_for as enskog_scene
    dense = {"system": {"d": 3, "M": 2.5, "omega": 2.0, "phi": 0.1, "alpha": 0.8},
             "budget": {"particles": args.particles, "intruders": args.particles}}
    hd = kernel_rate(dense, args.seconds)
    es = slab_rate(args.particles, args.seconds, enskog_scene(2.0, 2.5, "long", 0))
    print(f"{'homogeneous kernel, Enskog, phi = 0.1, omega = 2, M = 2.5':55s} {hd:14.3g}")
    print(f"{'Enskog slab kernel, same point (fig3 scene, 120 cells)':55s} {es:14.3g} "
          f"{'':13s} {es / hd:7.2f} (Enskog slab / homogeneous)")
    if not args.no_compile:
        (cw, cc), (hw, hc) = compile_times()
        print(f"JIT (import + render + compile + tiny run): cold cache {cw:.1f} s wall / "
              f"{cc:.1f} s CPU; cached {hw:.1f} s wall / {hc:.1f} s CPU")
    return 0


if __name__ == "__main__":
    sys.exit(main())
