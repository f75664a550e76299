"""BNE/RBNE phase diagrams: the curves Lambda = 0 in the (sigma0/sigma, m0/m) plane.

The criterion (7) of the paper, beta D^T* = (p* + g*)(D0* + D*), is the zero set of the
thermal diffusion factor Lambda (4). We evaluate sign(Lambda) on an (omega, M) grid with
the generated kernels (one compiled loop), take the zero contour with contourpy (the
contour generator matplotlib ships), and refine every contour vertex with
``scipy.optimize.brentq`` in M at fixed omega. Where the boundary is locally vertical (a
turning point of a multi-valued branch, so no bracket in M exists) the vertex is refined in
omega at fixed M instead, and flagged. Figures 3-6 of the paper (``fig3`` ... ``fig6``) are
drawn from this.

Lambda > 0: BNE (the intruder rises); Lambda < 0: RBNE. In ``fig3`` the BNE lies above the
curve, in ``fig5`` below it: the labels are read off the computed sign, never assumed.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import contourpy
import numpy as np
from scipy import ndimage
from scipy.optimize import brentq

from . import chain
from .chain import PointLambda
from .parameters import DEFAULT_ENSKOG, DEFAULT_ORDER, Parameters, prepare

#: Region names by the sign of Lambda.
LABELS = {1: "BNE", -1: "RBNE"}

#: Absolute tolerance of the refined boundary in M (brentq's xtol; rtol is 4 eps).
M_XTOL = 1e-9

#: Refinement codes of a boundary vertex.
REFINED_NONE, REFINED_IN_M, REFINED_IN_OMEGA = 0, 1, 2

_DEFAULT_OMEGA_RANGE = (0.5, 5.0)  # the window of figs. fig3-fig6 (the paper prints no axes)
_DEFAULT_M_RANGE = (0.1, 100.0)


@dataclass(frozen=True)
class Boundary:
    """One branch of Lambda = 0: vertices along the curve (in contour order).

    refined[i] is REFINED_IN_M (brentq in M at fixed omega, |error| <= M_XTOL),
    REFINED_IN_OMEGA (turning point: brentq in omega at fixed M) or REFINED_NONE (the
    linear contour estimate, kept when no bracket was found).
    ``above`` is the region label just above the branch (larger M) at its middle vertex;
    ``labels[i]`` the label just above vertex i, from the sign of Lambda at (omega[i],
    M[i] (1 + ABOVE)): a folded branch has BNE above one edge and RBNE above the other.
    """

    omega: np.ndarray
    M: np.ndarray
    refined: np.ndarray
    closed: bool
    above: str
    labels: tuple[str, ...] = ()

    def __len__(self) -> int:
        return int(self.omega.size)


@dataclass(frozen=True)
class PhaseDiagram:
    """Sign grid and boundary curves of Lambda in the (omega, M) window.

    omega (n_omega,), M (n_M,): the grid axes; Lambda, sign: (n_omega, n_M) arrays
    (sign is +1 BNE, -1 RBNE, 0 where Lambda is exactly 0 or not finite).
    branches: the Lambda = 0 curves; an empty tuple means no boundary in the window.
    settings: the physical parameters and approximation, for captions and CSV headers.
    """

    omega: np.ndarray
    M: np.ndarray
    Lambda: np.ndarray
    sign: np.ndarray
    branches: tuple[Boundary, ...]
    settings: dict
    log_M: bool
    evaluations: int
    _point: PointLambda = field(repr=False, compare=False)

    @property
    def empty(self) -> bool:
        """True when the window holds no Lambda = 0 curve."""
        return not self.branches

    def region_fractions(self) -> dict[str, float]:
        """Fraction of grid nodes in each region (in the plotted, log-M if log_M, coordinates)."""
        n = self.sign.size
        return {LABELS[s]: float(np.count_nonzero(self.sign == s)) / n for s in (1, -1)}

    def describe(self) -> str:
        """One line: the branches, or why there are none."""
        if self.empty:
            only = {LABELS[s] for s in (1, -1) if np.any(self.sign == s)}
            where = " and ".join(sorted(only)) or "undetermined"
            return f"no Lambda = 0 boundary in the window (the whole window is {where})"
        parts = [f"{len(b)} points{' (closed)' if b.closed else ''}, {b.above} above"
                 for b in self.branches]
        return f"{len(self.branches)} branch(es): " + "; ".join(parts)

    def Lambda_at(self, omega: float, M: float) -> float:
        """Lambda at one point (same parameters and approximation as the diagram)."""
        return self._point(float(omega), float(M))

    def boundary_at(self, omega: float, n_scan: int | None = None) -> np.ndarray:
        """Every M in the window with Lambda(omega, M) = 0, sorted, refined to M_XTOL.

        Scans the diagram's M axis (or n_scan nodes) at this omega for sign changes and
        refines each with brentq; an empty array when the column holds no boundary.
        """
        lo, hi = self.M[0], self.M[-1]
        n = self.M.size if n_scan is None else int(n_scan)
        Ms = np.geomspace(lo, hi, n) if self.log_M else np.linspace(lo, hi, n)
        lam = _grid_Lambda(self._params_like(omega, Ms), **self._flags())
        roots = []
        s = np.sign(lam)
        for j in np.flatnonzero(s[:-1] * s[1:] < 0):
            roots.append(_brent(lambda m: self._point(omega, m), Ms[j], Ms[j + 1]))
        roots.extend(Ms[np.flatnonzero(lam == 0.0)])
        return np.array(sorted(roots))

    def label_points(self, min_fraction: float = 0.02) -> list[tuple[str, float, float]]:
        """(label, omega, M) deep inside every connected piece of each region covering at
        least min_fraction of the window (and the largest piece in any case), for annotation."""
        out = []
        for s, label in LABELS.items():
            comps, n = ndimage.label(self.sign == s)
            if n == 0:
                continue
            sizes = ndimage.sum_labels(np.ones_like(comps), comps, index=np.arange(1, n + 1))
            for k in np.flatnonzero((sizes >= min_fraction * comps.size) | (sizes == sizes.max())):
                piece = np.pad(comps == k + 1, 1)
                depth = ndimage.distance_transform_edt(piece)[1:-1, 1:-1]
                i, j = np.unravel_index(int(np.argmax(depth)), depth.shape)
                out.append((label, float(self.omega[i]), float(self.M[j])))
        return out

    # -- internals ---------------------------------------------------------------
    def _flags(self) -> dict:
        s = self.settings
        return dict(order=s["order"], dgamma=s["dgamma"], equipartition=s["equipartition"], enskog=s["enskog"])

    def _params_like(self, omega, M) -> Parameters:
        s = self.settings
        return prepare(s["d"], M, omega, s["phi"], s["alpha"], s["alpha0"], s["gstar"])


#: Upper bound on grid nodes: ~14 float64 fields per node, so ~1.8 GB at the bound.
MAX_GRID_POINTS = 16_000_000


def _grid_Lambda(p: Parameters, *, order: int, dgamma: bool, equipartition: bool,
                 enskog: str = DEFAULT_ENSKOG) -> np.ndarray:
    """Lambda on validated parameters; a non-finite value raises (no NaN leaves the API)."""
    lam = chain.run(p, order, dgamma=dgamma, equipartition=equipartition, enskog=enskog)["Lambda"]
    bad = ~np.isfinite(lam)
    if np.any(bad):
        i, j = np.argwhere(bad)[0]
        raise FloatingPointError(f"Lambda is not finite at omega = {float(np.broadcast_to(p.omega, lam.shape)[i, j]):g}, "
                                 f"M = {float(np.broadcast_to(p.M, lam.shape)[i, j]):g}")
    return lam


def _brent(f, a: float, b: float, xtol: float = M_XTOL) -> float:
    return float(brentq(f, a, b, xtol=xtol, rtol=4 * np.finfo(float).eps, maxiter=200))


def _bracket_and_solve(f, x0: float, step: float, to_x, lo: float, hi: float) -> float | None:
    """Root of f(to_x(u)) near u0 = x0: widen a symmetric bracket (in the grid coordinate u,
    half-widths step/2, step, 2 step, 4 step) until f changes sign, then brentq in x.
    None when no sign change is found (e.g. a turning point of the curve)."""
    for k in (0.5, 1.0, 2.0, 4.0):
        a, b = to_x(max(x0 - k * step, lo)), to_x(min(x0 + k * step, hi))
        fa, fb = f(a), f(b)
        if fa == 0.0:
            return a
        if fb == 0.0:
            return b
        if np.isfinite(fa) and np.isfinite(fb) and fa * fb < 0:
            return _brent(f, a, b)
    return None


def _check_window(name: str, rng, *, lo_bound: float = 0.0) -> tuple[float, float]:
    try:
        a, b = (float(x) for x in rng)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a pair (low, high) of numbers, got {rng!r}") from None
    if not (math.isfinite(a) and math.isfinite(b) and lo_bound < a < b):
        raise ValueError(f"{name} = ({a:g}, {b:g}) must satisfy {lo_bound:g} < low < high < inf")
    return a, b


def phase_diagram(d: int = 3, phi: float = 0.1, alpha: float = 0.8, alpha0: float | None = None,
                  gstar: float = 0.0, order: int = DEFAULT_ORDER, *, dgamma: bool = True,
                  equipartition: bool = False, enskog: str = DEFAULT_ENSKOG,
                  omega_range: tuple[float, float] = _DEFAULT_OMEGA_RANGE,
                  M_range: tuple[float, float] = _DEFAULT_M_RANGE,
                  grid: tuple[int, int] = (200, 200), log_M: bool = True,
                  refine: bool = True) -> PhaseDiagram:
    """The BNE/RBNE phase diagram Lambda(sigma0/sigma, m0/m) = 0 of criterion (7).

    phi, alpha, alpha0 (default alpha), gstar (<= 0, or -inf for |g*| -> infinity) and
    order/dgamma/equipartition/enskog (the kinetic equation, "revised" or "standard") as in
    :func:`granseg.thermal_diffusion_factor`.
    omega_range, M_range: the window; grid = (n_omega, n_M) nodes (>= 3 each), M spaced
    geometrically when log_M. refine=False keeps the linear contour estimates (the
    benchmark's "grid only" variant). Raises ValueError on bad input.
    """
    chain.standard_flag(enskog)  # validates the name
    w_lo, w_hi = _check_window("omega_range", omega_range)
    m_lo, m_hi = _check_window("M_range", M_range)
    try:
        n_w, n_m = (int(g) for g in grid)
    except (TypeError, ValueError):
        raise ValueError(f"grid must be a pair (n_omega, n_M) of integers, got {grid!r}") from None
    if n_w < 3 or n_m < 3:
        raise ValueError(f"grid = ({n_w}, {n_m}): each of n_omega, n_M must be >= 3")
    if n_w * n_m > MAX_GRID_POINTS:
        raise ValueError(f"grid = ({n_w}, {n_m}) has {n_w * n_m:.3g} nodes; allowed at most "
                         f"{MAX_GRID_POINTS:.3g} (about 4000 x 4000; each node holds ~14 doubles)")
    for name, v in (("phi", phi), ("alpha", alpha), ("alpha0", alpha0), ("gstar", gstar)):
        if v is not None and np.ndim(v) != 0:
            raise ValueError(f"{name} must be a scalar for a phase diagram, got shape {np.shape(v)}")

    omega = np.linspace(w_lo, w_hi, n_w)
    M = np.geomspace(m_lo, m_hi, n_m) if log_M else np.linspace(m_lo, m_hi, n_m)
    p, order = chain.validate(d, M[None, :], omega[:, None], phi, alpha, alpha0, gstar, order)
    lam = _grid_Lambda(p, order=order, dgamma=dgamma, equipartition=equipartition, enskog=enskog)
    sign = np.nan_to_num(np.sign(lam), nan=0.0).astype(np.int8)

    point = PointLambda(p, order, dgamma, equipartition, enskog)
    u = np.log(M) if log_M else M
    branches = tuple(_branches(omega, u, lam, point, log_M, refine))
    settings = dict(d=p.d, phi=float(phi), alpha=float(alpha),
                    alpha0=float(alpha if alpha0 is None else alpha0), gstar=float(gstar),
                    order=order, dgamma=bool(dgamma), equipartition=bool(equipartition), enskog=enskog)
    return PhaseDiagram(omega, M, lam, sign, branches, settings, bool(log_M),
                        int(lam.size) + point.calls, point)


def _branches(omega, u, lam, point: PointLambda, log_M: bool, refine: bool):
    """Zero contours of Lambda (x = omega, y = u = ln M or M), each vertex refined."""
    gen = contourpy.contour_generator(x=omega, y=u, z=np.ma.masked_invalid(lam.T),
                                      name="serial", line_type="Separate")
    to_M = np.exp if log_M else (lambda x: x)
    du, dw = u[1] - u[0], omega[1] - omega[0]
    for line in gen.lines(0.0):
        if len(line) < 2:
            continue
        w_pts, u_pts = line[:, 0].copy(), line[:, 1].copy()
        M_pts = to_M(u_pts)
        code = np.zeros(len(line), dtype=np.int8)
        if refine:
            for k in range(len(line)):
                wk, uk = float(w_pts[k]), float(u_pts[k])
                m = _bracket_and_solve(lambda x: point(wk, x), uk, du, to_M, u[0], u[-1])
                if m is not None:
                    M_pts[k], code[k] = m, REFINED_IN_M
                    continue
                mk = float(M_pts[k])
                w = _bracket_and_solve(lambda x: point(x, mk), wk, dw, lambda x: x,
                                       omega[0], omega[-1])
                if w is not None:
                    w_pts[k], code[k] = w, REFINED_IN_OMEGA
        closed = bool(np.allclose(line[0], line[-1]))
        labels = tuple(label_above(point, float(w), float(m)) for w, m in zip(w_pts, M_pts))
        yield Boundary(w_pts, M_pts, code, closed, labels[len(line) // 2], labels)


#: Relative step in M above a boundary vertex at which its label is read (the vertices are
#: refined to M_XTOL, far below it).
ABOVE = 1e-6


def label_above(point: PointLambda, omega: float, M: float) -> str:
    """BNE or RBNE from the sign of Lambda just above (omega, M) in M; 'undetermined' where
    Lambda is 0 or not finite there."""
    up = point(omega, M * (1 + ABOVE))
    return LABELS.get(int(np.sign(up)), "undetermined") if np.isfinite(up) else "undetermined"
