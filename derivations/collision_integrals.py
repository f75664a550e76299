"""Collision-integral engine: Sonine matrix elements of the Boltzmann-Lorentz operator.

Everything here is *derived* by SymPy from the weak form of the collision operator

    ∫dv1 ψ(v1) J0[F, G](v1) = σ12^(d-1) ∫dv1 ∫dv2 F(v1) G(v2) ∫dσ Θ(σ·g)(σ·g) [ψ(v1') - ψ(v1)],
    g = v1 - v2,  v1' = v1 - μ(1+α0)(σ·g)σ,  μ = m/(m+m0),

for Maxwellians F ∝ exp(-m0 v1²/2T0) (intruder) and G ∝ exp(-m v2²/2T) (gas) times
polynomials. No closed form is taken from the literature.

Units (chosen so that the reduced quantities of the paper come out directly):
n = n0 = 1, m = 2, T = 1, σ = 1, hence v_th = sqrt(2T/m) = 1 and
ν = n σ^(d-1) sqrt(2T/m) = 1; the intruder has m0 = 2M, T0 = γ, so m0 v²/2T0 = θ v² with
θ = m0 T/(m T0) = M/γ. Every matrix element is then a closed form in θ, μ, α0, d (plus the
overall χ0 ((1+ω)/2)^(d-1)); the Sonine indices are plain integer parameters.

Method (one routine, ``_moment``, does every integral):
1. v1 = G + A g, v2 = G - B g with A = 1/(1+θ), B = θ/(1+θ): the two Gaussians separate,
   θ v1² + v2² = (1+θ) G² + B g², Jacobian 1.
2. Frame e1 = ĝ, e2 ⟂ ĝ in the (ĝ, σ) plane, G = G1 e1 + G2 e2 + G⊥ with P = |G⊥|² in
   d-2 dimensions; σ·ĝ = c, the e2 component of σ is s = sqrt(1-c²).
3. G moments: <G1^2k> = (2k-1)!! (A/2)^k, the same for G2, <P^k> = ((d-2)/2)_k A^k.
4. ∫dσ Θ(σ·ĝ)(σ·ĝ)^n = π^((d-1)/2) Γ((n+1)/2)/Γ((n+d)/2);
   ∫d^dg (B/π)^(d/2) e^(-B g²) g^p = Γ((d+p)/2)/(Γ(d/2) B^(p/2)).
All Gamma functions combine into π^((d-1)/2)/Γ(d/2) times rational functions of d, so d
stays symbolic (or is an integer, which is faster). Results are cached (lru_cache).

Public matrix elements (projections onto ψ = V S^(j)(θV²), S^(k) = generalized Laguerre
polynomials of index d/2, the Sonine polynomials):
    lorentz_element(j, k)     L_jk = <V S^j | L0 | f0M V S^k>,  L0 X = -χ0 J0[X, fM]
    coupling_element(j, k)    K_jk = <V S^j | -χ0 J0[f0M, fM V S^k(V²)]>  (gas distortion)
    thermostat_element(j, k)  F_jk = <V S^j | F | f0M V S^k>,  F = -(ξ²/2)∇²_v, ξ² = ζT/m
    transfer_element(j, k)    T_jk: row j of the collisional transfer of a gas gradient fM S^k A
    norm(j)                   <V S^j | f0M V S^j>
    intruder_cooling_rate()   ζ0* from the energy moment                     (cf. (n6))
    gas_cooling_rate()        ζ* from the same machinery for gas-gas         (cf. (n5))
    gas_thermal_frequency()   ν_κ* = <VS|L|fM VS>/<VS|fM VS> of the gas       (cf. (a10))
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.rings import ring

from .symbols import M, alpha, alpha0, chi, chi0, d, gamma, omega, sphere_prefactor

#: Engine variables: theta = m0 T/(m T0), mu = m/(m+m0) (the paper's script-M).
theta = sp.Symbol("theta", positive=True)
mu = sp.Symbol("mu", positive=True)
#: kappa = mu (1 + alpha0), the variable of the emitted (Horner) numerators.
kappa = sp.Symbol("kappa", positive=True)

# Internal integration variables: a sparse polynomial ring (fast products), frame
# variables G1, G2, P, g, c, s and the parameters A = 1/(1+theta), kappa = mu(1+alpha0).
_FRAME, _G1, _G2, _P, _g, _c, _s, _A, _kap = ring("G1 G2 P g c s A kappa", QQ)


# --------------------------------------------------------------------------------------
# Sonine polynomials
# --------------------------------------------------------------------------------------
def sonine_coefficients(k: int, d_: sp.Expr = d) -> tuple[sp.Expr, ...]:
    """Coefficients s_i of S^(k)(x) = Σ_i s_i x^i, S^(k) = L_k^(d/2) (generalized Laguerre).

    S^(0) = 1, S^(1) = d/2 + 1 - x: the standard Sonine polynomials of kinetic theory.
    """
    a = sp.sympify(d_) / 2
    return tuple(
        sp.expand((-1) ** i * sp.rf(a + i + 1, k - i) / (sp.factorial(k - i) * sp.factorial(i)))
        for i in range(k + 1)
    )


def sonine(k: int, x: sp.Expr, d_: sp.Expr = d) -> sp.Expr:
    """S^(k)(x) as a polynomial in x."""
    return sum(c * x**i for i, c in enumerate(sonine_coefficients(k, d_)))


def _weight_moment(poly_x: sp.Expr, x: sp.Symbol, d_: sp.Expr) -> sp.Expr:
    """<h> = ∫ x^(d/2) e^(-x) h(x) dx / Γ(d/2+1) for a polynomial h; <x^i> = (d/2+1)_i."""
    p = sp.Poly(sp.expand(poly_x), x)
    a = sp.sympify(d_) / 2
    return sp.expand(sum(c * sp.rf(a + 1, m[0]) for m, c in zip(p.monoms(), p.coeffs())))


# --------------------------------------------------------------------------------------
# The one integral: Gaussian average over (v1, v2) and hemisphere average over sigma
# --------------------------------------------------------------------------------------
def _frame_vectors():
    """(v1, v1', v2) as (e1, e2) components in the collision frame; all carry +G⊥."""
    B = 1 - _A
    v1 = (_G1 + _A * _g, _G2)
    v1p = (_G1 + _A * _g - _kap * _g * _c**2, _G2 - _kap * _g * _c * _s)
    v2 = (_G1 - B * _g, _G2)
    return v1, v1p, v2


def _dot(u, w):
    return u[0] * w[0] + u[1] * w[1] + _P


@lru_cache(maxsize=None)
def _d_factor(k: int, l: int, m: int, d_: sp.Expr) -> sp.Expr:
    """d-dependent part of the monomial P^k g^l c^m (times the weight's (σ·g) = g c):
    <P^k>/A^k · ∫dσ Θ c^(m+1) · ∫d^dg (B/π)^(d/2) e^(-Bg²) g^(l+1), without the common
    factor (_common / _common_odd) and the powers of B.

    Even l, m (integrand even in σ): relative to π^((d-1)/2)/Γ(d/2),
        m!/2 ... = (m/2)!/((d+1)/2)_(m/2) · ((d+1)/2)_(l/2).
    Odd l, m (integrand odd in σ, e.g. collisional transfer): relative to π^(d/2)/Γ(d/2),
        (1/2) (3/2)_mh (d/2+1)_lh / (d/2+1)_mh,  mh = (m-1)/2, lh = (l-1)/2.
    """
    h = sp.Rational(1, 2)
    perp = sp.rf((d_ - 2) * h, k)                                       # <P^k> / A^k
    if l % 2 == 0 and m % 2 == 0:
        return sp.cancel(perp * sp.factorial(m // 2) / sp.rf((d_ + 1) * h, m // 2)
                         * sp.rf((d_ + 1) * h, l // 2))
    if l % 2 == 1 and m % 2 == 1:
        mh, lh = (m - 1) // 2, (l - 1) // 2
        return sp.cancel(perp * h * sp.rf(3 * h, mh) / sp.rf(d_ * h + 1, mh) * sp.rf(d_ * h + 1, lh))
    raise ValueError("powers of g and c of different parity")


@dataclass(frozen=True)
class _Rat:
    """num(theta, kappa) / (theta^a (1+theta)^b): the rational part of a moment."""

    num: object
    a: int
    b: int

    def __add__(self, other: "_Rat") -> "_Rat":
        R = self.num.ring
        th, one = R.gens[0], R.one
        a, b = max(self.a, other.a), max(self.b, other.b)
        n = (self.num * th ** (a - self.a) * (one + th) ** (b - self.b)
             + other.num * th ** (a - other.a) * (one + th) ** (b - other.b))
        return _Rat(n, a, b).reduced()

    def scaled(self, c, theta_power: int = 0) -> "_Rat":
        """c theta^theta_power × self, c a domain element."""
        th = self.num.ring.gens[0]
        n, a = self.num * c, self.a - theta_power
        if a < 0:
            n, a = n * th ** (-a), 0
        return _Rat(n, a, self.b).reduced()

    def reduced(self) -> "_Rat":
        R = self.num.ring
        th = R.gens[0]
        n, a, b = self.num, self.a, self.b
        if not n:
            return _Rat(n, 0, 0)
        while a and min(m[0] for m in n.itermonoms()) > 0:
            n, a = n.quo(th), a - 1
        while b:
            q, r = n.div(R.one + th)
            if r:
                break
            n, b = q, b - 1
        return _Rat(n, a, b)

    def as_expr(self, alpha_: sp.Expr = alpha0, factor: bool = True, horner: bool = False) -> sp.Expr:
        """The rational part with kappa = mu(1 + alpha_); ``horner``: the numerator nested in
        theta, then kappa, left in the symbols theta and ``kappa`` (for the generator: few
        operations, no large cancelling powers in floating point)."""
        if horner:
            return _horner(self.num) / (theta**self.a * (1 + theta) ** self.b)
        n = self.num.as_expr(theta, mu * (1 + alpha_))
        if factor:
            n = sp.factor(n)
        return n / (theta**self.a * (1 + theta) ** self.b)


def _horner(num) -> sp.Expr:
    """Σ c_ij theta^i kappa^j as nested Horner sums in theta, then kappa."""
    def nest(coeffs: dict, x: sp.Symbol) -> sp.Expr:
        e = sp.Integer(0)
        for p in range(max(coeffs), -1, -1):
            e = e * x + coeffs.get(p, 0)
        return e

    rows: dict[int, dict[int, sp.Expr]] = {}
    for (i, j), c in num.items():
        rows.setdefault(i, {})[j] = num.ring.domain.to_sympy(c)
    return nest({i: nest(r, kappa) for i, r in rows.items()}, theta)


@lru_cache(maxsize=None)
def _domain(d_: sp.Expr):
    """Coefficient domain: QQ for an integer d, QQ(d) for a symbolic one."""
    return QQ if d_.is_Integer else QQ.frac_field(*sorted(d_.free_symbols, key=str))


def _moment(integrand, d_: sp.Expr) -> _Rat:
    """∫dv1 dv2 f0M fM ∫dσ Θ(σ·g)(σ·g) [integrand] / common factor, for a polynomial
    integrand in the frame variables (G1, G2, P, g, c, s): a rational function of theta,
    kappa, d. The common factor is _common(d) for integrands even in σ and _common_odd(d)
    for odd ones (the caller knows which)."""
    acc: dict[tuple[int, int, int, int, int], object] = {}
    for (i1, i2, k, l, m, n, ea, ek), coeff in integrand.iterterms():
        if i1 % 2 or i2 % 2:
            continue  # odd Gaussian moments vanish
        if n % 2:
            raise ValueError("odd power of s survived the G2 average")
        # <G1^i1 G2^i2 P^k> = (i1-1)!!(i2-1)!! (A/2)^((i1+i2)/2) ((d-2)/2)_k A^k
        gm = coeff * QQ(int(sp.factorial2(i1 - 1) * sp.factorial2(i2 - 1)), 2 ** ((i1 + i2) // 2))
        apow = ea + (i1 + i2) // 2 + k
        for t in range(n // 2 + 1):  # s^(2j) = (1-c²)^j
            key = (k, l, m + 2 * t, apow, ek)
            acc[key] = acc.get(key, QQ(0)) + gm * QQ(int(sp.binomial(n // 2, t) * (-1) ** t))
    # g-integral: B^(-l/2) (even) or B^(-(l+1)/2) (odd), B^(-1) = (1+theta)/theta; and
    # A^a = (1+theta)^(-a): common denominator theta^J (1+theta)^I.
    dom = _domain(d_)
    R, th, ka = ring("theta kappa", dom)
    wpow = {key: (key[1] + key[1] % 2) // 2 for key in acc}
    J = max(wpow.values(), default=0)
    I = max((key[3] for key in acc), default=0)
    num = R.zero
    for key, c in acc.items():
        if not c:
            continue
        k, l, m, apow, ek = key
        weight = dom.from_sympy(_d_factor(k, l, m, d_)) * dom.convert(c)
        num += weight * th ** (J - wpow[key]) * (R.one + th) ** (I - apow + wpow[key]) * ka**ek
    return _Rat(num, J, I).reduced()


def _common(d_: sp.Expr) -> sp.Expr:
    """pi^((d-1)/2)/Gamma(d/2) B^(-1/2), B = theta/(1+theta): the factor every moment even
    in σ shares."""
    return sphere_prefactor(d_) * sp.sqrt((1 + theta) / theta)


def _common_odd(d_: sp.Expr) -> sp.Expr:
    """pi^(d/2)/Gamma(d/2): the factor of moments odd in σ (collisional transfer)."""
    return sp.pi ** (d_ / 2) / sp.gamma(d_ / 2)


def _self_moment_raw(p: int, q: int, d_: sp.Expr) -> _Rat:
    """W(p,q) = ∫∫∫ [(v1'·v1)(v1'²)^p - (v1²)^(p+1)] (v1²)^q  (intruder X at v1)."""
    v1, v1p, _ = _frame_vectors()
    e = (_dot(v1p, v1) * _dot(v1p, v1p) ** p - _dot(v1, v1) ** (p + 1)) * _dot(v1, v1) ** q
    return _moment(e, d_)


def _coupling_moment_raw(p: int, q: int, d_: sp.Expr) -> _Rat:
    """Wc(p,q) = ∫∫∫ [(v1'·v2)(v1'²)^p - (v1·v2)(v1²)^p] (v2²)^q  (gas X at v2)."""
    v1, v1p, v2 = _frame_vectors()
    e = (_dot(v1p, v2) * _dot(v1p, v1p) ** p - _dot(v1, v2) * _dot(v1, v1) ** p) * _dot(v2, v2) ** q
    return _moment(e, d_)


@lru_cache(maxsize=None)
def _energy_moment(d_: sp.Expr) -> _Rat:
    """E = ∫∫∫ [v1'² - v1²]."""
    v1, v1p, _ = _frame_vectors()
    return _moment(_dot(v1p, v1p) - _dot(v1, v1), d_)


def _transfer_moment_raw(p: int, q: int, d_: sp.Expr) -> _Rat:
    """Wt(p,q) = ∫∫∫ [(σ·v1')(v1'²)^p - (σ·v1)(v1²)^p] (v2²)^q  (odd in σ)."""
    v1, v1p, v2 = _frame_vectors()
    sig = (_c, _s)

    def sdot(u):
        return sig[0] * u[0] + sig[1] * u[1]

    e = (sdot(v1p) * _dot(v1p, v1p) ** p - sdot(v1) * _dot(v1, v1) ** p) * _dot(v2, v2) ** q
    return _moment(e, d_)


# --------------------------------------------------------------------------------------
# Persistent table of the moments (the slow part at high Sonine order)
# --------------------------------------------------------------------------------------
#: W(p, q) for integer d are stored, exactly, in derivations/tables/moments_d<d>.json,
#: keyed by a SHA-256 of the source of the functions that define them (_moment and the
#: *_raw moments below it): any change to those invalidates the table, which is then
#: ignored (every moment is recomputed live) until ``python -m tools.regenerate`` rewrites it.
TABLE_DIR = Path(__file__).resolve().parent / "tables"
_RAW = {"self": "_self_moment_raw", "coupling": "_coupling_moment_raw", "transfer": "_transfer_moment_raw"}


def engine_digest() -> str:
    """SHA-256 of the source of everything a stored moment depends on."""
    import inspect

    h = hashlib.sha256()
    for obj in (_frame_vectors, _dot, _d_factor, _Rat.__add__, _Rat.scaled, _Rat.reduced, _domain, _moment,
                *(globals()[n] for n in _RAW.values())):
        h.update(inspect.getsource(obj).encode())
    return h.hexdigest()


def table_path(d_: int) -> Path:
    return TABLE_DIR / f"moments_d{int(d_)}.json"


@lru_cache(maxsize=None)
def _table(d_: int) -> dict:
    """{(kind, p, q): _Rat} from the stored table, or {} if it is absent or stale."""
    path = table_path(d_)
    if not path.exists():
        return {}
    data = json.loads(path.read_text())
    if data.get("engine_sha256") != engine_digest():
        return {}
    R = ring("theta kappa", QQ)[0]
    out = {}
    for key, entry in data["moments"].items():
        kind, p, q = key.split("/")
        num = R.from_dict({(i, j): QQ(int(n), int(m)) for i, j, n, m in entry["num"]})
        out[(kind, int(p), int(q))] = _Rat(num, entry["a"], entry["b"])
    return out


def _serialise(r: _Rat) -> dict:
    terms = sorted((int(i), int(j), int(c.numerator), int(c.denominator)) for (i, j), c in r.num.items())
    return {"a": r.a, "b": r.b, "num": [list(t) for t in terms]}


def table_text(d_: int, max_index: int) -> str:
    """The table text for W(p, q), p, q <= max_index (computed live where not stored)."""
    d_ = sp.Integer(int(d_))
    moments = {}
    for kind in _RAW:
        for p in range(max_index + 1):
            for q in range(max_index + 1):
                if kind == "transfer" and q > 1:
                    continue  # sources need only the gas's S^0, S^1 gradients
                moments[f"{kind}/{p}/{q}"] = _serialise(_stored_moment(kind, p, q, d_))
    return json.dumps({"engine_sha256": engine_digest(), "d": int(d_), "max_index": max_index,
                       "moments": moments}, sort_keys=True, indent=0) + "\n"


@lru_cache(maxsize=None)
def _stored_moment(kind: str, p: int, q: int, d_: sp.Expr) -> _Rat:
    if d_.is_Integer:
        hit = _table(int(d_)).get((kind, p, q))
        if hit is not None:
            return hit
    return globals()[_RAW[kind]](p, q, d_)


def _self_moment(p: int, q: int, d_: sp.Expr) -> _Rat:
    return _stored_moment("self", p, q, d_)


def _coupling_moment(p: int, q: int, d_: sp.Expr) -> _Rat:
    return _stored_moment("coupling", p, q, d_)


def _transfer_moment(p: int, q: int, d_: sp.Expr) -> _Rat:
    return _stored_moment("transfer", p, q, d_)


def _combine(moment, sj, sk, theta_powers, d_: sp.Expr) -> _Rat:
    """Σ_pq s_jp s_kq theta^(tp(p,q)) moment(p, q): a Sonine matrix element's rational part."""
    dom = _domain(d_)
    total = None
    for p, a in enumerate(sj):
        for q, b in enumerate(sk):
            term = moment(p, q, d_).scaled(dom.from_sympy(sp.sympify(a * b)), theta_powers(p, q))
            total = term if total is None else total + term
    return total


def _sigma12() -> sp.Expr:
    return ((1 + omega) / 2) ** (d - 1)


# --------------------------------------------------------------------------------------
# Public matrix elements (reduced units, see module docstring)
# --------------------------------------------------------------------------------------
@lru_cache(maxsize=None)
def lorentz_element(j: int, k: int, d_: sp.Expr = d, horner: bool = False) -> sp.Expr:
    """L_jk = <V S^j(θV²) | L0 | f0M V S^k(θV²)>, L0 X = -χ0 J0[X, fM], in θ, μ, α0."""
    d_ = sp.sympify(d_)
    sj, sk = sonine_coefficients(j, d_), sonine_coefficients(k, d_)
    w = _combine(_self_moment, sj, sk, lambda p, q: p + q, d_)
    return -chi0 * _sigma12().subs(d, d_) * _common(d_) * w.as_expr(factor=j + k < 3 and not horner, horner=horner)


@lru_cache(maxsize=None)
def coupling_element(j: int, k: int, d_: sp.Expr = d, horner: bool = False) -> sp.Expr:
    """K_jk = <V S^j(θV²) | -χ0 J0[f0M, fM V S^k(V²)]>: the intruder row j fed by the gas's
    first-order distortion fM V S^k (gas Sonine variable m V²/2T = V²)."""
    d_ = sp.sympify(d_)
    sj, sk = sonine_coefficients(j, d_), sonine_coefficients(k, d_)
    w = _combine(_coupling_moment, sj, sk, lambda p, q: p, d_)
    return -chi0 * _sigma12().subs(d, d_) * _common(d_) * w.as_expr(factor=j + k < 3 and not horner, horner=horner)


@lru_cache(maxsize=None)
def transfer_element(j: int, k: int, d_: sp.Expr = d, horner: bool = False) -> sp.Expr:
    """T_jk: row j of the collisional-transfer source from a gas gradient,
    ∫ V S^j(θV²)·J0^(1) = T_jk A for a gas gradient ∇fM = fM S^k(V²) A.

    J0^(1) is the first-order term of the Enskog-Lorentz operator with the partner at
    r + σ12 σ, f(r + σ12σ) ≈ f + σ12 σ·∇f. Its weak form is
    ∫ψ J0^(1) = χ0 σ12^d ∫∫ f0M(v1) (σ·∇f)(v2) ∫dσ Θ(σ·g)(σ·g) [ψ(v1') - ψ(v1)]. The row
    of a vector equation sums over components, each with a unit gradient: Σ_i (ψ_i, σ_i),
    i.e. the contraction σ·ψ. The gradient of χ0 is not included here."""
    d_ = sp.sympify(d_)
    sj, sk = sonine_coefficients(j, d_), sonine_coefficients(k, d_)
    w = _combine(_transfer_moment, sj, sk, lambda p, q: p, d_)
    return chi0 * ((1 + omega) / 2) ** d_ * _common_odd(d_) * w.as_expr(factor=j + k < 3 and not horner, horner=horner)


def norm(j: int, d_: sp.Expr = d) -> sp.Expr:
    """<V S^j | f0M V S^j> = ∫ f0M V² (S^j)² = d (T0/m0) <(S^j)²> = d/(2θ) (d/2+1)_j / j!."""
    x = sp.Symbol("x")
    return sp.factor(sp.sympify(d_) / (2 * theta) * _weight_moment(sonine(j, x, d_) ** 2, x, d_))


def thermostat_element(j: int, k: int, d_: sp.Expr = d, zeta_star: sp.Expr | None = None) -> sp.Expr:
    """F_jk = <V S^j | F | f0M V S^k>, F X = -(ξ²/2)∇²_v X, ξ² = ζT/m = ζ*/2 (same
    acceleration for both species). By parts: ∫ψ F X = -(ξ²/2)∫ X ∇²ψ, and
    ∇²(V S(θV²)) = 2θ V [(d+2) S' + 2x S''], x = θV²."""
    if zeta_star is None:
        zeta_star = sp.Symbol("zeta_star", positive=True)
    x = sp.Symbol("x")
    Sj, Sk = sonine(j, x, d_), sonine(k, x, d_)
    lap = 2 * theta * ((sp.sympify(d_) + 2) * sp.diff(Sj, x) + 2 * x * sp.diff(Sj, x, 2))
    xi2 = zeta_star / 2
    # ∫ f0M V² h(x) = d/(2θ) <h>
    return sp.factor(-xi2 / 2 * sp.sympify(d_) / (2 * theta) * _weight_moment(Sk * lap, x, d_))


def intruder_cooling_rate(d_: sp.Expr = d) -> sp.Expr:
    """ζ0* = -(m0/(d n0 T0 ν)) ∫ V² (χ0 J0[f0M, fM]) = -(2θ/d) χ0 σ12^(d-1) E, in θ, μ, α0."""
    d_ = sp.sympify(d_)
    return -2 * theta / d_ * chi0 * _sigma12().subs(d, d_) * _common(d_) * _energy_moment(d_).as_expr()


def gas_cooling_rate(d_: sp.Expr = d) -> sp.Expr:
    """ζ* = -(m/(d n T ν)) ∫ V² χ J[fM, fM]: the same energy moment with θ = 1, μ = 1/2,
    α0 -> α, σ12 -> σ, χ0 -> χ."""
    d_ = sp.sympify(d_)
    e = -2 / d_ * chi * _common(d_) * _energy_moment(d_).as_expr(alpha)
    return sp.factor(e.subs({theta: 1, mu: sp.Rational(1, 2)}))


def gas_thermal_frequency(d_: sp.Expr = d) -> sp.Expr:
    """ν_κ* = <VS|L|fM V S>/<VS|fM V S> for the gas, L X = -χ(J[X,fM] + J[fM,X]), S = S^(1):
    the heat-conduction frequency of the heated gas (no ζ term: F_11 = 0)."""
    sub = {theta: 1, mu: sp.Rational(1, 2), alpha0: alpha, chi0: chi, omega: 1}
    element = (lorentz_element(1, 1, d_) + coupling_element(1, 1, d_)).subs(sub)
    return sp.factor(sp.cancel(element / norm(1, d_).subs(theta, 1)))


def to_state(expr: sp.Expr) -> sp.Expr:
    """θ -> M/γ, μ -> 1/(1+M), κ -> (1+α0)/(1+M): engine variables in the state symbols."""
    return expr.subs({theta: M / gamma, mu: 1 / (1 + M), kappa: (1 + alpha0) / (1 + M)})
