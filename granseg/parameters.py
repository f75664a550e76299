"""Validation and broadcasting of the physical parameters.

Every public entry point funnels its inputs through :func:`prepare`, so that bad input
fails early with a ``ValueError`` naming the parameter and its allowed range, and no
NaN can leave the API silently.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Upper end (exclusive) of the solid fraction per dimension: random close packing.
PHI_MAX = {3: 0.64, 2: 0.82}
#: Mass and size ratios: positive, and within the box where the double-precision kernels
#: are tested to stay finite and accurate (tests/test_extremes.py); outside it the
#: transport coefficients under- or overflow long before the physics is of interest.
M_RANGE = (1e-12, 1e12)
OMEGA_RANGE = (1e-4, 1e4)
DIMENSIONS = tuple(sorted(PHI_MAX))
#: The physical parameters in the order of every argument list of the chain (the
#: generated ``evaluate`` driver and the fields of :class:`Parameters`); the run-time twin
#: of derivations.symbols.PARAMETERS, which tests/test_generated_fresh.py compares.
PARAMETERS = ("M", "omega", "phi", "alpha", "alpha0", "gstar")


@dataclass(frozen=True)
class Parameters:
    """Broadcast, validated parameter arrays (all float64, same shape)."""

    d: int
    M: np.ndarray
    omega: np.ndarray
    phi: np.ndarray
    alpha: np.ndarray
    alpha0: np.ndarray
    gstar: np.ndarray
    shape: tuple[int, ...]

    def flat(self) -> list[np.ndarray]:
        """The parameter arrays, raveled, in the order PARAMETERS (the chain's arguments)."""
        return [np.ravel(getattr(self, name)) for name in PARAMETERS]


def _as_array(name: str, value) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number or an array of numbers, got {value!r}") from None
    if np.isnan(arr).any():
        raise ValueError(f"{name} contains NaN")
    return arr


def check_range(name: str, arr: np.ndarray, lo: float, hi: float, *, lo_open: bool, hi_open: bool) -> None:
    """Raise ValueError unless every element lies in the interval (lo|[lo, hi)|hi]."""
    bad_lo = arr <= lo if lo_open else arr < lo
    bad_hi = arr >= hi if hi_open else arr > hi
    bad = bad_lo | bad_hi
    if np.any(bad):
        first = float(np.ravel(arr)[np.ravel(bad)][0])
        interval = f"{'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"
        raise ValueError(f"{name} = {first:g} is outside the allowed range {interval}")


def check_dimension(d) -> int:
    if isinstance(d, bool) or not isinstance(d, (int, np.integer)) or int(d) not in PHI_MAX:
        raise ValueError(f"d = {d!r} is not supported; allowed: {', '.join(map(str, DIMENSIONS))}")
    return int(d)


#: The Sonine order used when none is given: the lowest that the convergence study
#: (``granseg convergence``, README "Sonine order") finds converged to 1 % in Lambda against
#: the highest emitted order over the windows of the paper's figures fig2-fig6 (order 3:
#: 2.8 % on fig2, 3.1 % on fig6; order 4: <= 0.9 %), at below 1 us per point.
DEFAULT_ORDER = 4
#: The highest Sonine order the generated kernels implement (tools/regenerate.py
#: SONINE_ORDERS; tests/test_gas_transport.py checks it against granseg.chain.orders).
HIGHEST_ORDER = 6
#: The Sonine orders a simulation is compared with, in every result, figure and tool: the
#: paper's first and second, the package default and the highest implemented.
COMPARE_ORDERS = tuple(sorted({1, 2, DEFAULT_ORDER, HIGHEST_ORDER}))


def check_order(order, available: tuple[int, ...]) -> int:
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or int(order) not in available:
        raise ValueError(f"order = {order!r} is not implemented; allowed Sonine orders: "
                         f"{', '.join(map(str, available))}")
    return int(order)


def prepare(d, M, omega, phi, alpha, alpha0=None, gstar=0.0) -> Parameters:
    """Validate the physical parameters and broadcast them to one shape."""
    d = check_dimension(d)
    values = (M, omega, phi, alpha, alpha if alpha0 is None else alpha0, gstar)
    arrays = {name: _as_array(name, v) for name, v in zip(PARAMETERS, values)}
    check_range("M", arrays["M"], *M_RANGE, lo_open=False, hi_open=False)
    check_range("omega", arrays["omega"], *OMEGA_RANGE, lo_open=False, hi_open=False)
    check_range("phi", arrays["phi"], 0.0, PHI_MAX[d], lo_open=False, hi_open=True)
    check_range("alpha", arrays["alpha"], 0.0, 1.0, lo_open=True, hi_open=False)
    check_range("alpha0", arrays["alpha0"], 0.0, 1.0, lo_open=True, hi_open=False)
    g = arrays["gstar"]
    if np.any((g > 0) | np.isposinf(g)):
        raise ValueError("gstar must be <= 0 (gravity along -z with dT/dz < 0) or -inf for |g*| -> infinity")
    try:
        b = np.broadcast_arrays(*arrays.values())
    except ValueError:
        shapes = ", ".join(f"{k}{v.shape}" for k, v in arrays.items())
        raise ValueError(f"parameter arrays do not broadcast: {shapes}") from None
    shape = b[0].shape
    b = [np.array(x, dtype=float) for x in b]  # owned, contiguous copies (0-d stays 0-d)
    return Parameters(d, **dict(zip(PARAMETERS, b)), shape=shape)
