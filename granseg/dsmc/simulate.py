"""Run one scene: initial state, block loop over the specialized kernel, statistics.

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

import csv
import io
import json
import math
import os
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from . import checkpoint, closures
from .kernels import KernelSpec, load, spec_for
from .observables import batch_mean, batch_ratio, msd_slopes, temperature_and_a2
from .scene import Scene, load_scene

T_TARGET = 0.5  # nu = sqrt(2 T/m) = 1 at the target temperature
GMAX_SIGMAS = 5.5  # initial majorant |g|_max in units of the per-component std of g
TS_SCALARS = ("t", "T", "T0", "a2", "a2_0", "eloss", "coll_gg", "coll_ig", "gmax", "gmax0")


@dataclass
class Result:
    """Statistics of one run (errors: one standard error) plus its time series."""

    scene: dict[str, Any]
    seed: int
    operators: list[str]
    complete: bool
    kernel: str = ""  # granseg_dsmc_kernel_<hash of the rendered source>
    T: float = math.nan
    T_err: float = math.nan
    gamma: float = math.nan
    gamma_err: float = math.nan
    D0_star: float = math.nan
    D0_star_err: float = math.nan
    D_self: float = math.nan
    zeta_star: float = math.nan
    zeta_star_err: float = math.nan
    zeta_star_gaussian: float = math.nan
    a2: float = math.nan
    a2_err: float = math.nan
    a2_intruder: float = math.nan
    a2_intruder_err: float = math.nan
    nu_coll_gas: float = math.nan
    nu_coll_intruder: float = math.nan
    collisions: int = 0
    acceptance: float = math.nan
    exceedances: int = 0
    steps: int = 0
    wall_time: float = 0.0
    timeseries: dict[str, np.ndarray] = field(default_factory=dict, repr=False)

    def summary(self) -> dict[str, Any]:
        """Everything but the time series, JSON-ready."""
        out = {k: v for k, v in asdict(self).items() if k != "timeseries"}
        return {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in out.items()}


@dataclass(frozen=True)
class Setup:
    """The numbers a scene implies: closures, thermostat, candidate rates, block layout."""

    d: int
    M: float
    chi: float
    chi0: float
    xi2: float
    params: np.ndarray
    steps_per_block: int
    n_equil: int
    n_prod: int
    blocks_per_segment: int
    gamma_guess: float


def setup(scene: Scene) -> Setup:
    sy, b, ob, ef = scene.system(), scene["budget"], scene["observables"], scene["effects"]
    d, M, om = int(sy["d"]), sy["M"], sy["omega"]
    dense = ef["dense"]
    chi = closures.chi(d, sy["phi"]) if dense else 1.0
    chi0 = closures.chi0(d, sy["phi"], om) if dense else 1.0
    zeta = closures.zeta_star_gaussian(d, chi, sy["alpha"])  # (n5), nu = 1 at T_TARGET
    xi2 = zeta * T_TARGET if ef["thermostat"] else 0.0  # xi^2 = zeta T/m
    dt = b["dt"]
    Bd = closures.solid_angle_factor(d)
    sigma12 = 0.5 * (1.0 + om)
    n0 = b["intruders"]
    params = np.array([
        dt, xi2 * dt,
        0.5 * b["particles"] * Bd * dt,          # cgg: gas-gas candidates per step / g_max
        n0 * Bd * sigma12 ** (d - 1) * dt,       # cig: intruder-gas candidates / g0_max
        sy["alpha"], sy["alpha0"], 1.0 / (1.0 + M), chi, chi0,
    ])
    spb = max(1, round(b["sample_every"] / dt))
    se = spb * dt
    bps = max(1, round(ob["msd_segment"] / se))
    n_prod = max(1, round(b["duration"] / se))
    if ob["D0"]:
        n_prod = max(bps, n_prod // bps * bps)  # whole MSD segments only
    gamma_guess = closures.gamma_gaussian(d, chi, chi0, M, om, sy["alpha"], sy["alpha0"]) \
        if ef["thermostat"] else 1.0
    return Setup(d=d, M=M, chi=chi, chi0=chi0, xi2=xi2, params=params, steps_per_block=spb,
                 n_equil=round(b["equilibration"] / se), n_prod=n_prod,
                 blocks_per_segment=bps, gamma_guess=gamma_guess)


def _splitmix64(x: int) -> tuple[int, int]:
    x = (x + 0x9E3779B97F4A7C15) & 0xFFFFFFFFFFFFFFFF
    z = x
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & 0xFFFFFFFFFFFFFFFF
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & 0xFFFFFFFFFFFFFFFF
    return x, z ^ (z >> 31)


def rng_state(seed: int) -> np.ndarray:
    """xoshiro256+ state from a seed via splitmix64 (the generator authors' recommendation)."""
    out, x = [], seed
    for _ in range(4):
        x, z = _splitmix64(x)
        out.append(z)
    return np.array(out, dtype=np.uint64)


def initial_state(scene: Scene, su: Setup) -> dict[str, np.ndarray]:
    """Maxwellian gas at T_TARGET (momentum removed, rescaled exactly) and intruders at
    the Gaussian-theory T0 = gamma T (n4.1), which shortens the equilibration."""
    b = scene["budget"]
    d, N, N0 = su.d, b["particles"], b["intruders"]
    gen = np.random.default_rng(b["seed"])
    v = gen.standard_normal((N, d))
    v -= v.mean(axis=0)
    v *= math.sqrt(T_TARGET * d * N / np.einsum("ij,ij", v, v))
    n0 = N0 if spec_for(scene).intruders else 0
    v0 = gen.standard_normal((n0, d)) * math.sqrt(su.gamma_guess * T_TARGET / su.M)
    s_g = math.sqrt(2 * T_TARGET)
    s_0 = math.sqrt(T_TARGET * (1 + su.gamma_guess / su.M))
    gas = np.zeros((N, d + 1))  # [velocity, kick clock]
    gas[:, :d] = v
    intr = np.zeros((n0, 2 * d + 2))  # [velocity, position, clock, bridge variance]
    intr[:, :d] = v0
    return {
        "gas": gas, "intr": intr,
        "rng": rng_state(b["seed"]),
        "carry": np.array([0.0, 0.0, GMAX_SIGMAS * s_g, GMAX_SIGMAS * s_0, 0.0]),
        "counts": np.zeros(6, np.int64),
        "step": np.int64(0), "block": np.int64(0),
    }


def velocities(st: dict[str, np.ndarray], d: int) -> tuple[np.ndarray, np.ndarray]:
    """Views (gas, intruder) of the velocity columns of the state rows."""
    return st["gas"][:, :d], st["intr"][:, :d]


def positions(st: dict[str, np.ndarray], d: int) -> np.ndarray:
    """View of the intruders' position columns."""
    return st["intr"][:, d:2 * d]


def _paths(out: "str | Path | None", scene: Scene) -> dict[str, Path] | None:
    if out is None:
        return None
    root = Path(out) / scene.label()
    root.mkdir(parents=True, exist_ok=True)
    return {"root": root, "checkpoint": root / "checkpoint.npz",
            "csv": root / "timeseries.csv", "json": root / "result.json"}


def simulate(scene: "str | Path | Mapping[str, Any] | Scene", *,
             overrides: Mapping[str, Any] | None = None, out: "str | Path | None" = None,
             resume: bool = False, progress: bool = True,
             max_blocks: int | None = None) -> Result:
    """Run a single-point scene (path, built-in name, dict or Scene) and return its Result.

    out: directory for checkpoint.npz, timeseries.csv and result.json (written as the run
    goes). resume: continue from out's checkpoint (bit-identical to an uninterrupted run).
    max_blocks: stop after this many blocks in this call (time slicing; the Result then
    has complete=False and the checkpoint allows resumption).
    """
    sc = load_scene(scene, overrides)
    if sc.is_sweep:
        raise ValueError(f"scene {sc.name!r} declares a sweep over {sorted(sc.sweep)}; "
                         "run it with granseg.dsmc.run_campaign (or the CLI)")
    if sc.geometry != "homogeneous":  # slab / periodic-z: granseg.dsmc.slab_run
        from .slab_run import simulate_slab
        return simulate_slab(sc, out=out, resume=resume, progress=progress,
                             max_blocks=max_blocks)
    su = setup(sc)
    spec = spec_for(sc)
    kern = load(spec)
    paths = _paths(out, sc)
    scene_dict = sc.to_dict()
    if resume and paths and paths["checkpoint"].exists():
        st = checkpoint.load(paths["checkpoint"], scene_dict)
        ts = {k[3:]: list(st.pop(k)) for k in list(st) if k.startswith("ts_")}
    else:
        st = initial_state(sc, su)
        ts = {k: [] for k in TS_SCALARS}
        ts["msd"] = []
    total = su.n_equil + su.n_prod
    K = sc["observables"]["subensembles"]
    groups = np.arange(st["intr"].shape[0]) % K
    counts_g = np.bincount(groups, minlength=K) if spec.positions else None
    p = su.params
    se = su.steps_per_block * p[0]
    wall0 = time.perf_counter()
    last_ckpt = wall0
    ran = 0
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=total, initial=int(st["block"]), desc=sc.name, unit="block",
                   file=sys.stderr, delay=3.0, leave=False)
    try:
        while int(st["block"]) < total and (max_blocks is None or ran < max_blocks):
            blk = int(st["block"])
            prod = blk - su.n_equil
            if spec.positions and prod >= 0 and prod % su.blocks_per_segment == 0:
                positions(st, su.d)[:] = 0.0  # new MSD time origin
            step = kern.advance(su.steps_per_block, int(st["step"]), st["gas"], st["intr"],
                                st["rng"], st["carry"], st["counts"], p)
            kern.sync_all(step, st["gas"], st["intr"], st["rng"], p)
            st["step"] = np.int64(step)
            _remove_drift(*velocities(st, su.d))
            _record(ts, st, su, spec, step * p[0], groups, counts_g, K)
            if not spec.thermostat:  # free cooling: let the majorants follow the cooling
                T, T0 = ts["T"][-1], ts["T0"][-1]
                st["carry"][2] = min(st["carry"][2], GMAX_SIGMAS * math.sqrt(2 * T))
                if spec.intruders:
                    st["carry"][3] = min(st["carry"][3], GMAX_SIGMAS * math.sqrt(T + T0 / su.M))
            st["block"] = np.int64(blk + 1)
            ran += 1
            if bar is not None:
                bar.update(1)
            now = time.perf_counter()
            if paths and now - last_ckpt > sc["budget"]["checkpoint_every"]:
                _write_progress(paths, st, ts, scene_dict, su)
                last_ckpt = now
    finally:
        if bar is not None:
            bar.close()
    complete = int(st["block"]) >= total
    if paths:
        _write_progress(paths, st, ts, scene_dict, su)
    res = _statistics(sc, su, spec, st, ts, complete)
    res.kernel = kern.__name__
    res.wall_time = time.perf_counter() - wall0
    if paths and complete:
        tmp = paths["json"].with_suffix(".json.tmp")
        tmp.write_text(json.dumps(res.summary(), indent=2, sort_keys=True))
        os.replace(tmp, paths["json"])
    return res


def _remove_drift(v: np.ndarray, v0: np.ndarray) -> None:
    u = v.mean(axis=0)
    v -= u
    if v0.size:
        v0 -= u


def _record(ts, st, su: Setup, spec: KernelSpec, t, groups, counts_g, K) -> None:
    v, v0 = velocities(st, su.d)
    T, a2 = temperature_and_a2(v, 1.0)
    if v0.size:
        T0, a20 = temperature_and_a2(v0, su.M)
    else:
        T0, a20 = math.nan, math.nan
    c = st["counts"]
    row = dict(t=t, T=T, T0=T0, a2=a2, a2_0=a20, eloss=st["carry"][4], coll_gg=c[1],
               coll_ig=c[3], gmax=st["carry"][2], gmax0=st["carry"][3])
    for k, val in row.items():
        ts[k].append(val)
    if spec.positions:
        r = positions(st, su.d)
        r2 = np.einsum("ij,ij->i", r, r)
        ts["msd"].append(np.bincount(groups, weights=r2, minlength=K) / counts_g)


def _ts_arrays(ts) -> dict[str, np.ndarray]:
    out = {k: np.asarray(ts[k], dtype=float) for k in TS_SCALARS}
    msd = np.asarray(ts["msd"], dtype=float)
    out["msd"] = msd.reshape(len(ts["msd"]), -1) if msd.size else np.zeros((0, 0))
    return out


def _write_progress(paths, st, ts, scene_dict, su: Setup) -> None:
    arrs = _ts_arrays(ts)
    checkpoint.save(paths["checkpoint"], {**st, **{f"ts_{k}": v for k, v in arrs.items()}},
                    scene_dict)
    buf = io.StringIO()
    w = csv.writer(buf)
    cols = ["t", "phase", "T", "T0", "gamma", "a2", "a2_0", "zeta_star", "coll_gg", "coll_ig",
            "msd"]
    w.writerow(cols)
    n = arrs["t"].size
    se = su.steps_per_block * su.params[0]
    N = st["gas"].shape[0]
    e_prev = 0.0
    for i in range(n):
        T = arrs["T"][i]
        dE = arrs["eloss"][i] - e_prev
        e_prev = arrs["eloss"][i]
        zeta = dE / se / (0.5 * su.d * N * T) / math.sqrt(2 * T)
        msd = arrs["msd"][i].mean() if arrs["msd"].size else ""
        f = lambda x: repr(float(x))  # noqa: E731  (shortest round-trip text)
        w.writerow([f"{arrs['t'][i]:.6g}", "equil" if i < su.n_equil else "prod", f(T),
                    f(arrs["T0"][i]), f(arrs["T0"][i] / T), f(arrs["a2"][i]),
                    f(arrs["a2_0"][i]), f(zeta), int(arrs["coll_gg"][i]),
                    int(arrs["coll_ig"][i]), msd if msd == "" else f(msd)])
    tmp = paths["csv"].with_suffix(".csv.tmp")
    tmp.write_text(buf.getvalue())
    os.replace(tmp, paths["csv"])


def _statistics(sc: Scene, su: Setup, spec: KernelSpec, st, ts, complete: bool) -> Result:
    b, ob = sc["budget"], sc["observables"]
    arrs = _ts_arrays(ts)
    res = Result(scene=sc.to_dict(), seed=b["seed"], operators=spec.operators,
                 complete=complete, timeseries=arrs, steps=int(st["step"]))
    c = st["counts"]
    res.collisions = int(c[1] + c[3])
    res.acceptance = float((c[1] + c[3]) / max(1, c[0] + c[2]))
    res.exceedances = int(c[4] + c[5])
    res.zeta_star_gaussian = closures.zeta_star_gaussian(su.d, su.chi, sc.system()["alpha"])
    ne = su.n_equil
    n = arrs["t"].size
    if n <= ne:
        return res
    nb = b["batches"]
    se = su.steps_per_block * su.params[0]
    prod = slice(ne, n)
    T = arrs["T"][prod]
    res.T, res.T_err = batch_mean(T, nb)
    res.a2, res.a2_err = batch_mean(arrs["a2"][prod], nb)
    N, N0 = b["particles"], st["intr"].shape[0]
    tprod = (n - ne) * se
    nu = math.sqrt(2 * res.T)
    # per-particle collision frequencies, in units of nu at the measured T
    coll_gg = arrs["coll_gg"][n - 1] - (arrs["coll_gg"][ne - 1] if ne else 0.0)
    res.nu_coll_gas = float(2 * coll_gg / (N * tprod) / nu)
    if spec.energy_loss:  # zeta = (dE/dt)/((d/2) N T), zeta* = zeta/nu  (cf. (n5))
        e = np.diff(np.concatenate([[0.0], arrs["eloss"]]))[prod] / se
        res.zeta_star, res.zeta_star_err = batch_mean(e / (0.5 * su.d * N * T) / np.sqrt(2 * T),
                                                      nb)
    if spec.intruders:
        res.gamma, res.gamma_err = batch_ratio(arrs["T0"][prod], T, nb)
        res.a2_intruder, res.a2_intruder_err = batch_mean(arrs["a2_0"][prod], nb)
        coll_ig = arrs["coll_ig"][n - 1] - (arrs["coll_ig"][ne - 1] if ne else 0.0)
        res.nu_coll_intruder = float(coll_ig / (N0 * tprod) / nu)
    if spec.positions and arrs["msd"].shape[0] > ne:
        k = np.arange(n - ne)
        bps = su.blocks_per_segment
        seg = k // bps
        t_rel = (k % bps + 1) * se
        full = seg < (n - ne) // bps  # complete segments only
        slopes = msd_slopes(arrs["msd"][prod][full], t_rel[full], seg[full], ob["msd_fit_from"])
        if slopes.size:
            d_self = slopes.mean(axis=0) / (2 * su.d)  # d<|dr|^2>/dt = 2 d D_self  (E4)
            # D0* = (m0^2 nu/(rho T)) D0 = (m0 nu/T) D_self, with nu = sqrt(2T) (E4)
            dstar = su.M * nu / res.T * d_self
            res.D_self = float(d_self.mean())
            res.D0_star = float(dstar.mean())
            rel = dstar.std(ddof=1) / math.sqrt(dstar.size) / res.D0_star
            res.D0_star_err = float(res.D0_star * math.hypot(rel, 0.5 * res.T_err / res.T))
    return res
