"""Benchmark: DSMC throughput, kernel vs NumPy baseline, and scaling with N and threads.

    python -m tools.bench_dsmc [--particles N] [--seconds S] [--sizes N1,N2,...] [--no-compile]
                               [--scaling-only] [--repeats K]

1. For each scene (the paper's heated dense point with D0 observed, the same for gamma
   only, and an elastic free gas without thermostat) the kernel and the vectorized-NumPy
   baseline (tools/dsmc_baseline_numpy.py) run the same scene in this process on one core;
   the ratio is printed.
2. Scaling (heated dense, D0 observed): collisions per second per core at each N of
   --sizes (per species) for the old kernel (one group: candidates drawn from the whole
   gas, one thread) and the new one (cache-sized candidate groups, regrouped every block),
   on one thread and on two; whole blocks are timed (regroup, advance, sync, drift
   removal, sample). Printed: the rates, new(N)/new(smallest N) per core, the
   speed-up from 1 to 2 threads, and the wall time of each phase of a block at the
   largest N on 1 and 2 threads. Each figure is the median of K interleaved repeats with
   its [min, max]: on a shared (virtual) host single timings swing by up to 2x, and the
   CPU time stolen by the hypervisor during the table is printed.
3. Hardware references: a STREAM-like copy (memory bandwidth) and a register-only loop
   on 1 and 2 threads -- what two cores of the machine can give.
4. The JIT compile time of the kernel, cold (empty GRANSEG_CACHE) and cached.
5. The Enskog slab (fig3 scene, phi = 0.1, omega = 2, M = 2.5) against the homogeneous
   Enskog kernel at the same point: collisions per CPU-second of the serial and of the
   chunked sampler (enskog.sampler) on one thread, candidates per collision, the chunked
   one's wall-clock speed-up from 1 to 2 threads (median of --repeats interleaved pairs),
   the cost of the per-block Python tabulation of chi, chi0, c*, and the load average
   (--enskog-only: this part and the hardware references).
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import njit, prange

from granseg.dsmc.homogeneous.analysis import TS_SCALARS
from granseg.dsmc.homogeneous.layout import COUNTS
from granseg.dsmc.homogeneous.run import Workspace, Sampler, run_block
from granseg.dsmc.homogeneous.spec import spec_for
from granseg.dsmc.kernels import load
from granseg.dsmc.scene import load_scene
from granseg.dsmc.homogeneous.setup import initial_state, setup
from granseg.dsmc.threads import use_threads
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


def _collisions(st) -> int:
    return int(st["counts"][:, COUNTS.coll_gg].sum() + st["counts"][:, COUNTS.coll_ig].sum())


def kernel_rate(scene: dict, seconds: float) -> float:
    """Collisions per CPU-second of kernel.advance alone, one thread."""
    sc = load_scene(scene)
    su, spec = setup(sc), spec_for(sc)
    st = initial_state(sc, su)
    k = load(spec)
    args = lambda: (st["gas"], st["intr"], st["gb"], su.intr_bounds,  # noqa: E731
                    st["rng"], st["carry"], st["counts"], su.params)
    with use_threads(1):
        step = k.advance(400, 0, *args())  # compile/warm up, reach the majorants
        c0 = _collisions(st)
        n, t0 = 2000, time.process_time()
        while time.process_time() - t0 < seconds:
            step = k.advance(n, step, *args())
        el = time.process_time() - t0
    return (_collisions(st) - c0) / el


TS_KEYS = (*TS_SCALARS, "msd")


class BlockTimer:
    """One scene's state, kept across timings: whole blocks (run.run_block) timed on a
    given thread count, so that repeats can be interleaved without new warm-ups."""

    def __init__(self, scene: dict) -> None:
        sc = load_scene(scene)
        self.su, self.spec = setup(sc), spec_for(sc)
        self.st = initial_state(sc, self.su)
        self.k, self.work = load(self.spec), Workspace(self.st["gas"], self.su)
        self.sampler = Sampler(sc, self.su, self.spec, self.st["intr"].shape[0])
        self.ts = {k: [] for k in TS_KEYS}
        self._block()  # warm-up (and compile)

    def _block(self, laps: "dict[str, float] | None" = None) -> None:
        run_block(self.k, self.st, self.su, self.spec, self.work, self.sampler, self.ts, laps)
        for v in self.ts.values():
            v.clear()

    def rate(self, threads: int, seconds: float,
             clock: "dict[str, float] | None" = None) -> tuple[float, float]:
        """(collisions per wall-second, per CPU-second) of whole blocks on `threads`
        threads, >= 2 blocks and >= `seconds`; clock, if given, receives the wall seconds
        per block of each phase."""
        with use_threads(threads):
            c0, w0, p0 = _collisions(self.st), time.perf_counter(), time.process_time()
            blocks, laps = 0, {}
            while blocks < 2 or time.perf_counter() - w0 < seconds:
                self._block(laps)
                blocks += 1
            wall, cpu = time.perf_counter() - w0, time.process_time() - p0
        if clock is not None:
            clock.update({ph: v / blocks for ph, v in laps.items()}, block=wall / blocks)
        c = _collisions(self.st) - c0
        return c / wall, c / cpu


def scaling_scene(n: int, group_size: int) -> dict:
    return {"system": {"d": 3, "M": 2.0, "omega": 2.0, "phi": 0.2, "alpha": 0.8},
            "observables": {"D0": True},
            "budget": {"particles": n, "intruders": n, "group_size": group_size}}


PHASES = ("regroup", "advance", "sync", "observe", "python", "block")


def _cpu_ticks() -> "np.ndarray | None":
    """Aggregate CPU ticks (user, nice, system, idle, iowait, irq, softirq, steal), Linux."""
    try:
        with open("/proc/stat") as f:
            return np.array(f.readline().split()[1:9], dtype=float)
    except (OSError, ValueError):
        return None


def _spread(x: list[float]) -> str:
    """median [min, max]"""
    return f"{np.median(x):8.3g} [{min(x):.3g}, {max(x):.3g}]"


def scaling(sizes: list[int], seconds: float, repeats: int) -> dict[str, float]:
    """The scaling table: for each N the old kernel (1 thread) and the new (1 and 2
    threads), every state kept alive and timed `repeats` times, interleaved so that a slow
    spell of the host hits the compared timings alike: in each repeat the new kernel on 1
    then 2 threads at every N, then the old kernel at every N. Medians with [min, max];
    the 1 -> 2 speed-up and the rate kept at the largest N are medians of per-repeat
    ratios of timings taken seconds apart. Returns the headline figures."""
    from granseg.dsmc.scene import DEFAULTS

    S = DEFAULTS["budget"]["group_size"]
    print(f"\n# scaling, heated dense with D0 (M=2, alpha=0.8): collisions/s per core of whole "
          f"blocks; new: groups of ~{S} gas particles (+ their intruders)")
    print(f"# per core = collisions / (wall time x threads); {repeats} interleaved repeats of "
          f">= {seconds:g} s each: median [min, max]")
    print(f"{'N per species':>13s} {'old, 1 thread':>26s} {'new, 1 thread':>26s} "
          f"{'new, 2 threads':>26s} {'1->2 threads':>24s}")
    laps = {1: {}, 2: {}}
    old = {n: BlockTimer(scaling_scene(n, 0)) for n in sizes}
    new = {n: BlockTimer(scaling_scene(n, S)) for n in sizes}
    r_old, r1, r2 = ({n: [] for n in sizes} for _ in range(3))
    ticks0 = _cpu_ticks()
    for _ in range(repeats):
        for n in sizes:
            last = n == sizes[-1]
            r1[n].append(new[n].rate(1, seconds, laps[1] if last else None)[0])
            r2[n].append(new[n].rate(2, seconds, laps[2] if last else None)[0] / 2)
        for n in sizes:
            r_old[n].append(old[n].rate(1, seconds)[0])
    del old, new
    out = {}
    for n in sizes:
        up = [2 * b / a for a, b in zip(r1[n], r2[n])]
        out[f"speedup_{n}"] = float(np.median(up))
        print(f"{n:13d} {_spread(r_old[n]):>26s} {_spread(r1[n]):>26s} {_spread(r2[n]):>26s} "
              f"{_spread(up):>24s}", flush=True)
    kept = [b / a for a, b in zip(r1[sizes[0]], r1[sizes[-1]])]
    out["retention"] = keep = float(np.median(kept))
    print(f"# new, 1 thread, at N = {sizes[-1]}: {keep:.0%} [{min(kept):.0%}, {max(kept):.0%}] of "
          f"its rate at N = {sizes[0]} (per-repeat ratios)")
    ticks1 = _cpu_ticks()
    if ticks0 is not None and ticks1 is not None:
        dt = ticks1 - ticks0
        out["steal"] = dt[7] / dt.sum()
        print(f"# CPU time stolen by the hypervisor during the table: {out['steal']:.1%} "
              f"(idle {dt[3] / dt.sum():.1%}); load average now {os.getloadavg()[0]:.2f}")
    print(f"# phases of a block at N = {sizes[-1]}, last repeat (wall ms per block; python = "
          "the rest of run_block)")
    print(f"{'threads':>8s} " + " ".join(f"{ph:>9s}" for ph in PHASES))
    for t in (1, 2):
        print(f"{t:8d} " + " ".join(f"{1e3 * laps[t].get(ph, 0.0):9.1f}" for ph in PHASES))
    print(f"{'1->2 thr':>8s} " + " ".join(
        f"{laps[1][ph] / laps[2][ph]:9.2f}" if laps[2].get(ph) else f"{'':9s}" for ph in PHASES))
    return out


@njit(parallel=True)
def _copy(dst, src, chunks):  # pragma: no cover - numba
    n = src.size
    for c in prange(chunks):
        for i in range(c * n // chunks, (c + 1) * n // chunks):
            dst[i] = src[i]


@njit(parallel=True)
def _registers(n_iter, lanes):  # pragma: no cover - numba
    out = np.zeros(lanes)
    for lane in prange(lanes):
        x = np.uint64(lane + 1)
        acc = 0.0
        for _ in range(n_iter):  # xorshift64 and a float add: registers only
            x ^= x << np.uint64(13)
            x ^= x >> np.uint64(7)
            x ^= x << np.uint64(17)
            acc += float(x >> np.uint64(11)) * 1e-16
        out[lane] = acc
    return out


def hardware_references(seconds: float) -> None:
    """What two cores of this machine give: a STREAM-like copy (memory bandwidth) and a
    register-only loop (no memory traffic), on 1 and 2 threads."""
    n = 20_000_000  # 160 MB per array: far beyond L3
    src, dst = np.ones(n), np.zeros(n)
    _copy(dst, src, 64), _registers(10, 2)  # compile
    print("\n# hardware references (1 and 2 threads)")
    res = {}
    for t in (1, 2):
        with use_threads(t):
            reps, w0 = 0, time.perf_counter()
            while reps < 3 or time.perf_counter() - w0 < seconds:
                _copy(dst, src, 64)
                reps += 1
            copy = 2 * src.nbytes * reps / (time.perf_counter() - w0) / 1e9
            w0 = time.perf_counter()
            _registers(200_000_000, 2)  # the same work (two lanes) on t threads
            res[t] = (copy, time.perf_counter() - w0)
    print(f"copy (read + write): {res[1][0]:.1f} GB/s on 1 thread, {res[2][0]:.1f} GB/s on 2 "
          f"({res[2][0] / res[1][0]:.2f}x)")
    print(f"register-only loop: speed-up 1 -> 2 threads {res[1][1] / res[2][1]:.2f}x")


def slab_rate(n: int, seconds: float, raw: dict | None = None) -> float:
    """Collisions per CPU-second of the slab kernel at the fig2 point omega = 1.6 (the
    shipped geometry: L = 50 mean free paths, 250 cells, walls 0.8/0.25, dt = 0.025/nu),
    or at the slab scene raw."""
    from granseg.campaigns.slab_fig2 import scene_for
    from granseg.dsmc.kernels import load as load_kernel
    from granseg.dsmc.slab import setup as sr
    from granseg.dsmc.slab.layout import TALLY
    from granseg.dsmc.slab.spec import spec_for as slab_spec

    raw = raw or scene_for(1.6, 0.7, 0.7, 0.0, "long", 1)
    raw["budget"].update(particles=n, intruders=n)
    sc = load_scene(raw)
    su, spec = sr.setup(sc), slab_spec(sc)
    st = sr.initial_state(sc, su, spec)
    k = load_kernel(spec)
    work = sr.work_arrays(su, st)
    args = lambda: (st["gas"], st["intr"], st["rng"], st["cells"], st["tally"],  # noqa: E731
                    st["counts"], su.params, *work)
    step = k.advance(200, 0, *args())
    coll = lambda: float(st["tally"][:, [TALLY.coll_gg, TALLY.coll_ig]].sum())  # noqa: E731
    c0 = coll()
    t0 = time.process_time()
    while time.process_time() - t0 < seconds:
        step = k.advance(100, step, *args())
    return (coll() - c0) / (time.process_time() - t0)


class EnskogSlabTimer:
    """One Enskog slab state (the fig3 scene at n particles per species) with the given
    sampler, kept across timings of kernel.advance on a given thread count."""

    def __init__(self, n: int, sampler: str) -> None:
        from granseg.campaigns.enskog_fig3 import scene_for as enskog_scene
        from granseg.dsmc.slab import setup as sr
        from granseg.dsmc.slab.spec import spec_for as slab_spec

        raw = enskog_scene(2.0, 2.5, "long", 0)
        raw["budget"].update(particles=n, intruders=n)
        raw["enskog"] = {**raw.get("enskog", {}), "sampler": sampler}
        self.scene = load_scene(raw)
        self.su, spec = sr.setup(self.scene), slab_spec(self.scene)
        self.st = sr.initial_state(self.scene, self.su, spec)
        self.kern = load(spec)
        self.work = sr.work_arrays(self.su, self.st)
        self.step = 0
        self.time(1, 0.0)  # compile, reach the majorants

    def _advance(self, n: int) -> None:
        st = self.st
        self.step = self.kern.advance(n, self.step, st["gas"], st["intr"], st["rng"],
                                      st["cells"], st["tally"], st["counts"],
                                      self.su.params, *self.work)

    def _counts(self) -> tuple[float, float]:
        from granseg.dsmc.slab.layout import COUNTS as SC, TALLY

        st = self.st
        return (float(st["tally"][:, [TALLY.coll_gg, TALLY.coll_ig]].sum()),
                float(st["counts"][SC.cand_gg] + st["counts"][SC.cand_ig]))

    def time(self, threads: int, seconds: float) -> dict[str, float]:
        """Advance in calls of 50 steps for >= seconds of CPU on `threads` threads:
        collisions per CPU-second and per wall-second, candidates per collision."""
        with use_threads(threads):
            self._advance(50)
            (c0, k0), t0, w0 = self._counts(), time.process_time(), time.perf_counter()
            while True:
                self._advance(50)
                if time.process_time() - t0 >= seconds:
                    break
            cpu, wall = time.process_time() - t0, time.perf_counter() - w0
        c1, k1 = self._counts()
        return {"cpu": (c1 - c0) / cpu, "wall": (c1 - c0) / wall,
                "cand": (k1 - k0) / (c1 - c0)}

    def tabulation_share(self) -> float:
        """CPU time of one block's Python tabulation (enskog.update) over that of the
        block's kernel steps."""
        from granseg.dsmc.slab import enskog
        from granseg.dsmc.slab.layout import PARAMS

        su = self.su
        counts = np.full(su.ncell, self.st["gas"].shape[0] / su.ncell)
        t0 = time.process_time()
        for _ in range(5):
            enskog.update(self.st, counts, su.vcell, su.steps_per_block * su.params[PARAMS.dt],
                          self.scene)
        tab = (time.process_time() - t0) / 5
        with use_threads(1):
            t0 = time.process_time()
            self._advance(su.steps_per_block)
            blk = time.process_time() - t0
        return tab / blk


def enskog_table(n: int, seconds: float, repeats: int) -> None:
    """Part 5 (see the module docstring)."""
    dense = {"system": {"d": 3, "M": 2.5, "omega": 2.0, "phi": 0.1, "alpha": 0.8},
             "budget": {"particles": n, "intruders": n}}
    print(f"# Enskog slab (fig3 scene, 120 cells, {n} + {n} particles) vs homogeneous "
          f"Enskog kernel; load average before: {os.getloadavg()[0]:.2f}")
    hd = kernel_rate(dense, seconds)
    timers = {s: EnskogSlabTimer(n, s) for s in ("serial", "chunked")}
    one = {s: t.time(1, seconds) for s, t in timers.items()}
    print(f"{'homogeneous kernel, Enskog, phi = 0.1, omega = 2, M = 2.5':55s} {hd:14.3g}")
    for s, r in one.items():
        print(f"{'Enskog slab, ' + s + ' sampler, 1 thread':55s} {r['cpu']:14.3g} "
              f"{r['cand']:8.1f} cand/coll {r['cpu'] / hd:7.2f} (Enskog slab / homogeneous)")
    ch = timers["chunked"]
    nch = ch.st["rng"].shape[0] - 1
    ups = []
    for _ in range(repeats):
        a, b = ch.time(1, seconds), ch.time(2, seconds)
        ups.append(b["wall"] / a["wall"])
        print(f"  chunked ({nch} chunks): 1 thread {a['wall']:.3g}/s wall, 2 threads "
              f"{b['wall']:.3g}/s wall ({b['cpu']:.3g} per CPU-s): {ups[-1]:.2f}x", flush=True)
    print(f"chunked sampler 1 -> 2 threads (wall): median {np.median(ups):.2f}x "
          f"[{min(ups):.2f}, {max(ups):.2f}] of {repeats}; load average after: "
          f"{os.getloadavg()[0]:.2f}")
    print(f"Python tabulation of chi, chi0, c* per block: {ch.tabulation_share():.1%} of the "
          "block's kernel CPU time")
    print(f"# targets: Enskog slab / homogeneous >= 0.7: {one['chunked']['cpu'] / hd:.2f} "
          f"({'met' if one['chunked']['cpu'] / hd >= 0.7 else 'NOT met'}); 1 -> 2 threads "
          f">= 1.7x: {np.median(ups):.2f}x ({'met' if np.median(ups) >= 1.7 else 'NOT met'})")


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
    ap.add_argument("--sizes", default="20000,200000,2000000",
                    help="particle numbers per species for the scaling table (comma-separated)")
    ap.add_argument("--repeats", type=int, default=5,
                    help="interleaved repeats of each scaling measurement (median reported)")
    ap.add_argument("--no-compile", action="store_true")
    ap.add_argument("--enskog-only", action="store_true",
                    help="only the Enskog slab table (part 5)")
    ap.add_argument("--scaling-only", action="store_true",
                    help="only the scaling table, its phases and the hardware references")
    args = ap.parse_args(argv)
    if args.enskog_only:
        enskog_table(args.particles, args.seconds, args.repeats)
        hardware_references(args.seconds)  # were two cores there to be had?
        return 0
    try:
        load_avg = os.getloadavg()[0]
    except OSError:
        load_avg = float("nan")
    print(f"# load average at start {load_avg:.2f} on {os.cpu_count()} cores")
    if not args.scaling_only:
        print(f"# DSMC throughput, one core, {args.particles} particles per species, "
              "dt = 2.5e-4/nu")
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
        enskog_table(args.particles, args.seconds, args.repeats)
    sizes = [int(x) for x in args.sizes.split(",")]
    head = scaling(sizes, args.seconds, args.repeats)
    hardware_references(args.seconds)
    if not (args.no_compile or args.scaling_only):
        (cw, cc), (hw, hc) = compile_times()
        print(f"JIT (import + render + compile + tiny run): cold cache {cw:.1f} s wall / "
              f"{cc:.1f} s CPU; cached {hw:.1f} s wall / {hc:.1f} s CPU")
    ups = [head[f"speedup_{n}"] for n in sizes]
    print(f"# targets: 1 -> 2 threads >= 1.7x at every N: min of medians {min(ups):.2f}x "
          f"({'met' if min(ups) >= 1.7 else 'NOT met'}); rate kept at N = {sizes[-1]} >= 80 %: "
          f"{head['retention']:.0%} ({'met' if head['retention'] >= 0.8 else 'NOT met'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
