"""The homogeneous run's Result: T, gamma, zeta*, a2, D0* from its time series."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from ...parameters import DEFAULT_ORDER
from ..compare import homogeneous_theory, versus
from ..results import RunResult, value_and_error
from ..scene import Scene
from ..statistics import batch_mean, batch_ratio, msd_slopes, production_batches
from .layout import COUNTS
from .setup import Setup, totals
from .spec import KernelSpec


#: Scalars recorded once per block (the time series); "msd" holds one value per sub-ensemble.
TS_SCALARS = ("t", "T", "T0", "a2", "a2_0", "eloss", "coll_gg", "coll_ig", "gmax", "gmax0")


@dataclass
class Result(RunResult):
    """Statistics of one homogeneous run (errors: one standard error) plus its time series."""

    BULKY: ClassVar[str] = "timeseries"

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
    recollision_fraction: float = math.nan  # only with observables.recollisions
    #: the theory at the scene's point (granseg.dsmc.compare.homogeneous_theory): gamma of
    #: (n4.1), D0* at the default Sonine order; NaN without the thermostat
    gamma_theory: float = math.nan
    D0_star_theory: float = math.nan
    timeseries: dict[str, np.ndarray] = field(default_factory=dict, repr=False)

    def headline(self) -> str:
        """gamma, D0* (each beside its theory and the distance in sigma), T, zeta*, a2 with
        their errors."""
        f = value_and_error
        g = versus(self.gamma, self.gamma_err, self.gamma_theory, "(n4.1)")
        d0 = versus(self.D0_star, self.D0_star_err, self.D0_star_theory, f"[{DEFAULT_ORDER}]")
        return (f"{self.name}: gamma = {f(self.gamma, self.gamma_err)}{g}   "
                f"D0* = {f(self.D0_star, self.D0_star_err)}{d0}   T = {f(self.T, self.T_err)}   "
                f"zeta* = {f(self.zeta_star, self.zeta_star_err)}   a2 = {f(self.a2, self.a2_err)}")


def temperature_and_a2(m2: float, m4: float, m: float, d: int) -> tuple[float, float]:
    """T = m <V^2>/d and a2 = d/(d+2) <V^4>/<V^2>^2 - 1 from the moments m2 = <V^2>,
    m4 = <V^4> (velocities in the gas frame)."""
    return float(m * m2 / d), float(d / (d + 2) * m4 / m2**2 - 1.0)


def d0_star(msd: np.ndarray, T: np.ndarray, M: float, d: int, sample_every: float,
            blocks_per_segment: int, fit_from: float,
            T_err: float = 0.0) -> tuple[float, float, float] | None:
    """(D0*, its standard error, D_self) from the production samples' sub-ensemble MSDs.

    msd (n, K), T (n,): production samples; complete MSD segments only. Each sub-ensemble's
    slope, averaged over the segments, gives D_self by d<|dr|^2>/dt = 2 d D_self (E4) and
    D0* = (m0 nu/T) D_self with nu = sqrt(2T) (E4); the error is the scatter of the K
    sub-ensembles (independent intruders) with the error of T propagated. None when no
    complete segment has a fit window.
    """
    n = msd.shape[0]
    k = np.arange(n)
    seg = k // blocks_per_segment
    t_rel = (k % blocks_per_segment + 1) * sample_every
    full = seg < n // blocks_per_segment
    slopes = msd_slopes(msd[full], t_rel[full], seg[full], fit_from)
    if not slopes.size:
        return None
    Tm = float(np.mean(T))
    d_self = slopes.mean(axis=0) / (2 * d)  # d<|dr|^2>/dt = 2 d D_self  (E4)
    dstar = M * math.sqrt(2 * Tm) / Tm * d_self  # D0* = (m0 nu/T) D_self (E4)
    value = float(dstar.mean())
    rel = dstar.std(ddof=1) / math.sqrt(dstar.size) / value
    return value, float(value * math.hypot(rel, 0.5 * T_err / Tm)), float(d_self.mean())


def zeta_star_series(eloss: np.ndarray, T: np.ndarray, sample_every: float, N: int,
                     d: int) -> np.ndarray:
    """zeta* per block, zeta = (dE/dt)/((d/2) N T) and zeta* = zeta/nu with nu = sqrt(2T)
    (cf. (n5)), from the cumulative energy lost in gas-gas collisions at each sample."""
    dE = np.diff(np.concatenate([[0.0], np.asarray(eloss, float)]))
    return dE / sample_every / (0.5 * d * N * T) / np.sqrt(2 * T)


def series_arrays(ts: dict[str, list]) -> dict[str, np.ndarray]:
    """The recorded lists as arrays (msd: (samples, sub-ensembles))."""
    out = {k: np.asarray(ts[k], dtype=float) for k in TS_SCALARS}
    msd = np.asarray(ts["msd"], dtype=float)
    out["msd"] = msd.reshape(len(ts["msd"]), -1) if msd.size else np.zeros((0, 0))
    return out


def analyse(sc: Scene, su: Setup, spec: KernelSpec, st: dict[str, np.ndarray],
               arrs: dict[str, np.ndarray], complete: bool) -> Result:
    """The Result of a run from its final state and its time series."""
    b, ob = sc["budget"], sc["observables"]
    res = Result(scene=sc.to_dict(), seed=b["seed"], operators=spec.operators,
                 complete=complete, timeseries=arrs, steps=int(st["step"]))
    res.gamma_theory, res.D0_star_theory = homogeneous_theory(res.scene)
    c, _ = totals(st)
    coll = c[COUNTS.coll_gg] + c[COUNTS.coll_ig]
    res.collisions = int(coll)
    res.acceptance = float(coll / max(1, c[COUNTS.cand_gg] + c[COUNTS.cand_ig]))
    res.exceedances = int(c[COUNTS.exceed_gg] + c[COUNTS.exceed_ig])
    if spec.recollisions:
        res.recollision_fraction = float(c[COUNTS.recoll_gg] / max(1, c[COUNTS.coll_gg]))
    res.zeta_star_gaussian = su.zeta_star_gaussian
    ne = su.n_equil
    n = arrs["t"].size
    if n <= ne:
        return res
    se = su.sample_every
    nb = production_batches(b["batches"], n - ne, se)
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
    if spec.energy_loss:
        zeta = zeta_star_series(arrs["eloss"], arrs["T"], se, N, su.d)
        res.zeta_star, res.zeta_star_err = batch_mean(zeta[prod], nb)
    if spec.intruders:
        res.gamma, res.gamma_err = batch_ratio(arrs["T0"][prod], T, nb)
        res.a2_intruder, res.a2_intruder_err = batch_mean(arrs["a2_0"][prod], nb)
        coll_ig = arrs["coll_ig"][n - 1] - (arrs["coll_ig"][ne - 1] if ne else 0.0)
        res.nu_coll_intruder = float(coll_ig / (N0 * tprod) / nu)
    if spec.positions and arrs["msd"].shape[0] > ne:
        d0 = d0_star(arrs["msd"][prod], T, su.M, su.d, se, su.blocks_per_segment,
                     ob["msd_fit_from"], res.T_err)
        if d0 is not None:
            res.D0_star, res.D0_star_err, res.D_self = d0
    return res
