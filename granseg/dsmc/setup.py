"""What a scene implies before the first step: constants, block layout, initial state.

Theory numbers (chi (7.2), chi0 (7.3), zeta* (n5), the Gaussian gamma (n4.1)) come from
granseg.reference_state, i.e. from the derived, generated kernels; nothing is retyped here.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..reference_state import reference_state
from .kernels import spec_for
from .layout import CARRY, COUNTS, PARAMS, gas_row, intruder_row
from .rng import rng_state
from .scene import Scene

T_TARGET = 0.5  # nu = sqrt(2 T/m) = 1 at the target temperature
GMAX_SIGMAS = 5.5  # initial majorant |g|_max in units of the per-component std of g


def solid_angle_factor(d: int) -> float:
    """B_d = int dsigma Theta(s.g) (s.g) = pi^((d-1)/2)/Gamma((d+1)/2): pi (d=3), 2 (d=2)."""
    return math.pi ** ((d - 1) / 2) / math.gamma((d + 1) / 2)


@dataclass(frozen=True)
class Setup:
    """The numbers a scene implies: closures, thermostat, kernel constants, block layout."""

    d: int
    M: float
    chi: float
    chi0: float
    zeta_star_gaussian: float  # (n5) at chi (chi = 1 when not dense)
    xi2: float
    params: np.ndarray  # layout.PARAMS
    steps_per_block: int
    n_equil: int
    n_prod: int
    blocks_per_segment: int
    gamma_guess: float

    @property
    def dt(self) -> float:
        return float(self.params[PARAMS.dt])

    @property
    def sample_every(self) -> float:
        """Time between samples (one block), in 1/nu."""
        return self.steps_per_block * self.dt


def setup(scene: Scene) -> Setup:
    """Constants and block layout of a single-point scene."""
    sy, b, ob, ef = scene.system(), scene["budget"], scene["observables"], scene["effects"]
    d, M, om = int(sy["d"]), sy["M"], sy["omega"]
    ref = reference_state(d, M, om, sy["phi"] if ef["dense"] else 0.0, sy["alpha"],
                          sy["alpha0"])
    xi2 = ref.zeta_star * T_TARGET if ef["thermostat"] else 0.0  # xi^2 = zeta T/m, nu = 1
    dt = b["dt"]
    Bd = solid_angle_factor(d)
    params = np.zeros(PARAMS.width)
    params[PARAMS.dt] = dt
    params[PARAMS.s2] = xi2 * dt
    params[PARAMS.cgg] = 0.5 * b["particles"] * Bd * dt
    params[PARAMS.cig] = b["intruders"] * Bd * (0.5 * (1.0 + om)) ** (d - 1) * dt
    params[PARAMS.alpha] = sy["alpha"]
    params[PARAMS.alpha0] = sy["alpha0"]
    params[PARAMS.mu] = 1.0 / (1.0 + M)
    params[PARAMS.chi] = ref.chi
    params[PARAMS.chi0] = ref.chi0
    spb = max(1, round(b["sample_every"] / dt))
    se = spb * dt
    bps = max(1, round(ob["msd_segment"] / se))
    n_prod = max(1, round(b["duration"] / se))
    if ob["D0"]:
        n_prod = max(bps, n_prod // bps * bps)  # whole MSD segments only
    return Setup(d=d, M=M, chi=ref.chi, chi0=ref.chi0, zeta_star_gaussian=ref.zeta_star,
                 xi2=xi2, params=params, steps_per_block=spb,
                 n_equil=round(b["equilibration"] / se), n_prod=n_prod,
                 blocks_per_segment=bps,
                 gamma_guess=ref.gamma if ef["thermostat"] else 1.0)


def initial_state(scene: Scene, su: Setup) -> dict[str, np.ndarray]:
    """Maxwellian gas at T_TARGET (momentum removed, rescaled exactly) and intruders at
    the Gaussian-theory T0 = gamma T (n4.1), which shortens the equilibration."""
    b = scene["budget"]
    d, N, N0 = su.d, b["particles"], b["intruders"]
    G, I = gas_row(d), intruder_row(d)
    gen = np.random.default_rng(b["seed"])
    v = gen.standard_normal((N, d))
    v -= v.mean(axis=0)
    v *= math.sqrt(T_TARGET * d * N / np.einsum("ij,ij", v, v))
    n0 = N0 if spec_for(scene).intruders else 0
    v0 = gen.standard_normal((n0, d)) * math.sqrt(su.gamma_guess * T_TARGET / su.M)
    gas = np.zeros((N, G.width))
    gas[:, G.cols("v")] = v
    intr = np.zeros((n0, I.width))
    intr[:, I.cols("v")] = v0
    carry = np.zeros(CARRY.width)
    carry[CARRY.gmax] = GMAX_SIGMAS * math.sqrt(2 * T_TARGET)
    carry[CARRY.gmax0] = GMAX_SIGMAS * math.sqrt(T_TARGET * (1 + su.gamma_guess / su.M))
    return {"gas": gas, "intr": intr, "rng": rng_state(b["seed"]), "carry": carry,
            "counts": np.zeros(COUNTS.width, np.int64),
            "step": np.int64(0), "block": np.int64(0)}


def velocities(st: dict[str, np.ndarray], d: int) -> tuple[np.ndarray, np.ndarray]:
    """Views (gas, intruder) of the velocity columns of the state rows."""
    return st["gas"][:, gas_row(d).cols("v")], st["intr"][:, intruder_row(d).cols("v")]


def positions(st: dict[str, np.ndarray], d: int) -> np.ndarray:
    """View of the intruders' position columns."""
    return st["intr"][:, intruder_row(d).cols("r")]
