"""The slab run's analysis: the bulk, heat fluxes and conductivity, T, gamma, and Lambda from
(1), -Lambda d ln T = d ln(n0/n), with its errors and status."""
from __future__ import annotations

import math

import numpy as np

from ... import coefficients, thermal_diffusion_factor
from ...gas_transport import contact_distance, mass_ratio
from ...parameters import COMPARE_ORDERS, DEFAULT_ENSKOG, KINETIC_EQUATIONS
from ...reference_state import reference_state
from ..scene import Scene
from ..statistics import correlated_mean_error
from ..units import reduced_diameter
from . import enskog, equilibrium, flux
from .heating import gradient_measures, heated, rising
from .layout import COUNTS, TALLY
from .profiles import batch_error, blocked_error, cell_profiles, fit, pseudo_values
from .result import SlabResult
from .sections import kinetic_equation
from .setup import SlabSetup
from .slow_modes import intruder_mode_time
from .spec import SlabSpec


#: Enskog slab: the bulk also starts this many sigma12 from each wall. An intruder within
#: sigma12 of a wall has gas partners on one side only and is pushed onto it; the adsorbed
#: layer and the depleted shell behind it span ~1.5 sigma12 (measured at phi = 0.2,
#: sigma0/sigma = 2: residuals of ln(n0/n) from the bulk line <= 0.01 beyond 1.5 sigma12,
#: -0.25 at 0.9 sigma12; docs/findings/F24.md), whatever the local mean free path.
WALL_LAYER_SIGMA12 = 1.5


def analyse(sc: Scene, su: SlabSetup, spec: SlabSpec, st, complete: bool) -> SlabResult:
    """The SlabResult of a run from its state (the production batches' accumulators)."""
    b, sy, geo = sc["budget"], sc.system(), sc["geometry"]
    res = SlabResult(scene=sc.to_dict(), seed=b["seed"], operators=spec.operators,
                     complete=complete, steps=int(st["step"]),
                     kinetic_equation=simulated_equation(sc, spec))
    c = st["counts"]
    coll = st["tally"][:-1, TALLY.coll_gg].sum() + st["tally"][:-1, TALLY.coll_ig].sum()
    res.collisions = int(coll)
    res.acceptance = float(coll / max(1, c[COUNTS.cand_gg] + c[COUNTS.cand_ig]))
    res.exceedances = int(c[COUNTS.exceed_gg] + c[COUNTS.exceed_ig])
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
            if spec.enskog:  # the intruders' wall layer (docs/findings/F24.md)
                wall = WALL_LAYER_SIGMA12 * contact_distance(sy["omega"]) \
                    * reduced_diameter(su.d, su.phi)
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
    if not spec.walls and heated(sc.spec):
        res.dlnT, res.lambda_grad_max = gradient_measures(np.log(pooled["T"]), lam, su.dz)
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
        slope = fit(zc[bulk], lnT, 1)[1]
        res.lambda_grad_max = float(np.max(lam[bulk]) * abs(slope))

        def kappa(pr) -> float:
            # q = -kappa' sqrt(T) dT/dz = -(2/3) kappa' d(T^(3/2))/dz: slope of T^(3/2)
            s = fit(zc[bulk], pr["T"][bulk] ** 1.5, 1)[1]
            return float(-1.5 * pr["q_planes"][pb].mean() / s)

        if not spec.thermostat:
            res.kappa = kappa(pooled)
            res.kappa_err = blocked_error(kappa, P, Tl, An, su)
            if spec.enskog and su.d == 3:
                def kratio(pr) -> float:
                    return enskog.conductivity_ratio(su.phi, pr, bulk, pb, su.dz)

                res.kappa_enskog_ratio = kratio(pooled)
                res.kappa_enskog_ratio_err = blocked_error(kratio, P, Tl, An, su)
    def tmean(pr) -> float:
        w = pr["n"][bulk]
        return float(np.sum(w * pr["T"][bulk]) / np.sum(w))

    res.T = tmean(pooled)
    res.T_err = blocked_error(tmean, P, Tl, An, su)
    if spec.intruders:
        def gam(pr) -> float:
            w = pr["n0"][bulk]
            return float(np.sum(w * pr["gamma"][bulk]) / np.sum(w))

        res.gamma = gam(pooled)
        res.gamma_err = blocked_error(gam, P, Tl, An, su)
    if spec.intruders and "flux" in sc.spec:
        res.Lambda_tau_mode = intruder_mode_time(pooled, sy, su, periodic=True)
        res.Lambda_status = "not measured from the profile: the intruders restart ([flux])"
        flux.measure(res, st, pooled, su, sc)
        _theory(res, su, sy)
    elif spec.intruders and (spec.walls or heated(sc.spec)):
        _fit_lambda(res, pooled, (P, Tl, An), bulk, zc, sc, su)
        if not spec.walls:
            half = rising(zc, su.L)
            for name, cells in (("Lambda_rising", half), ("Lambda_falling", ~half)):
                x, y = np.log(pooled["T"][cells]), np.log(pooled["n0"][cells]
                                                          / pooled["n"][cells])
                setattr(res, name, float(-fit(x, y, 1)[1]))
    if spec.intruders and spec.gas_force and su.phi > 0:
        equilibrium.measure(res, pooled, (P, Tl, An), su, sy)
    return res


def spec_walls(sc: Scene) -> bool:
    """Whether the scene has walls (else z is periodic)."""
    return sc.geometry == "slab"


def _theory(res: SlabResult, su: SlabSetup, sy) -> None:
    """The flux observable's theory at COMPARE_ORDERS (simulated equation, g* = 0):
    D0*, K = D0* Lambda and Lambda."""
    if res.kinetic_equation not in KINETIC_EQUATIONS:
        return
    for order in COMPARE_ORDERS:
        try:
            c = coefficients(d=su.d, M=sy["M"], omega=sy["omega"], phi=res.phi_bulk,
                             alpha=sy["alpha"], alpha0=sy["alpha0"], order=order,
                             enskog=res.kinetic_equation)
            lam = float(thermal_diffusion_factor(
                d=su.d, M=sy["M"], omega=sy["omega"], phi=res.phi_bulk, alpha=sy["alpha"],
                alpha0=sy["alpha0"], gstar=0.0, order=order, enskog=res.kinetic_equation))
        except ValueError:
            continue
        res.flux_theory[str(order)] = {"D0": float(c.D0_star), "K": float(c.D0_star) * lam,
                                       "Lambda": lam}


def simulated_equation(sc: Scene, spec: SlabSpec) -> str:
    """The kinetic equation the run's theory columns belong to: the scene's
    (sections.kinetic_equation) for spatial Enskog collisions with intruders, "" for a fixed
    contact0 that is neither; without them the two equations coincide (dilute, or no
    intruder-gas pair), and the default's name is given."""
    if not (spec.enskog and spec.intruders):
        return DEFAULT_ENSKOG
    return kinetic_equation(sc.spec) or ""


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
        return -fit(x, y, 1)[1], fit(x, y, 2)[2]

    def gst(pr):
        # g* = rho g/(n dT/dz) = m g/(dT/dz), dT/dz from a line through the bulk
        return sc["field"]["g"] / fit(zc[bulk], pr["T"][bulk], 1)[1]

    lam, curv = lin(pooled)
    res.Lambda, res.curvature = float(lam), float(curv)
    P, Tl, An = batches
    res.Lambda_tau_mode = intruder_mode_time(pooled, sy, su, periodic=not spec_walls(sc))
    tb = float(An[:, 1].mean())  # batch length (1/nu)
    floor = res.Lambda_tau_mode / tb if np.isfinite(res.Lambda_tau_mode) else 0.0
    pv = pseudo_values(lin, *batches, su)  # columns: Lambda, curvature
    e = correlated_mean_error(pv[:, 0], floor)
    res.Lambda_err, res.Lambda_tau, res.Lambda_blocks = e.error, e.tau * tb, e.blocks
    res.Lambda_error_flag = e.flag
    res.curvature_err = correlated_mean_error(pv[:, 1], floor).error
    res.gstar = float(gst(pooled))
    res.gstar_err = blocked_error(gst, *batches, su)
    res.Lambda_trace = [float(lin(cell_profiles(su, P[i], Tl[i], An[i, 0], An[i, 1]))[0])
                        for i in range(P.shape[0])]
    k3 = P.shape[0] // 3
    if k3 >= 2:
        parts = []
        for sl in (slice(0, k3), slice(P.shape[0] - k3, P.shape[0])):
            p3, t3, a3 = P[sl], Tl[sl], An[sl]
            pr3 = cell_profiles(su, p3.sum(0), t3.sum(0), a3[:, 0].sum(), a3[:, 1].sum())
            parts.append((lin(pr3)[0],
                          batch_error(lambda pr: lin(pr)[0], p3, t3, a3, su, floor).error))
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
    if res.kinetic_equation not in KINETIC_EQUATIONS:
        return  # a fixed contact0 other than 1/2: neither equation has a theory here
    for order in COMPARE_ORDERS:
        try:
            res.Lambda_theory[str(order)] = float(thermal_diffusion_factor(
                d=su.d, M=sy["M"], omega=sy["omega"], phi=res.phi_bulk, alpha=sy["alpha"],
                alpha0=sy["alpha0"], gstar=res.gstar if np.isfinite(res.gstar) else 0.0,
                order=order, enskog=res.kinetic_equation))
        except ValueError:
            pass
