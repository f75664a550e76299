"""What a scene implies before the first step: constants, block layout, initial state.

Theory numbers (chi (7.2), chi0 (7.3), zeta* (n5), the Gaussian gamma (n4.1)) come from
granseg.reference_state, i.e. from the derived, generated kernels; nothing is retyped here.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...gas_transport import contact_distance, mass_ratio
from ...reference_state import reference_state
from ..rng import streams
from ..scene import Scene
from ..units import GMAX_SIGMAS, T_TARGET, solid_angle_factor
from .layout import CARRY, COUNTS, PARAMS, gas_row, intruder_row
from .spec import spec_for


def group_bounds(n: int, n_groups: int) -> np.ndarray:
    """Boundaries of n rows split into n_groups contiguous groups of (nearly) equal size."""
    return np.array([g * n // n_groups for g in range(n_groups + 1)], dtype=np.int64)


#: Below this many groups the threads' shares are uneven (5 groups on 2 threads: 3 + 2), so
#: small systems get at least MIN_GROUPS groups while each keeps MIN_GROUP_SIZE particles.
MIN_GROUPS, MIN_GROUP_SIZE = 8, 1024


#: The regrouping draws the new groups in at most this many fixed chunks of rows (one
#: stream each, in parallel): enough to share among the threads, and few enough that the
#: per-(chunk, group) counts stay small and each chunk writes long runs into every group.
REGROUP_CHUNKS = 64


def regroup_chunks(groups: int) -> int:
    """Chunks (and streams) of the regrouping: none for one group."""
    return min(groups, REGROUP_CHUNKS) if groups > 1 else 0


def pair_rate_factors(particles: int, groups: int) -> tuple[float, float]:
    """(gas-gas, intruder-gas) factors on the candidate rates that make the grouped pair
    rates those of global selection exactly (docs/DSMC.md, "Candidate groups"): with every
    gas particle in a uniformly random one of G groups, a pair shares a group with
    probability 1/G and then meets at rate 1/(S - 1), S - 2 ~ Binomial(N - 2, 1/G), whose
    mean is (1 - (1 - 1/G)^(N-1)) G/(N - 1); for an intruder, (1 - (1 - 1/G)^N) G/N. The
    factors are 1/(1 - (1 - 1/G)^(N-1)) and 1/(1 - (1 - 1/G)^N): 1 for one group, and
    1 + e^(-N/G) or less, i.e. 1 to rounding for groups of >= 40."""
    if groups == 1:
        return 1.0, 1.0
    lg = math.log1p(-1.0 / groups)
    return -1.0 / math.expm1((particles - 1) * lg), -1.0 / math.expm1(particles * lg)


def n_groups(particles: int, group_size: int) -> int:
    """Number of candidate groups: particles / group_size rounded, at least MIN_GROUPS of
    >= MIN_GROUP_SIZE particles when the gas allows it, and >= 2 particles per group;
    group_size = 0 means one group (candidates from the whole gas)."""
    if group_size == 0:
        return 1
    n = max(round(particles / group_size), min(MIN_GROUPS, particles // MIN_GROUP_SIZE))
    return max(1, min(particles // 2, n))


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
    blocks_per_regroup: int
    gamma_guess: float
    gas_bounds: np.ndarray  # initial gas groups (equal sizes; the state's "gb" after that)
    intr_bounds: np.ndarray  # intruders of group g: rows intr_bounds[g]:intr_bounds[g+1]

    @property
    def groups(self) -> int:
        return self.gas_bounds.size - 1

    @property
    def chunks(self) -> int:
        """Chunks of the regrouping (their streams follow the groups' in ``rng``)."""
        return regroup_chunks(self.groups)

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
    ref = reference_state(d, M, om, sy["phi"] if scene.dense else 0.0, sy["alpha"],
                          sy["alpha0"])
    xi2 = ref.zeta_star * T_TARGET if ef["thermostat"] else 0.0  # xi^2 = zeta T/m, nu = 1
    dt = b["dt"]
    Bd = solid_angle_factor(d)
    params = np.zeros(PARAMS.width)
    ng = n_groups(b["particles"], b["group_size"])
    fgg, fig = pair_rate_factors(b["particles"], ng)
    params[PARAMS.dt] = dt
    params[PARAMS.s2] = xi2 * dt
    params[PARAMS.cgg] = 0.5 * Bd * dt * fgg  # x (gas particles of the group)
    params[PARAMS.cig] = Bd * contact_distance(om) ** (d - 1) * dt * fig  # x (its intruders)
    params[PARAMS.alpha] = sy["alpha"]
    params[PARAMS.alpha0] = sy["alpha0"]
    params[PARAMS.mu] = mass_ratio(M)
    params[PARAMS.chi] = ref.chi
    params[PARAMS.chi0] = ref.chi0
    spb = max(1, round(b["sample_every"] / dt))
    se = spb * dt
    bps = max(1, round(ob["msd_segment"] / se))
    n_prod = max(1, round(b["duration"] / se))
    if ob["D0"]:
        n_prod = max(bps, n_prod // bps * bps)  # whole MSD segments only
    n0 = b["intruders"] if spec_for(scene).intruders else 0
    return Setup(d=d, M=M, chi=ref.chi, chi0=ref.chi0, zeta_star_gaussian=ref.zeta_star,
                 xi2=xi2, params=params, steps_per_block=spb,
                 n_equil=round(b["equilibration"] / se), n_prod=n_prod,
                 blocks_per_segment=bps,
                 blocks_per_regroup=max(1, round(b["regroup_every"] / se)),
                 gamma_guess=ref.gamma if ef["thermostat"] else 1.0,
                 gas_bounds=group_bounds(b["particles"], ng), intr_bounds=group_bounds(n0, ng))


def initial_state(scene: Scene, su: Setup) -> dict[str, np.ndarray]:
    """Maxwellian gas at T_TARGET (momentum removed, rescaled exactly) and intruders at
    the Gaussian-theory T0 = gamma T (n4.1), which shortens the equilibration."""
    b = scene["budget"]
    d, N, N0 = su.d, b["particles"], b["intruders"]
    spec = spec_for(scene)
    G, I = gas_row(d, spec.recollisions), intruder_row(d)
    gen = np.random.default_rng(b["seed"])
    v = gen.standard_normal((N, d))
    v -= v.mean(axis=0)
    v *= math.sqrt(T_TARGET * d * N / np.einsum("ij,ij", v, v))
    n0 = N0 if spec.intruders else 0
    v0 = gen.standard_normal((n0, d)) * math.sqrt(su.gamma_guess * T_TARGET / su.M)
    gas = np.zeros((N, G.width))
    gas[:, G.cols("v")] = v
    if spec.recollisions:
        gas[:, G.id] = np.arange(N)
        gas[:, G.last] = -1.0
    intr = np.zeros((n0, I.width))
    intr[:, I.cols("v")] = v0
    carry = np.zeros((su.groups, CARRY.width))
    carry[:, CARRY.gmax] = GMAX_SIGMAS * math.sqrt(2 * T_TARGET)
    carry[:, CARRY.gmax0] = GMAX_SIGMAS * math.sqrt(T_TARGET * (1 + su.gamma_guess / su.M))
    return {"gas": gas, "intr": intr, "gb": su.gas_bounds.copy(),
            "rng": streams(b["seed"], su.groups + su.chunks), "carry": carry,
            "counts": np.zeros((su.groups, COUNTS.width), np.int64),
            "step": np.int64(0), "block": np.int64(0)}


def velocities(st: dict[str, np.ndarray], d: int) -> tuple[np.ndarray, np.ndarray]:
    """Views (gas, intruder) of the velocity columns of the state rows."""
    return st["gas"][:, gas_row(d).cols("v")], st["intr"][:, intruder_row(d).cols("v")]


def totals(st: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """(counts summed over the groups, carry with the tallies summed and the majorants
    maximized over the groups), in the layouts COUNTS and CARRY."""
    c = st["carry"]
    carry = c.sum(axis=0)
    carry[CARRY.gmax] = c[:, CARRY.gmax].max()
    carry[CARRY.gmax0] = c[:, CARRY.gmax0].max()
    return st["counts"].sum(axis=0), carry


def positions(st: dict[str, np.ndarray], d: int) -> np.ndarray:
    """View of the intruders' position columns."""
    return st["intr"][:, intruder_row(d).cols("r")]
