"""The equilibrium test of the contact rule: tracers in a gas modulated by a force on the gas only.

An elastic periodic box (no thermostat, no walls) with the static force F0 sin(2 pi z/L) on
the gas ([gas_force] sine) and none on the intruders: the gas is modulated, the tracers feel
only their collisions with it. At equilibrium (uniform T, no flux) the Enskog-Lorentz
equation of a tracer that reads chi0 at the fraction c of sigma12 requires, to first order in
the gradients (docs/THEORY.md section 6),

    d ln n0/d ln n = -X(c),   X(c) = 2^d phi ((1 + omega)/2)^d [chi0 + c phi dchi0/dphi],

at every point; for the revised equation (c = c*) X = phi d(mu0/T)/dphi of (7.4), i.e. the
tracer's excess chemical potential is balanced, for the standard one (c = 1/2) X(1/2). X
depends on the local phi, so the predicted profile is ln n0 = const - Y(phi(z)),
Y(phi) = integral of X(phi')/phi' dphi' from the mean phi: the prediction for a fitted line
of ln n0 against ln n is the same ratio (`mode_ratio`: of the fundamental Fourier modes) of
-Y at the measured n(z) (exact for any amplitude, not only in linear response). Theory numbers come from granseg.gas_transport.

That is the local (Navier-Stokes) limit. For elastic collisions and one temperature the
Enskog-Lorentz collision term of Maxwellians is exactly linear in v, so the equilibrium of
the simulated equation itself is exact and nonlocal:

    d ln n0/dz = -((1 + omega)/2)^(d-1) integral dsigma sigma_z chi0(z + c sigma12 sigma_z)
                 n(z + sigma12 sigma_z)

(rates in the slab's units: n sigma^(d-1) = n/n_ref); `nonlocal_profile` evaluates it at the
measured n(z), which removes the O((k sigma12)^2) difference from the local limit (1.6 % of X
at k sigma12 = 0.4).
"""
from __future__ import annotations

import math

import numpy as np

from ...gas_transport import closures, consistent_contact, contact_distance, contact_transfer
from ..units import reduced_diameter
from ...parameters import KINETIC_EQUATIONS
from ..statistics import correlated_mean_error
from .profiles import cell_profiles, pseudo_values
from .setup import SlabSetup
from .slow_modes import intruder_mode_time

#: Gauss-Legendre nodes of the integral Y(phi) per cell.
QUADRATURE_NODES = 12


def transfer(d: int, phi: float, omega: float, equation: str) -> float:
    """X of the kinetic equation at phi: phi d(mu0/T)/dphi (revised), X(1/2) (standard)."""
    if equation == "revised":
        return closures(d, phi, omega).dmu0
    if equation == "standard":
        return contact_transfer(d, phi, omega, 0.5)
    raise ValueError(f"equation = {equation!r} is invalid; allowed: {KINETIC_EQUATIONS}")


def log_density_shift(d: int, phi: np.ndarray, phi_ref: float, omega: float,
                      equation: str) -> np.ndarray:
    """Y(phi) = integral from phi_ref to phi of X(phi')/phi' dphi' (Gauss-Legendre): the
    equilibrium tracer profile is ln n0 = const - Y(phi)."""
    x, w = np.polynomial.legendre.leggauss(QUADRATURE_NODES)
    out = np.empty(np.size(phi))
    for k, ph in enumerate(np.ravel(phi)):
        # in ln phi: Y = integral of X d ln phi
        a, b = math.log(phi_ref), math.log(float(ph))
        s = 0.5 * (b - a) * x + 0.5 * (a + b)
        out[k] = 0.5 * (b - a) * sum(wi * transfer(d, math.exp(si), omega, equation)
                                     for si, wi in zip(s, w))
    return out.reshape(np.shape(phi))


def nonlocal_profile(su: SlabSetup, n: np.ndarray, omega: float, equation: str) -> np.ndarray:
    """ln n0 at the cell centres (up to a constant) of the exact equilibrium of the simulated
    equation at the cells' densities n (n_ref = 1, periodic): the integral above, with n and
    chi0 linear between cell centres, chi0 of each cell's phi and the contact fraction c of
    the intruder's cell (c*(phi) revised, 1/2 standard)."""
    d, L, nc = su.d, su.L, su.ncell
    phi = su.phi * n
    chi0 = np.array([closures(d, x, omega).chi0 for x in phi])
    c = np.array([consistent_contact(d, x, omega) for x in phi]) if equation == "revised" \
        else np.full(nc, 0.5)
    s12 = contact_distance(omega) * reduced_diameter(d, su.phi)
    zc = (np.arange(nc) + 0.5) * su.dz
    if d == 3:  # dsigma = 2 pi du, u = sigma_z
        u, w = np.polynomial.legendre.leggauss(48)
        w = 2.0 * math.pi * w
    else:  # dsigma = dtheta, u = cos(theta)
        th = (np.arange(96) + 0.5) * 2.0 * math.pi / 96
        u, w = np.cos(th), np.full(96, 2.0 * math.pi / 96)
    xp = np.concatenate([zc - L, zc, zc + L])

    def at(f: np.ndarray, z: np.ndarray) -> np.ndarray:
        return np.interp(np.mod(z, L) + 0.0, xp, np.tile(f, 3))

    G = np.array([-contact_distance(omega) ** (d - 1)
                  * np.sum(w * u * at(chi0, zc[i] + c[i] * s12 * u) * at(n, zc[i] + s12 * u))
                  for i in range(nc)])
    # d ln n0/dz = G: integrate between cell centres (trapezoid), periodic up to the noise
    y = np.concatenate([[0.0], np.cumsum(0.5 * (G[1:] + G[:-1]) * su.dz)])
    return y


def start_weights(d: int, phi_cells: np.ndarray, omega: float) -> np.ndarray:
    """Per-cell weights for the intruders' restart (placed at gas particles): n0 ~ n w =
    exp(-(Y_revised + Y_standard)/2), half-way between the two equations' profiles, so that
    whatever the start leaves unrelaxed favours neither."""
    ref = float(np.mean(phi_cells))
    y = sum(log_density_shift(d, phi_cells, ref, omega, e) for e in KINETIC_EQUATIONS)
    return np.exp(-0.5 * y) * ref / phi_cells


def mode_ratio(x: np.ndarray, y: np.ndarray) -> float:
    """Re[y_1/x_1], y_1, x_1 the amplitudes of the fundamental mode exp(2 pi i z/L) over the
    cells: d ln n0/d ln n in linear response. A fitted line of y against x would be biased
    toward 0 by the counting noise of the measured x (errors in variables: ~5 % at a
    modulation of 0.04 with 50 particles per cell), the projection averages it out."""
    e = np.exp(-2j * math.pi * (np.arange(x.size) + 0.5) / x.size)
    return float((np.sum(y * e) / np.sum(x * e)).real)


def slope(pr: dict[str, np.ndarray]) -> float:
    """The measured d ln n0/d ln n: mode_ratio of ln n0 to ln n."""
    x, y = np.log(pr["n"]), np.log(pr["n0"])
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        return math.nan
    return mode_ratio(x, y)


def measure(res, pooled, batches, su: SlabSetup, sy) -> None:
    """Fill res.equilibrium_*: the fitted slope with its error (jackknife pseudo-values over
    the batches, correlated-series error with the intruder profile's slowest mode as floor),
    its per-batch trace, the prediction of each kinetic equation at the measured n(z)
    (exact nonlocal equilibrium; and its local limit) and -X of each at the bulk's mean phi."""
    P, Tl, An = batches
    res.equilibrium_slope = slope(pooled)
    res.equilibrium_tau_mode = intruder_mode_time(pooled, sy, su, periodic=True)
    tb = float(An[:, 1].mean())
    floor = res.equilibrium_tau_mode / tb if np.isfinite(res.equilibrium_tau_mode) else 0.0
    e = correlated_mean_error(pseudo_values(slope, P, Tl, An, su), floor)
    res.equilibrium_slope_err, res.equilibrium_blocks = e.error, e.blocks
    res.equilibrium_error_flag = e.flag
    res.equilibrium_trace = [slope(cell_profiles(su, P[i], Tl[i], An[i, 0], An[i, 1]))
                             for i in range(P.shape[0])]
    phi = su.phi * pooled["n"]
    x = np.log(pooled["n"])
    for eq in KINETIC_EQUATIONS:
        y = -log_density_shift(su.d, phi, res.phi_bulk, sy["omega"], eq)
        res.equilibrium_slope_local[eq] = mode_ratio(x, y)
        y = nonlocal_profile(su, pooled["n"], sy["omega"], eq)
        res.equilibrium_slope_theory[eq] = mode_ratio(x, y)
        res.equilibrium_minus_X[eq] = -transfer(su.d, res.phi_bulk, sy["omega"], eq)
