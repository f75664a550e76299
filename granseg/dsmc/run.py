"""The run loop: equilibrate, produce, checkpoint; one Scene in, one Result out.

Units (docs/DSMC.md): m = sigma = 1 and n sigma^(d-1) = 1; the thermostat's target gas
temperature is T* = 1/2, so that nu = n sigma^(d-1) sqrt(2T/m) = 1 there and times
(dt, durations) are in units of 1/nu. Reductions use the *measured* steady T.

Each block: ``advance`` (collisions, lazy thermostat kicks and streaming), ``sync_all``
(realize pending kicks/streaming), removal of the gas mean velocity from both species,
one sample. The thermostat's kicks do not conserve momentum, so the total gas momentum
would random-walk (Var u = xi^2 t/N per component) and show up as heat in T and drift in
the MSD; subtracting the gas mean velocity u from all velocities is a Galilean shift that
leaves every relative velocity, hence the collision process, unchanged.
"""
from __future__ import annotations

import math
import sys
import time
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from . import checkpoint
from .kernels import KernelSpec, load, spec_for
from .layout import CARRY, COUNTS
from .outputs import RunFiles, write_progress, write_result
from .scene import Scene, load_scene
from .setup import GMAX_SIGMAS, Setup, initial_state, positions, setup, velocities
from .statistics import TS_SCALARS, Result, series_arrays, statistics, temperature_and_a2


def simulate(scene: "Scene | str | Path | Mapping[str, Any]", *,
             out: "str | Path | None" = None, resume: bool = False, progress: bool = True,
             max_blocks: int | None = None) -> Result:
    """Run a single-point Scene and return its Result.

    A path, built-in name or dict is turned into a Scene first (the API's edge).
    out: directory for checkpoint.npz, timeseries.csv and result.json (written as the run
    goes). resume: continue from out's checkpoint (bit-identical to an uninterrupted run).
    max_blocks: stop after this many blocks in this call (time slicing; the Result then
    has complete=False and the checkpoint allows resumption).
    """
    sc = scene if isinstance(scene, Scene) else load_scene(scene)
    if sc.is_sweep:
        raise ValueError(f"scene {sc.name!r} declares a sweep over {sorted(sc.sweep)}; "
                         "run it with granseg.dsmc.run_campaign (or the CLI)")
    if sc.geometry != "homogeneous":  # slab / periodic-z: granseg.dsmc.slab_run
        from .slab_run import simulate_slab
        return simulate_slab(sc, out=out, resume=resume, progress=progress,
                             max_blocks=max_blocks)
    su, spec = setup(sc), spec_for(sc)
    kern = load(spec)
    files = None if out is None else RunFiles.for_scene(out, sc)
    scene_dict = sc.to_dict()
    if resume and files and files.checkpoint.exists():
        st = checkpoint.load(files.checkpoint, scene_dict)
        ts = {k[3:]: list(st.pop(k)) for k in list(st) if k.startswith("ts_")}
    else:
        st = initial_state(sc, su)
        ts = {k: [] for k in (*TS_SCALARS, "msd")}
    total = su.n_equil + su.n_prod
    sampler = _Sampler(sc, su, spec, st["intr"].shape[0])
    wall0 = last_ckpt = time.perf_counter()
    ran = 0
    bar = progress_bar(sc, total, int(st["block"])) if progress else None
    try:
        while int(st["block"]) < total and (max_blocks is None or ran < max_blocks):
            _block(kern, st, su, spec, sampler, ts)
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
    res = statistics(sc, su, spec, st, arrs, complete)
    res.kernel = kern.__name__
    res.wall_time = time.perf_counter() - wall0
    if files and complete:
        write_result(files, res)
    return res


def progress_bar(sc: Scene, total: int, initial: int):
    """The blocks' progress bar on stderr (tqdm; shown after 3 s) of one run."""
    from tqdm import tqdm
    return tqdm(total=total, initial=initial, desc=sc.name, unit="block", file=sys.stderr,
                delay=3.0, leave=False)


def _block(kern, st: dict[str, np.ndarray], su: Setup, spec: KernelSpec,
           sampler: "_Sampler", ts: dict[str, list]) -> None:
    """One block: advance, synchronize, remove the drift, sample."""
    blk = int(st["block"])
    prod = blk - su.n_equil
    if spec.positions and prod >= 0 and prod % su.blocks_per_segment == 0:
        positions(st, su.d)[:] = 0.0  # new MSD time origin
    step = kern.advance(su.steps_per_block, int(st["step"]), st["gas"], st["intr"],
                        st["rng"], st["carry"], st["counts"], su.params)
    kern.sync_all(step, st["gas"], st["intr"], st["rng"], su.params)
    st["step"] = np.int64(step)
    _remove_drift(*velocities(st, su.d))
    sampler.record(ts, st, step * su.dt)
    if not spec.thermostat:  # free cooling: let the majorants follow the cooling
        T, T0 = ts["T"][-1], ts["T0"][-1]
        c = st["carry"]
        c[CARRY.gmax] = min(c[CARRY.gmax], GMAX_SIGMAS * math.sqrt(2 * T))
        if spec.intruders:
            c[CARRY.gmax0] = min(c[CARRY.gmax0], GMAX_SIGMAS * math.sqrt(T + T0 / su.M))
    st["block"] = np.int64(blk + 1)


def _remove_drift(v: np.ndarray, v0: np.ndarray) -> None:
    u = v.mean(axis=0)
    v -= u
    if v0.size:
        v0 -= u


class _Sampler:
    """Appends one sample (TS_SCALARS, and the sub-ensemble MSDs) to the time series."""

    def __init__(self, sc: Scene, su: Setup, spec: KernelSpec, n0: int) -> None:
        self.su, self.spec = su, spec
        self.K = sc["observables"]["subensembles"]
        self.groups = np.arange(n0) % self.K
        self.counts_g = np.bincount(self.groups, minlength=self.K) if spec.positions else None

    def record(self, ts: dict[str, list], st: dict[str, np.ndarray], t: float) -> None:
        v, v0 = velocities(st, self.su.d)
        T, a2 = temperature_and_a2(v, 1.0)
        T0, a20 = temperature_and_a2(v0, self.su.M) if v0.size else (math.nan, math.nan)
        c, k = st["carry"], st["counts"]
        row = dict(t=t, T=T, T0=T0, a2=a2, a2_0=a20, eloss=c[CARRY.eloss],
                   coll_gg=k[COUNTS.coll_gg], coll_ig=k[COUNTS.coll_ig], gmax=c[CARRY.gmax],
                   gmax0=c[CARRY.gmax0])
        for key, val in row.items():
            ts[key].append(val)
        if self.spec.positions:
            r = positions(st, self.su.d)
            r2 = np.einsum("ij,ij->i", r, r)
            ts["msd"].append(np.bincount(self.groups, weights=r2, minlength=self.K)
                             / self.counts_g)
