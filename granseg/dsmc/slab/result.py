"""The slab run's result: Lambda with its errors and status, the bulk's state, the fluxes."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from ...parameters import DEFAULT_ORDER
from ..compare import versus
from ..results import RunResult, value_and_error


@dataclass
class SlabResult(RunResult):
    """Statistics of one slab run (one standard error) and its profiles."""

    BULKY: ClassVar[str] = "profiles"

    #: the kinetic equation simulated, and that every theory column below belongs to:
    #: "revised" or "standard" (granseg.parameters.KINETIC_EQUATIONS; the same for a dilute
    #: run), "" for a fixed enskog.contact0 other than 1/2 (no theory columns)
    kinetic_equation: str = ""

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
    dlnT: float = math.nan  # ln T(bottom of bulk) - ln T(top of bulk); periodic: peak to peak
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
    # phi(z) (granseg.dsmc.slab.enskog.conductivity_ratio)
    kappa_enskog_ratio: float = math.nan
    kappa_enskog_ratio_err: float = math.nan
    # the equilibrium test ([gas_force] in the periodic box, slab.equilibrium): the fitted
    # d ln n0/d ln n with its error (floor: the intruder mode time), effective blocks and
    # flag, per-batch trace; the prediction of each kinetic equation at the measured n(z)
    # (slope_theory: its exact nonlocal equilibrium; slope_local: the local limit, -X(phi(z))
    # integrated) and -X of each at phi_bulk
    equilibrium_slope: float = math.nan
    equilibrium_slope_err: float = math.nan
    equilibrium_tau_mode: float = math.nan
    equilibrium_blocks: float = math.nan
    equilibrium_error_flag: str = ""
    equilibrium_trace: list[float] = field(default_factory=list)
    equilibrium_slope_theory: dict[str, float] = field(default_factory=dict)
    equilibrium_slope_local: dict[str, float] = field(default_factory=dict)
    equilibrium_minus_X: dict[str, float] = field(default_factory=dict)
    # the intruder-flux observable ([flux], slab.flux): Lambda = K/D0*, D0*, K = (D0* + D*) r
    # + D^T* with r = d ln n/d ln T of the box (flux_r), one standard error each; the window
    # factor <exp(-t/tau_mode)> that D0* and K were divided by; blocks and flag of Lambda's
    # error; the theory of the simulated equation at COMPARE_ORDERS ({order: {D0, K}})
    flux_Lambda: float = math.nan
    flux_Lambda_err: float = math.nan
    flux_D0: float = math.nan
    flux_D0_err: float = math.nan
    flux_K: float = math.nan
    flux_K_err: float = math.nan
    flux_r: float = math.nan
    flux_window_factor: float = math.nan
    flux_blocks: float = math.nan
    flux_error_flag: str = ""
    flux_theory: dict[str, dict[str, float]] = field(default_factory=dict)
    #: heated periodic box: Lambda read on the rising and on the falling half of T(z) alone
    Lambda_rising: float = math.nan
    Lambda_falling: float = math.nan
    nu_coll_gas: float = math.nan  # collisions per particle, units of the local nu
    nu_coll_intruder: float = math.nan
    profiles: dict[str, np.ndarray] = field(default_factory=dict, repr=False)

    def headline(self) -> str:
        """Lambda ± error with its status (and the error's flag) beside the simulated
        equation's theory at the default Sonine order and the distance in sigma, gamma beside
        (n4.1), the bulk's phi, and that theory's Lambda at the compared Sonine orders (the
        equilibrium test: d ln n0/d ln n beside both equations' predictions)."""
        f = value_and_error
        if self.equilibrium_slope_theory:
            th = ", ".join(f"{k} {v:.4g}" for k, v in self.equilibrium_slope_theory.items())
            flag = f" ({self.equilibrium_error_flag})" if self.equilibrium_error_flag else ""
            return (f"{self.name}: d ln n0/d ln n = "
                    f"{f(self.equilibrium_slope, self.equilibrium_slope_err)}{flag}   "
                    f"phi_bulk = {self.phi_bulk:.4g}   simulated: {self.kinetic_equation or '-'}"
                    f"   theory {th}")
        if self.flux_theory or math.isfinite(self.flux_Lambda):
            th = self.flux_theory.get("6", {})
            flag = f" ({self.flux_error_flag})" if self.flux_error_flag else ""
            return (f"{self.name}: flux Lambda = {f(self.flux_Lambda, self.flux_Lambda_err)}"
                    f"{flag}   D0* = {f(self.flux_D0, self.flux_D0_err)}   K = "
                    f"{f(self.flux_K, self.flux_K_err)}   phi_bulk = {self.phi_bulk:.4g}   "
                    f"theory ({self.kinetic_equation or '-'}, [6]) Lambda "
                    f"{th.get('Lambda', math.nan):.4g}, D0* {th.get('D0', math.nan):.4g}, "
                    f"K {th.get('K', math.nan):.4g}")
        status = self.Lambda_status + (f"; {self.Lambda_error_flag}" if self.Lambda_error_flag
                                       else "")
        lam = versus(self.Lambda, self.Lambda_err,
                     self.Lambda_theory.get(str(DEFAULT_ORDER), math.nan), f"[{DEFAULT_ORDER}]")
        gam = versus(self.gamma, self.gamma_err, self.gamma_theory, "(n4.1)")
        theory = ", ".join(f"[{k}] {v:.4g}" for k, v in self.Lambda_theory.items()) or "-"
        eq = self.kinetic_equation or "neither equation: fixed contact0"
        return (f"{self.name}: Lambda = {f(self.Lambda, self.Lambda_err)}{lam} ({status})   "
                f"gamma = {f(self.gamma, self.gamma_err)}{gam}   phi_bulk = {self.phi_bulk:.4g}   "
                f"theory ({eq}) Lambda {theory}")
