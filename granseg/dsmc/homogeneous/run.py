"""The run loop: equilibrate, produce, checkpoint; one homogeneous Scene in, one Result out.

Units (docs/DSMC.md): m = sigma = 1 and n sigma^(d-1) = 1; the thermostat's target gas
temperature is T* = 1/2, so that nu = n sigma^(d-1) sqrt(2T/m) = 1 there and times
(dt, durations) are in units of 1/nu. Reductions use the *measured* steady T.

Each block: ``regroup`` (every ``budget.regroup_every``: every gas row sent to a random
candidate group), ``advance`` (collisions, lazy thermostat kicks and streaming, the groups
in parallel), ``sync_all`` (realize pending kicks/streaming; the groups' velocity sums),
``observe`` (removal of the gas mean velocity from both species, the moments of one
sample). The thermostat's kicks do not conserve momentum, so the total gas momentum would
random-walk (Var u = xi^2 t/N per component) and show up as heat in T and drift in the
MSD; subtracting the gas mean velocity u from all velocities is a Galilean shift that
leaves every relative velocity, hence the collision process, unchanged.
"""
from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

from .. import checkpoint
from ..kernels import load
from ..outputs import RunFiles, progress_bar, write_result
from ..scene import Scene
from ..threads import use_threads
from ..units import GMAX_SIGMAS
from .analysis import TS_SCALARS, Result, analyse, series_arrays, temperature_and_a2
from .layout import CARRY, COUNTS
from .setup import Setup, initial_state, positions, setup, totals
from .timeseries import write_progress
from .spec import KernelSpec, spec_for


def run(sc: Scene, *, out: "str | Path | None" = None, resume: bool = False,
        progress: bool = True, max_blocks: int | None = None,
        threads: int | None = None) -> Result:
    """Run a single-point homogeneous Scene (arguments: granseg.dsmc.simulate)."""
    su, spec = setup(sc), spec_for(sc)
    kern = load(spec)
    with use_threads(threads):
        return _run(sc, su, spec, kern, out, resume, progress, max_blocks)


def _run(sc: Scene, su: Setup, spec: KernelSpec, kern, out, resume: bool, progress: bool,
         max_blocks: int | None) -> Result:
    wall0 = time.perf_counter()
    files = None if out is None else RunFiles.for_scene(out, sc)
    scene_dict = sc.to_dict()
    if resume and files and files.checkpoint.exists():
        st = checkpoint.load(files.checkpoint, scene_dict, checkpoint.FORMAT_HOMOGENEOUS)
        ts = {k[3:]: list(st.pop(k)) for k in list(st) if k.startswith("ts_")}
    else:
        st = initial_state(sc, su)
        ts = {k: [] for k in (*TS_SCALARS, "msd")}
    total = su.n_equil + su.n_prod
    sampler = Sampler(sc, su, spec, st["intr"].shape[0])
    work = Workspace(st["gas"], su)
    last_ckpt = time.perf_counter()
    ran = 0
    bar = progress_bar(sc, total, int(st["block"])) if progress else None
    try:
        while int(st["block"]) < total and (max_blocks is None or ran < max_blocks):
            run_block(kern, st, su, spec, work, sampler, ts)
            ran += 1
            if bar is not None:
                bar.update(1)
            now = time.perf_counter()
            if files and now - last_ckpt > sc["budget"]["checkpoint_every"]:
                write_progress(files, st, series_arrays(ts), scene_dict, su)
                last_ckpt = now
    finally:
        if bar is not None:
            bar.close()
    complete = int(st["block"]) >= total
    arrs = series_arrays(ts)
    if files:
        write_progress(files, st, arrs, scene_dict, su)
    res = analyse(sc, su, spec, st, arrs, complete)
    res.kernel = kern.__name__
    res.wall_time = time.perf_counter() - wall0
    if files and complete:
        write_result(files, res)
    return res


def reanalyse(sc: Scene, st: dict[str, np.ndarray], *,
              last_batches: int | None = None) -> Result:
    """The Result of a stored homogeneous state (a checkpoint's arrays, its samples ts_*)
    by the current estimators. last_batches: only None (the whole production; the batches
    of a homogeneous run are cut from its series at analysis time)."""
    if last_batches is not None:
        raise ValueError(f"last_batches = {last_batches!r} is invalid for a homogeneous run; "
                         "allowed: None (its batches are not stored)")
    su, spec = setup(sc), spec_for(sc)
    st = dict(st)
    ts = {k[3:]: st.pop(k) for k in list(st) if k.startswith("ts_")}
    complete = int(st["block"]) >= su.n_equil + su.n_prod
    return analyse(sc, su, spec, st, series_arrays({k: list(v) for k, v in ts.items()}),
                   complete)


class Workspace:
    """Scratch arrays of a block (not part of the state: rebuilt on resume)."""

    def __init__(self, gas: np.ndarray, su: Setup) -> None:
        self.buf = np.empty_like(gas)
        self.dest = np.empty(gas.shape[0], np.int32)
        self.cnt = np.empty((su.chunks, su.groups), np.int64)
        self.vsum = np.empty((su.groups, su.d))  # the groups' gas velocity sums


def _lap(clock: "dict[str, float] | None", phase: str, t0: float) -> float:
    """Add the wall time since t0 to clock[phase] (when timing); the time now."""
    if clock is None:
        return 0.0
    now = time.perf_counter()
    clock[phase] = clock.get(phase, 0.0) + now - t0
    return now


def run_block(kern, st: dict[str, np.ndarray], su: Setup, spec: KernelSpec, work: Workspace,
              sampler: "Sampler | None", ts: dict[str, list] | None,
              clock: "dict[str, float] | None" = None) -> None:
    """One block: regroup (when due), advance, synchronize, remove the drift, sample.

    clock: if given, the wall seconds of each phase (regroup, advance, sync, observe and
    the Python rest) are added to it (tools/bench_dsmc)."""
    t = time.perf_counter() if clock is not None else 0.0
    blk = int(st["block"])
    prod = blk - su.n_equil
    if su.groups > 1 and blk % su.blocks_per_regroup == 0:
        kern.regroup(st["gas"], work.buf, st["gb"], work.dest, work.cnt, st["rng"][su.groups:])
        t = _lap(clock, "regroup", t)
        st["gas"], work.buf = work.buf, st["gas"]
        c = st["carry"]  # every group's majorant must bound every new pair
        c[:, CARRY.gmax] = c[:, CARRY.gmax].max()
        c[:, CARRY.gmax0] = c[:, CARRY.gmax0].max()
    if spec.positions and prod >= 0 and prod % su.blocks_per_segment == 0:
        positions(st, su.d)[:] = 0.0  # new MSD time origin
    gb, ib = st["gb"], su.intr_bounds
    t = _lap(clock, "python", t)
    step = kern.advance(su.steps_per_block, int(st["step"]), st["gas"], st["intr"], gb, ib,
                        st["rng"], st["carry"], st["counts"], su.params)
    t = _lap(clock, "advance", t)
    kern.sync_all(step, st["gas"], st["intr"], gb, ib, st["rng"], su.params, work.vsum)
    t = _lap(clock, "sync", t)
    st["step"] = np.int64(step)
    moments, msd = kern.observe(st["gas"], st["intr"], gb, ib, work.vsum,
                                sampler.K if sampler else 1)
    t = _lap(clock, "observe", t)
    if sampler is not None:
        sampler.record(ts, st, step * su.dt, moments, msd)
        if not spec.thermostat:  # free cooling: let the majorants follow the cooling
            T, T0 = ts["T"][-1], ts["T0"][-1]
            c = st["carry"]
            c[:, CARRY.gmax] = np.minimum(c[:, CARRY.gmax], GMAX_SIGMAS * math.sqrt(2 * T))
            if spec.intruders:
                c[:, CARRY.gmax0] = np.minimum(c[:, CARRY.gmax0],
                                               GMAX_SIGMAS * math.sqrt(T + T0 / su.M))
    st["block"] = np.int64(blk + 1)
    _lap(clock, "python", t)


class Sampler:
    """Appends one sample (TS_SCALARS, and the sub-ensemble MSDs) to the time series."""

    def __init__(self, sc: Scene, su: Setup, spec: KernelSpec, n0: int) -> None:
        self.su, self.spec = su, spec
        self.K = sc["observables"]["subensembles"]
        self.groups = np.arange(n0) % self.K
        self.counts_g = np.bincount(self.groups, minlength=self.K) if spec.positions else None

    def record(self, ts: dict[str, list], st: dict[str, np.ndarray], t: float,
               moments: np.ndarray, msd: np.ndarray) -> None:
        """Append the sample at time t; moments, msd as returned by the kernel's observe."""
        d, N, N0 = self.su.d, st["gas"].shape[0], st["intr"].shape[0]
        T, a2 = temperature_and_a2(moments[0] / N, moments[1] / N, 1.0, d)
        T0, a20 = temperature_and_a2(moments[2] / N0, moments[3] / N0, self.su.M, d) \
            if N0 else (math.nan, math.nan)
        k, c = totals(st)
        row = dict(t=t, T=T, T0=T0, a2=a2, a2_0=a20, eloss=c[CARRY.eloss],
                   coll_gg=k[COUNTS.coll_gg], coll_ig=k[COUNTS.coll_ig], gmax=c[CARRY.gmax],
                   gmax0=c[CARRY.gmax0])
        for key, val in row.items():
            ts[key].append(val)
        if self.spec.positions:
            ts["msd"].append(msd / self.counts_g)
