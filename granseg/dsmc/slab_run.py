"""Run a slab (or periodic-z) scene: set-up, block loop, profiles, Lambda with errors.

Units (docs/DSMC.md, "Slab"): m = sigma = 1, mean number density n_ref = 1, so the mean free
path of the mean density is lambda_ref = 1/(sqrt(2) B_d); times in 1/nu at (n, T) = (1, 1/2).
The cross-section A of the slab is fixed by n_ref: A = N/L, a cell's volume A dz.

Each block: ``advance`` (sort, per cell: half kick, interleaved collisions, half kick; free
flight with the walls), one snapshot ``sample`` of the per-cell sums. The cumulative
tallies (energy crossing the planes, collisional energy loss, collisions per cell) and the
snapshot sums are accumulated into ``budget.batches`` contiguous production batches; every
error is the spread of the batch values (delete-one-batch jackknife for fitted numbers).
"""
from __future__ import annotations

import csv
import io
import json
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import scipy.linalg

from .. import coefficients, thermal_diffusion_factor
from ..gas_transport import contact_distance, mass_ratio
from ..parameters import COMPARE_ORDERS
from ..reference_state import reference_state
from . import checkpoint, enskog_slab
from .outputs import RunFiles, _replace, write_result
from .rng import rng_state
from .scene import Scene
from .setup import GMAX_SIGMAS, T_TARGET, solid_angle_factor
from .slab_kernels import SlabSpec, load
from .slab_layout import CELL, COUNTS, PARAMS, PROFILE, TALLY
from .statistics import CorrelatedError, correlated_mean_error, json_summary

#: Enskog slab: the bulk also starts this many sigma12 from each wall. An intruder within
#: sigma12 of a wall has gas partners on one side only and is pushed onto it; the adsorbed
#: layer and the depleted shell behind it span ~1.5 sigma12 (measured at phi = 0.2,
#: sigma0/sigma = 2: residuals of ln(n0/n) from the bulk line <= 0.01 beyond 1.5 sigma12,
#: -0.25 at 0.9 sigma12; docs/FINDINGS.md F24), whatever the local mean free path.
WALL_LAYER_SIGMA12 = 1.5


def spec_for(scene: Scene) -> SlabSpec:
    """Which operators the slab scene calls for."""
    sy, ef, ob, b = scene.system(), scene["effects"], scene["observables"], scene["budget"]
    return SlabSpec(
        d=int(sy["d"]),
        thermostat=bool(ef["thermostat"] and sy["alpha"] < 1.0),
        intruders=bool(ob["gamma"] and b["intruders"] > 0),
        gravity=bool(scene["field"]["g"] > 0),
        walls=scene.geometry == "slab",
        enskog=scene.dense,
    )


@dataclass(frozen=True)
class SlabSetup:
    """The numbers a slab scene implies."""

    d: int
    M: float
    ncell: int
    L: float
    dz: float
    area: float
    lam_ref: float
    params: np.ndarray
    steps_per_block: int
    n_equil: int
    n_prod: int
    zeta_star: float  # (n5) of the reference state
    gamma_ref: float  # (n4.1)
    phi: float = 0.0  # solid fraction at n_ref (> 0: spatial Enskog collisions)
    vcell: float = 1.0  # a cell's volume (n_ref = 1)


def setup(scene: Scene) -> SlabSetup:
    sy, b, geo, w = scene.system(), scene["budget"], scene["geometry"], scene["walls"]
    d, M, om = int(sy["d"]), sy["M"], sy["omega"]
    enskog = scene.dense
    phi = float(sy["phi"]) if enskog else 0.0
    ref = reference_state(d, M, om, phi, sy["alpha"], sy["alpha0"])
    Bd = solid_angle_factor(d)
    lam = 1.0 / (math.sqrt(2.0) * Bd)
    L = geo["length"] * lam
    ncell = geo["cells"]
    dz = L / ncell
    N = b["particles"]
    area = N / L  # n_ref = 1
    vcell = area * dz
    dt = b["dt"]
    sigma12 = contact_distance(om)
    p = np.zeros(len(PARAMS))
    p[PARAMS["dt"]] = dt
    p[PARAMS["L"]] = L
    p[PARAMS["cgg"]] = 0.5 * Bd * dt / vcell
    p[PARAMS["cig"]] = Bd * sigma12 ** (d - 1) * dt / vcell
    p[PARAMS["alpha"]] = sy["alpha"]
    p[PARAMS["alpha0"]] = sy["alpha0"]
    p[PARAMS["mu"]] = mass_ratio(M)
    p[PARAMS["M"]] = M
    p[PARAMS["T_bottom"]] = w["T_bottom"]
    p[PARAMS["T_top"]] = w["T_top"]
    p[PARAMS["g"]] = scene["field"]["g"]
    if enskog:
        enskog_slab.configure(p, scene, vcell)
    spb = max(1, round(b["sample_every"] / dt))
    se = spb * dt
    return SlabSetup(d=d, M=M, ncell=ncell, L=L, dz=dz, area=area, lam_ref=lam, params=p,
                     steps_per_block=spb, n_equil=round(b["equilibration"] / se),
                     n_prod=max(b["batches"], round(b["duration"] / se)),
                     zeta_star=ref.zeta_star, gamma_ref=ref.gamma, phi=phi, vcell=vcell)


def _initial_profile(scene: Scene, su: SlabSetup) -> tuple[np.ndarray, np.ndarray]:
    """Cell centres' T and relative density of the starting state: T of the elastic
    walls' conduction profile and n T uniform (periodic: T = 1/2, n uniform)."""
    zc = (np.arange(su.ncell) + 0.5) * su.dz
    if scene.geometry == "periodic":
        return np.full(su.ncell, T_TARGET), np.ones(su.ncell)
    w = scene["walls"]
    # conduction with kappa ~ sqrt(T) and a uniform flux: T^(3/2) linear in z
    tb, tt = w["T_bottom"] ** 1.5, w["T_top"] ** 1.5
    T = (tb + (tt - tb) * zc / su.L) ** (2.0 / 3.0)
    n = 1.0 / T
    return T, n / n.mean()


def initial_state(scene: Scene, su: SlabSetup, spec: SlabSpec) -> dict[str, np.ndarray]:
    b = scene["budget"]
    d, N = su.d, b["particles"]
    N0 = b["intruders"] if spec.intruders else 0
    gen = np.random.default_rng(b["seed"])
    Tc, nc = _initial_profile(scene, su)
    cdf = np.concatenate([[0.0], np.cumsum(nc)])
    cdf /= cdf[-1]

    def place(n: int, m: float, tfac: float) -> np.ndarray:
        u = gen.random(n)
        c = np.clip(np.searchsorted(cdf, u, side="right") - 1, 0, su.ncell - 1)
        z = (c + gen.random(n)) * su.dz
        rows = np.empty((n, d + 1))
        rows[:, :d] = gen.standard_normal((n, d)) * np.sqrt(tfac * Tc[c] / m)[:, None]
        rows[:, d] = z
        return rows

    gas = place(N, 1.0, 1.0)
    intr = place(N0, su.M, su.gamma_ref)
    cells = np.zeros((su.ncell, len(CELL)))
    cells[:, CELL["gmax"]] = GMAX_SIGMAS * np.sqrt(2.0 * Tc)
    cells[:, CELL["gmax0"]] = GMAX_SIGMAS * np.sqrt(Tc * (1.0 + su.gamma_ref / su.M))
    if spec.thermostat:  # start from (n5) at the initial profile; see _update_thermostat
        cells[:, CELL["xi2"]] = _xi2_n5(su, nc, Tc)
    nb = b["batches"]
    st = {
        "gas": gas, "intr": intr, "rng": rng_state(b["seed"]), "cells": cells,
        "tally": np.zeros((su.ncell + 1, len(TALLY))),
        "counts": np.zeros(len(COUNTS), np.int64),
        "step": np.int64(0), "block": np.int64(0),
        # production accumulators per batch: snapshot sums, tally increments, samples, time
        "acc_prof": np.zeros((nb, su.ncell, len(PROFILE))),
        "acc_tally": np.zeros((nb, su.ncell + 1, len(TALLY))),
        "acc_n": np.zeros((nb, 2)),  # [samples, time]
        # the thermostat's measuring window: energy loss, density samples, samples, time
        "win_loss": np.zeros(su.ncell), "win_n": np.zeros(su.ncell), "win": np.zeros(2),
    }
    if spec.enskog:
        enskog_slab.start(st, nc, scene)
    return st


def _xi2_n5(su: SlabSetup, n: np.ndarray, T: np.ndarray) -> np.ndarray:
    """xi^2 = zeta T/m with zeta = zeta*(n5) nu, nu = n sigma^(d-1) sqrt(2T/m)."""
    return su.zeta_star * n * np.sqrt(2.0 * T) * T


def _work(su: SlabSetup, st: dict[str, np.ndarray]) -> tuple[tuple[np.ndarray, ...], ...]:
    """Scratch arrays of the kernel: (cell index, cell offsets) per species, row buffers."""
    N, N0 = st["gas"].shape[0], st["intr"].shape[0]
    i = np.int64
    return ((np.zeros(N, i), np.zeros(su.ncell + 1, i), np.zeros(N0, i),
             np.zeros(su.ncell + 1, i)), (np.empty_like(st["gas"]), np.empty_like(st["intr"])))


def _update_thermostat(scene: Scene, su: SlabSetup, st, blk: int, loss: np.ndarray,
                       nsum: np.ndarray, tblock: float) -> None:
    """Local energy balance (slab, equilibration only): xi^2(z) = 2 P(z)/(d N(z) m) from the
    *measured* collisional loss P of each cell over the current window, so that heating
    equals cooling cell by cell and the steady heat flux is uniform. The window restarts at
    1/4 and 1/2 of the equilibration (forgetting the transient); xi^2 is frozen in
    production. The periodic box keeps xi^2 = zeta*(n5) nu T at n = 1, T = 1/2, as the
    homogeneous DSMC does (there the local balance would leave T free to wander)."""
    if scene.geometry != "slab":
        return
    if blk in (su.n_equil // 4, su.n_equil // 2):
        st["win_loss"][:] = 0.0
        st["win_n"][:] = 0.0
        st["win"][:] = 0.0
    st["win_loss"] += loss
    st["win_n"] += nsum
    st["win"] += (1.0, tblock)
    nbar = st["win_n"] / st["win"][0]
    ok = nbar > 0.5
    xi2 = st["cells"][:, CELL["xi2"]]
    xi2[ok] = 2.0 * st["win_loss"][ok] / st["win"][1] / (su.d * nbar[ok])


def _remove_drift(st, d: int) -> None:
    """Periodic box with thermostat: the kicks do not conserve momentum, so the gas mean
    velocity u random-walks (Var u = xi^2 t/N) and would read as heat; subtract it from both
    species (a Galilean shift: relative velocities, hence collisions, unchanged), as the
    homogeneous DSMC does. Between walls the walls hold the frame and nothing is removed."""
    u = st["gas"][:, :d].mean(axis=0)
    st["gas"][:, :d] -= u
    st["intr"][:, :d] -= u


def _reposition_intruders(st, su: SlabSetup, seed: int, prof: np.ndarray,
                          lam0: float) -> None:
    """Half-way through the equilibration, put every intruder at the place of a gas
    particle (velocity: that particle's, scaled to T0 = gamma T), drawn with weight
    T(z)^(-lam0) (T of the current snapshot's cell), so that n0 ~ n T^(-lam0). The gas
    relaxes to its steady profile by sound and conduction, the tracers only by diffusion,
    over ~L^2/(pi^2 D) (~50-150/nu for heavy intruders in the shipped slab): starting them
    from the relaxed gas profile tilted by a guess lam0 of Lambda leaves only the error of
    the guess to relax. Whether it has relaxed is tested on the production run (the
    Lambda of its first and last thirds, see _fit_lambda)."""
    d = su.d
    gen = np.random.default_rng([seed, 1])
    F = PROFILE
    with np.errstate(invalid="ignore", divide="ignore"):
        Tc = (prof[:, F["v2"]] - prof[:, F["vz"]] ** 2 / prof[:, F["n"]]) / (d * prof[:, F["n"]])
    Tc = np.where(np.isfinite(Tc) & (Tc > 0), Tc, np.nanmean(Tc[Tc > 0]))
    cell = np.minimum((st["gas"][:, d] / su.dz).astype(np.int64), su.ncell - 1)
    w = Tc[cell] ** (-lam0)
    pick = gen.choice(st["gas"].shape[0], st["intr"].shape[0], p=w / w.sum())
    st["intr"][:, d] = st["gas"][pick, d]
    st["intr"][:, :d] = st["gas"][pick, :d] * math.sqrt(su.gamma_ref / su.M)


@dataclass
class SlabResult:
    """Statistics of one slab run (one standard error) and its profiles."""

    scene: dict[str, Any]
    seed: int
    operators: list[str]
    complete: bool
    kernel: str = ""
    Lambda: float = math.nan
    Lambda_err: float = math.nan
    Lambda_status: str = "not measured"
    curvature: float = math.nan
    curvature_err: float = math.nan
    Lambda_first: float = math.nan  # Lambda of the first and last thirds of the production
    Lambda_first_err: float = math.nan
    Lambda_last: float = math.nan
    Lambda_last_err: float = math.nan
    #: Lambda of each production batch alone (its relaxation trace: a start that is not yet
    #: forgotten shows as a drift; the batches are budget.batches equal parts of the run)
    Lambda_trace: list[float] = field(default_factory=list)
    Lambda_theory: dict[str, float] = field(default_factory=dict)
    #: Lambda's error (statistics.correlated_mean_error over the batches): the correlation
    #: time used (1/nu: the larger of the data's and the profile's slowest mode,
    #: intruder_mode_time), that mode time, the effective independent blocks of the
    #: production, and '' or why the error is not reliable (< 8 blocks)
    Lambda_tau: float = math.nan
    Lambda_tau_mode: float = math.nan
    Lambda_blocks: float = math.nan
    Lambda_error_flag: str = ""
    phi_bulk: float = 0.0  # solid fraction at the bulk's mean density (theory evaluated there)
    T: float = math.nan  # density-weighted mean over the bulk (periodic: the whole box)
    T_err: float = math.nan
    gamma: float = math.nan
    gamma_err: float = math.nan
    gamma_theory: float = math.nan
    gstar: float = math.nan
    gstar_err: float = math.nan
    dlnT: float = math.nan  # ln T(bottom of bulk) - ln T(top of bulk)
    lambda_grad_max: float = math.nan  # max over the bulk of lambda |d ln T/dz|
    bulk: tuple[float, float] = (math.nan, math.nan)  # z range in lambda_ref
    q_wall_bottom: float = math.nan
    q_wall_top: float = math.nan
    q_planes: float = math.nan
    q_planes_err: float = math.nan
    q_snapshot: float = math.nan
    q_snapshot_err: float = math.nan
    kappa: float = math.nan  # elastic: -q/(sqrt(T) dT/dz) fitted in the bulk
    kappa_err: float = math.nan
    # elastic, spatial Enskog collisions (d = 3): kappa over the Enskog value at the local
    # phi(z) (granseg.dsmc.enskog_slab.conductivity_ratio)
    kappa_enskog_ratio: float = math.nan
    kappa_enskog_ratio_err: float = math.nan
    nu_coll_gas: float = math.nan  # collisions per particle, units of the local nu
    nu_coll_intruder: float = math.nan
    collisions: int = 0
    acceptance: float = math.nan
    exceedances: int = 0
    steps: int = 0
    wall_time: float = 0.0
    profiles: dict[str, np.ndarray] = field(default_factory=dict, repr=False)

    def summary(self) -> dict[str, Any]:
        """Everything but the profiles, JSON-ready."""
        return json_summary(self, "profiles")


def _profiles_csv(files: RunFiles) -> Path:
    return files.root / "profiles.csv"


def _load_or_extend(path, scene: dict, su: SlabSetup) -> dict[str, np.ndarray]:
    """The checkpoint's state for `scene`, or, when the checkpoint's scene differs only by a
    shorter production (budget.duration and budget.batches in the same proportion, so the
    batches are equally long), that state with empty batches appended: the production then
    continues where it stopped, and the extended run is bit-identical to one run at the
    longer budget from the start (the batch of a block, block * batches // n_prod, is the
    same in both). Anything else: checkpoint.load's ValueError."""
    old = checkpoint.scene_of(path)
    new = json.loads(json.dumps(scene, sort_keys=True))

    def rest(s: dict) -> dict:
        return {**s, "budget": {k: v for k, v in s["budget"].items()
                                if k not in ("duration", "batches")}}

    if old == new or rest(old) != rest(new):
        return checkpoint.load(path, scene)
    nb0, nb = old["budget"]["batches"], new["budget"]["batches"]
    n_prod0 = max(nb0, round(old["budget"]["duration"] / (su.steps_per_block
                                                           * su.params[PARAMS["dt"]])))
    if nb < nb0 or nb * n_prod0 != nb0 * su.n_prod:
        raise ValueError(
            f"budget.batches = {nb} cannot extend the checkpoint's {nb0} batches of "
            f"{n_prod0} blocks; allowed: a run extended keeps the batch length "
            f"(budget.duration = {old['budget']['duration']:g} * batches / {nb0})")
    st = checkpoint.load(path, old)
    for k in ("acc_prof", "acc_tally", "acc_n"):
        a = st[k]
        st[k] = np.concatenate([a, np.zeros((nb - nb0,) + a.shape[1:])])
    return st


def simulate_slab(sc: Scene, *, out=None, resume: bool = False, progress: bool = True,
                  max_blocks: int | None = None) -> SlabResult:
    """Run a single-point slab scene (see granseg.dsmc.simulate for the arguments)."""
    from .run import progress_bar  # run imports this module lazily: no cycle at import
    su = setup(sc)
    spec = spec_for(sc)
    kern = load(spec)
    paths = None if out is None else RunFiles.for_scene(out, sc)
    scene_dict = sc.to_dict()
    if resume and paths and paths.checkpoint.exists():
        st = _load_or_extend(paths.checkpoint, scene_dict, su)
    else:
        st = initial_state(sc, su, spec)
    work = _work(su, st)
    prof = np.zeros((su.ncell, len(PROFILE)))
    p = su.params
    se = su.steps_per_block * p[PARAMS["dt"]]
    total = su.n_equil + su.n_prod
    nb = sc["budget"]["batches"]
    wall0 = time.perf_counter()
    last = wall0
    ran = 0
    bar = progress_bar(sc, total, int(st["block"])) if progress else None
    try:
        while int(st["block"]) < total and (max_blocks is None or ran < max_blocks):
            blk = int(st["block"])
            before = st["tally"].copy()
            step = kern.advance(su.steps_per_block, int(st["step"]), st["gas"], st["intr"],
                                st["rng"], st["cells"], st["tally"], st["counts"], p, *work)
            st["step"] = np.int64(step)
            if not spec.walls and spec.thermostat:
                _remove_drift(st, su.d)
            prof[:] = 0.0
            kern.sample(st["gas"], st["intr"], su.ncell, su.L, prof)
            if spec.enskog:
                enskog_slab.update(st, prof[:, PROFILE["n"]], su.vcell, se, sc)
            inc = st["tally"] - before
            if blk < su.n_equil:
                if spec.intruders and blk == su.n_equil // 2:
                    _reposition_intruders(st, su, sc["budget"]["seed"], prof,
                                          sc["geometry"]["intruder_start_lambda"])
                if spec.thermostat:
                    _update_thermostat(sc, su, st, blk, inc[:su.ncell, TALLY["eloss"]],
                                       prof[:, PROFILE["n"]], se)
            else:
                k = (blk - su.n_equil) * nb // su.n_prod
                st["acc_prof"][k] += prof
                st["acc_tally"][k] += inc
                st["acc_n"][k] += (1.0, se)
            st["block"] = np.int64(blk + 1)
            ran += 1
            if bar is not None:
                bar.update(1)
            now = time.perf_counter()
            if paths and now - last > sc["budget"]["checkpoint_every"]:
                _write_progress(paths, st, scene_dict, sc, su, spec)
                last = now
    finally:
        if bar is not None:
            bar.close()
    complete = int(st["block"]) >= total
    res = statistics(sc, su, spec, st, complete)
    res.kernel = kern.__name__
    res.wall_time = time.perf_counter() - wall0
    if paths:
        _write_progress(paths, st, scene_dict, sc, su, spec, res)
        if complete:
            write_result(paths, res)
    return res


# ----------------------------------------------------------------------------------------
# Statistics
# ----------------------------------------------------------------------------------------
def cell_profiles(su: SlabSetup, prof: np.ndarray, tal: np.ndarray, nsamp: float,
                  tprod: float) -> dict[str, np.ndarray]:
    """Profiles from summed snapshots (nsamp of them) and tally increments over tprod.

    n, n0 number densities; T = m <(v - u)^2>/d with u along z; T0 likewise with m0 = M;
    p = n T; pzz = n m <v_z^2>; q_snapshot = (1/2) sum m v^2 v_z / V (cell sample); q_planes
    the energy crossing each plane per unit area and time; loss the collisional loss power
    per volume; nu_gg, nu_ig collisions per gas particle / intruder per unit time."""
    F, d, M = PROFILE, su.d, su.M
    V = su.area * su.dz
    N = prof[:, F["n"]]
    N0 = prof[:, F["n0"]]
    with np.errstate(invalid="ignore", divide="ignore"):
        T = (prof[:, F["v2"]] - prof[:, F["vz"]] ** 2 / N) / (d * N)
        T0 = M * (prof[:, F["v02"]] - prof[:, F["v0z"]] ** 2 / N0) / (d * N0)
        out = {
            "n": N / nsamp / V, "n0": N0 / nsamp / V, "T": T, "T0": T0, "gamma": T0 / T,
            "p": N / nsamp / V * T, "pzz": prof[:, F["vz2"]] / nsamp / V,
            "q_snapshot": 0.5 * prof[:, F["v2vz"]] / nsamp / V,
            "a2": d / (d + 2) * (prof[:, F["v4"]] / N) / (prof[:, F["v2"]] / N) ** 2 - 1.0,
            "q_planes": tal[:, TALLY["eflux"]] / (su.area * tprod),
            # z-momentum moved across each plane by (spatial Enskog) collisions
            "pzz_coll": tal[:, TALLY["pzz_coll"]] / (su.area * tprod),
            "loss": tal[:-1, TALLY["eloss"]] / (V * tprod),
            "nu_gg": 2.0 * tal[:-1, TALLY["coll_gg"]] / (N / nsamp) / tprod,
            "nu_ig": tal[:-1, TALLY["coll_ig"]] / (N0 / nsamp) / tprod,
        }
    return out


def _fit(x: np.ndarray, y: np.ndarray, deg: int) -> np.ndarray:
    return np.polynomial.polynomial.polyfit(x - x.mean(), y, deg)


def _jackknife(values: np.ndarray) -> float:
    """Standard error from delete-one-batch values."""
    k = values.size
    return float(np.sqrt((k - 1) / k * np.sum((values - values.mean()) ** 2)))


def _blocked_error(estimate, P, Tl, An, su: SlabSetup) -> float:
    """Standard error of estimate(profiles) over the production batches: the error of
    `_batch_error` (see there) without a physical floor on the correlation time."""
    return _batch_error(estimate, P, Tl, An, su).error


def _pseudo_values(estimate, P, Tl, An, su: SlabSetup) -> np.ndarray:
    """The jackknife pseudo-values of estimate(profiles) over the batches,
    k est(all) - (k - 1) est(all but batch i): for a mean these are the batch values
    themselves, for a fitted number their linearisation, and their plain variance/k is the
    delete-one jackknife's. Shape (k,), or (k, m) when estimate returns m numbers (one pass
    over the leave-one-out profiles serves all of them)."""
    k = P.shape[0]
    tot = (P.sum(0), Tl.sum(0), An.sum(0))
    full = np.asarray(estimate(cell_profiles(su, *tot[:2], tot[2][0], tot[2][1])), float)
    loo = np.array([estimate(cell_profiles(su, tot[0] - P[i], tot[1] - Tl[i],
                                           tot[2][0] - An[i, 0], tot[2][1] - An[i, 1]))
                    for i in range(k)], dtype=float)
    return k * full - (k - 1) * loo


def _batch_error(estimate, P, Tl, An, su: SlabSetup, tau_floor: float = 0.0) -> CorrelatedError:
    """The error of estimate(profiles) from the series of its jackknife pseudo-values over
    the batches (`_pseudo_values`). The series is correlated over the slowest mode of the
    profile, which may exceed the batches many times (docs/FINDINGS.md F18), so its error
    comes from Sokal's windowed autocorrelation time (statistics.correlated_mean_error),
    with tau_floor (in batches) as a lower bound on that time and the effective number of
    independent blocks reported: a run with fewer than MIN_EFFECTIVE_BLOCKS is flagged."""
    return correlated_mean_error(_pseudo_values(estimate, P, Tl, An, su), tau_floor)


def intruder_mode_time(pr, sy, su: SlabSetup) -> float:
    """Slowest relaxation time (1/nu) of the intruder density profile between the walls.

    The tracers diffuse in the measured steady state: dn0/dt = d/dz[D n0_eq d/dz(n0/n0_eq)]
    with zero flux at the walls, n0_eq the measured mean profile (wall layers included) and
    D = D_self = D0* T/(m0 nu) at each cell (E4), nu = n sigma^(d-1) sqrt(2T/m), D0* of the
    theory (second Sonine) at the cell's solid fraction. The time is the inverse of the
    smallest nonzero eigenvalue of that operator on the cells. It bounds the correlation
    time of anything read from the profile (a sum of decaying modes), and is what a
    profile-based error needs when the batches are shorter (F18): L^2/(pi^2 D) for a flat
    profile; at phi = 0.2 the intruders pile up at the walls and it is ~4x that (F24)."""
    n, T = np.asarray(pr["n"], float), np.asarray(pr["T"], float)
    n0 = np.asarray(pr["n0"], float)
    if not (np.all(np.isfinite(n)) and np.all(np.isfinite(T)) and np.all(n > 0)):
        return math.nan
    phis = su.phi * n
    nodes = np.linspace(phis.min(), phis.max(), 7) if su.phi > 0 else np.zeros(1)
    d0 = np.array([float(coefficients(d=su.d, M=su.M, omega=sy["omega"], phi=float(ph),
                                      alpha=sy["alpha"], alpha0=sy["alpha0"], order=2).D0_star)
                   for ph in nodes])
    D = np.interp(phis, nodes, d0) * T / (su.M * n * np.sqrt(2.0 * T))
    w = np.clip(np.where(np.isfinite(n0), n0, 0.0), 1e-3 * np.nanmax(n0), None)
    w = w / w.mean()
    c = 0.5 * (D[1:] + D[:-1]) * np.sqrt(w[1:] * w[:-1]) / su.dz ** 2
    A = np.diag(np.concatenate([c, [0.0]]) + np.concatenate([[0.0], c]))
    A -= np.diag(c, 1) + np.diag(c, -1)
    ev = scipy.linalg.eigh(A, np.diag(w), eigvals_only=True, subset_by_index=[1, 1])
    return float(1.0 / ev[0])


def statistics(sc: Scene, su: SlabSetup, spec: SlabSpec, st, complete: bool) -> SlabResult:
    b, sy, geo = sc["budget"], sc.system(), sc["geometry"]
    res = SlabResult(scene=sc.to_dict(), seed=b["seed"], operators=spec.operators,
                     complete=complete, steps=int(st["step"]))
    c = st["counts"]
    coll = st["tally"][:-1, TALLY["coll_gg"]].sum() + st["tally"][:-1, TALLY["coll_ig"]].sum()
    res.collisions = int(coll)
    res.acceptance = float(coll / max(1, c[COUNTS["cand_gg"]] + c[COUNTS["cand_ig"]]))
    res.exceedances = int(c[COUNTS["exceed_gg"]] + c[COUNTS["exceed_ig"]])
    res.gamma_theory = su.gamma_ref if spec.thermostat else 1.0
    acc_n = st["acc_n"]
    used = acc_n[:, 0] > 0
    if used.sum() < 2:
        return res
    P, Tl, An = st["acc_prof"][used], st["acc_tally"][used], acc_n[used]
    k = P.shape[0]
    pooled = cell_profiles(su, P.sum(0), Tl.sum(0), An[:, 0].sum(), An[:, 1].sum())
    per = [cell_profiles(su, P[i], Tl[i], An[i, 0], An[i, 1]) for i in range(k)]
    prof = dict(pooled)
    for key in pooled:
        prof[key + "_err"] = np.std([q[key] for q in per], axis=0, ddof=1) / math.sqrt(k)
    zc = (np.arange(su.ncell) + 0.5) * su.dz
    prof["z"] = zc / su.lam_ref
    prof["z_planes"] = np.arange(su.ncell + 1) * su.dz / su.lam_ref
    lam = su.lam_ref / pooled["n"]  # local mean free path (n_ref = 1)
    prof["lambda"] = lam / su.lam_ref
    res.profiles = prof
    # collision frequencies per particle in units of the local nu = n sigma^(d-1) sqrt(2T/m)
    nu_loc = pooled["n"] * np.sqrt(2.0 * pooled["T"])
    res.nu_coll_gas = float(np.nansum(pooled["nu_gg"] / nu_loc * pooled["n"])
                            / np.nansum(pooled["n"]))
    if spec.intruders:
        res.nu_coll_intruder = float(np.nansum(pooled["nu_ig"] / nu_loc * pooled["n0"])
                                     / np.nansum(pooled["n0"]))
    # ---- the bulk: bulk_margin local mean free paths (at the wall cells, where the gas is
    # rarest nearby) and intruder_margin intruder relaxation lengths from each wall
    if spec.walls:
        lo = geo["bulk_margin"] * lam[0]
        hi = geo["bulk_margin"] * lam[-1]
        if spec.intruders:
            ell0 = _intruder_length(pooled, sy, su)
            lo = max(lo, geo["intruder_margin"] * ell0[0])
            hi = max(hi, geo["intruder_margin"] * ell0[-1])
            if spec.enskog:  # the intruders' wall layer (docs/FINDINGS.md F24)
                wall = WALL_LAYER_SIGMA12 * contact_distance(sy["omega"]) \
                    * enskog_slab.reduced_diameter(su.d, su.phi)
                lo, hi = max(lo, wall), max(hi, wall)
        bulk = (zc >= lo) & (zc <= su.L - hi)
    else:
        bulk = np.ones(su.ncell, bool)
    if su.phi > 0 and bulk.any():  # Enskog: the theory at the bulk's mean solid fraction
        res.phi_bulk = float(su.phi * np.mean(pooled["n"][bulk]))
        if spec.thermostat:
            res.gamma_theory = reference_state(su.d, su.M, sy["omega"], res.phi_bulk,
                                               sy["alpha"], sy["alpha0"]).gamma
    res.bulk = (float(zc[bulk].min() / su.lam_ref), float(zc[bulk].max() / su.lam_ref)) \
        if bulk.any() else res.bulk
    if bulk.sum() < 4:
        res.Lambda_status = "not measured: the bulk is empty (slab too short for the margins)"
        return res
    # ---- heat flux: walls, planes in the bulk, cell snapshots in the bulk
    if spec.walls:
        q = pooled["q_planes"]
        res.q_wall_bottom, res.q_wall_top = float(q[0]), float(q[-1])
        pb = np.zeros(su.ncell + 1, bool)
        pb[1:][bulk] = True
        res.q_planes = float(q[pb].mean())
        res.q_planes_err = float(np.std([x["q_planes"][pb].mean() for x in per], ddof=1)
                                 / math.sqrt(k))
        res.q_snapshot = float(pooled["q_snapshot"][bulk].mean())
        res.q_snapshot_err = float(np.std([x["q_snapshot"][bulk].mean() for x in per], ddof=1)
                                   / math.sqrt(k))
        lnT = np.log(pooled["T"][bulk])
        res.dlnT = float(lnT[0] - lnT[-1])
        slope = _fit(zc[bulk], lnT, 1)[1]
        res.lambda_grad_max = float(np.max(lam[bulk]) * abs(slope))

        def kappa(pr) -> float:
            # q = -kappa' sqrt(T) dT/dz = -(2/3) kappa' d(T^(3/2))/dz: slope of T^(3/2)
            s = _fit(zc[bulk], pr["T"][bulk] ** 1.5, 1)[1]
            return float(-1.5 * pr["q_planes"][pb].mean() / s)

        if not spec.thermostat:
            res.kappa = kappa(pooled)
            res.kappa_err = _blocked_error(kappa, P, Tl, An, su)
            if spec.enskog and su.d == 3:
                def kratio(pr) -> float:
                    return enskog_slab.conductivity_ratio(su.phi, pr, bulk, pb, su.dz)

                res.kappa_enskog_ratio = kratio(pooled)
                res.kappa_enskog_ratio_err = _blocked_error(kratio, P, Tl, An, su)
    def tmean(pr) -> float:
        w = pr["n"][bulk]
        return float(np.sum(w * pr["T"][bulk]) / np.sum(w))

    res.T = tmean(pooled)
    res.T_err = _blocked_error(tmean, P, Tl, An, su)
    if spec.intruders:
        def gam(pr) -> float:
            w = pr["n0"][bulk]
            return float(np.sum(w * pr["gamma"][bulk]) / np.sum(w))

        res.gamma = gam(pooled)
        res.gamma_err = _blocked_error(gam, P, Tl, An, su)
    if spec.intruders and spec.walls:
        _fit_lambda(res, pooled, (P, Tl, An), bulk, zc, sc, su)
    return res


def _intruder_length(pr, sy, su: SlabSetup) -> np.ndarray:
    """The intruder's velocity persistence length sqrt(T0/m0)/nu_v per cell, with nu_v =
    nu_coll,0 mu (1 + alpha0)/2 its momentum relaxation rate (the mean impulse of a hard-sphere
    collision is mu (1 + alpha0) g/2): over this length an intruder still remembers the wall."""
    mu = mass_ratio(su.M)
    nu_v = pr["nu_ig"] * mu * (1.0 + sy["alpha0"]) / 2.0
    with np.errstate(invalid="ignore", divide="ignore"):
        ell = np.sqrt(np.abs(pr["T0"]) / su.M) / nu_v
    ell[~np.isfinite(ell)] = su.L
    return ell


def _fit_lambda(res: SlabResult, pooled, batches, bulk, zc, sc: Scene, su: SlabSetup) -> None:
    """Lambda from (1): -Lambda d ln T = d ln(n0/n), a straight-line fit of ln(n0/n) against
    ln T over the bulk cells. 'Not measured' when the intruder profile is still relaxing
    (the Lambda of the first and last thirds of the production differ by > 3 standard
    errors) or when a quadratic term is significant (> 3 standard errors: not linear
    response, or not relaxed)."""
    sy = sc.system()

    def lin(pr):
        x, y = np.log(pr["T"][bulk]), np.log(pr["n0"][bulk] / pr["n"][bulk])
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
            return math.nan, math.nan
        return -_fit(x, y, 1)[1], _fit(x, y, 2)[2]

    def gst(pr):
        # g* = rho g/(n dT/dz) = m g/(dT/dz), dT/dz from a line through the bulk
        return sc["field"]["g"] / _fit(zc[bulk], pr["T"][bulk], 1)[1]

    lam, curv = lin(pooled)
    res.Lambda, res.curvature = float(lam), float(curv)
    P, Tl, An = batches
    res.Lambda_tau_mode = intruder_mode_time(pooled, sy, su)
    tb = float(An[:, 1].mean())  # batch length (1/nu)
    floor = res.Lambda_tau_mode / tb if np.isfinite(res.Lambda_tau_mode) else 0.0
    pv = _pseudo_values(lin, *batches, su)  # columns: Lambda, curvature
    e = correlated_mean_error(pv[:, 0], floor)
    res.Lambda_err, res.Lambda_tau, res.Lambda_blocks = e.error, e.tau * tb, e.blocks
    res.Lambda_error_flag = e.flag
    res.curvature_err = correlated_mean_error(pv[:, 1], floor).error
    res.gstar = float(gst(pooled))
    res.gstar_err = _blocked_error(gst, *batches, su)
    res.Lambda_trace = [float(lin(cell_profiles(su, P[i], Tl[i], An[i, 0], An[i, 1]))[0])
                        for i in range(P.shape[0])]
    k3 = P.shape[0] // 3
    if k3 >= 2:
        parts = []
        for sl in (slice(0, k3), slice(P.shape[0] - k3, P.shape[0])):
            p3, t3, a3 = P[sl], Tl[sl], An[sl]
            pr3 = cell_profiles(su, p3.sum(0), t3.sum(0), a3[:, 0].sum(), a3[:, 1].sum())
            parts.append((lin(pr3)[0],
                          _batch_error(lambda pr: lin(pr)[0], p3, t3, a3, su, floor).error))
        (res.Lambda_first, res.Lambda_first_err), (res.Lambda_last, res.Lambda_last_err) = parts
    drift = res.Lambda_last - res.Lambda_first
    drift_err = math.hypot(res.Lambda_first_err, res.Lambda_last_err)
    if not np.isfinite(lam):
        res.Lambda_status = "not measured: empty cells in the bulk"
    elif abs(drift) > 3.0 * drift_err:
        res.Lambda_status = (f"not measured: not relaxed (Lambda drifts by {drift:.3g} ± "
                             f"{drift_err:.2g} from the first to the last third)")
    elif abs(res.curvature) > 3.0 * res.curvature_err:
        res.Lambda_status = (f"not measured: ln(n0/n) curves against ln T (quadratic term "
                             f"{res.curvature:.3g} ± {res.curvature_err:.2g})")
    else:
        res.Lambda_status = "measured"
    for order in COMPARE_ORDERS:
        try:
            res.Lambda_theory[str(order)] = float(thermal_diffusion_factor(
                d=su.d, M=sy["M"], omega=sy["omega"], phi=res.phi_bulk, alpha=sy["alpha"],
                alpha0=sy["alpha0"], gstar=res.gstar if np.isfinite(res.gstar) else 0.0,
                order=order))
        except ValueError:
            pass


# ----------------------------------------------------------------------------------------
# Outputs
# ----------------------------------------------------------------------------------------
PROFILE_COLUMNS = ("z", "lambda", "n", "n_err", "n0", "n0_err", "T", "T_err", "T0", "T0_err",
                   "gamma", "gamma_err", "p", "p_err", "pzz", "pzz_err", "q_snapshot",
                   "q_snapshot_err", "a2", "a2_err", "loss", "nu_gg", "nu_ig")


def _write_progress(paths, st, scene_dict, sc, su, spec, res: SlabResult | None = None) -> None:
    checkpoint.save(paths.checkpoint, st, scene_dict)
    if res is None:
        res = statistics(sc, su, spec, st, False)
    pr = res.profiles
    if not pr:
        return
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(PROFILE_COLUMNS + ("z_plane_above", "q_planes", "q_planes_err"))
    for i in range(su.ncell):
        row = [repr(float(pr[c][i])) for c in PROFILE_COLUMNS]
        row += [repr(float(pr["z_planes"][i + 1])), repr(float(pr["q_planes"][i + 1])),
                repr(float(pr["q_planes_err"][i + 1]))]
        w.writerow(row)
    _replace(_profiles_csv(paths), buf.getvalue())
