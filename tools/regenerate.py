"""Regenerate generated/ from derivations/: ``python -m tools.regenerate [--check]``.

For each dimension with a closure (derivations.closures.CLOSURES) the SymPy expressions
of the derivations are specialised to that d, reduced by common-subexpression
elimination, printed as Python/numba source and rendered through
tools/templates/dimension_module.py.j2 into generated/<closure>_d<d>.py.

Output is byte-identical from run to run: SymPy's printing and CSE are ordered, the
process runs with PYTHONHASHSEED=0 (it re-executes itself if needed), and the header
carries a SHA-256 of the inputs (derivation sources, this file, the template) rather
than a date. ``--check`` regenerates into memory and exits 1 if generated/ is stale
(minutes: the Sonine orders 3 ... 6 are large); ``--check-digest`` only compares the header
digests with the sources' (seconds; what the default test run uses).
"""
from __future__ import annotations

import argparse
import hashlib
import importlib
import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import jinja2
import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

ROOT = Path(__file__).resolve().parent.parent
GENERATED = ROOT / "generated"
TEMPLATES = ROOT / "tools" / "templates"

FIELDS = (
    "gamma", "dgamma_dphi", "chi", "chi0", "p_star", "beta", "zeta_star", "zeta0_star",
    "nu_D_star", "D0_star", "D_star", "DT_star", "Lambda", "iterations",
)


@dataclass(frozen=True)
class SonineOrder:
    """One Sonine approximation of (D0*, D^T*, D*): where its formulas come from.

    ``module`` is a derivation module whose ``coefficients(d)`` returns the dict
    {"D0_star", "DT_star", "D_star"} of SymPy expressions in the symbols of STATE; it is
    emitted as the kernel ``transport_sonine<N>`` and dispatched on by ``evaluate``.
    """

    module: str
    labels: str  # the paper's equation labels, for the kernel's docstring
    extra_sources: tuple[str, ...] = ()  # further derivation files it reads (for the digest)
    #: True: ``module.system(N, d)`` gives the matrix elements and sources of the order-N
    #: Galerkin problem; they are emitted as ``sonine_system<N>`` and the N x N solve runs
    #: in the template's ``galerkin_solve`` (closed forms grow too fast beyond N = 2).
    galerkin: bool = False


_HIGHER = ("derivations/collision_integrals.py", "derivations/tables/moments_d{d}.json")
#: Highest Sonine order emitted (derivations.higher_sonine derives up to its N_MAX).
KERNEL_N_MAX = 6

#: The Sonine orders emitted for every dimension. A new order is one entry here plus its
#: derivation module (docs/THEORY.md, "Adding a Sonine order").
SONINE_ORDERS = {
    1: SonineOrder("derivations.first_sonine", "(n2), (n3), (5)"),
    2: SonineOrder("derivations.second_sonine", "(a1)-(a12)", ("derivations/collision_integrals.py",)),
    **{n: SonineOrder("derivations.higher_sonine", "Galerkin solve behind (a1)-(a3)", _HIGHER, galerkin=True)
       for n in range(3, KERNEL_N_MAX + 1)},
}

#: The pieces of ``derivations.higher_sonine.system`` the order-N kernels are made of.
SYSTEM_LAYOUT = ("A", "sB", "sA", "sC", "K", "G", "gA", "gB")
#: Points per block in the drivers of the Galerkin orders: the block kernel
#: ``transport_block<N>`` runs the same straight-line code on a block of points, a loop
#: the compiler vectorises (SIMD across points); its ~1000 numeric constants are set up
#: once per call, and 128 columns of 12 inputs (12 kB) stay in L1.
BLOCK = 128
#: numba options of the block kernels. error_model="numpy": a float division does not
#: test for zero (it would give inf/nan, which chain.require_finite reports; no branch in
#: the loop, so it vectorises). fastmath contract only (fused multiply-add: one rounding
#: instead of two; no reassociation, no assumption that values are finite, so NaN and
#: inf propagate as without it).
BLOCK_OPTIONS = 'cache=True, error_model="numpy", fastmath={"contract"}'


@dataclass
class Function:
    """A scalar kernel; with ``block``, a loop over points i < n of the same body, reading
    the variables ``args`` from the rows of x[:, i] and writing ``returns`` to out[:, i]."""

    name: str
    args: list[str]
    doc: str
    body: list[tuple[str, str]]
    returns: str
    block: bool = False

    @property
    def outputs(self) -> list[str]:
        return [r.strip() for r in self.targets.split(",")]

    @property
    def targets(self) -> str:
        """The output names, comma-separated: the left-hand side of a call in ``evaluate``."""
        return self.returns.strip("()")

    def call(self, parameters: tuple[str, ...], args: list[str] | None = None) -> str:
        """The argument list of a call from inside ``evaluate``'s loop over points i:
        parameters are element i of the driver's arrays, every other argument the local
        variable of the same name."""
        return ", ".join(f"{a}[i]" if a in parameters else a for a in (self.args if args is None else args))


class KernelPrinter(PythonCodePrinter):
    """Python source that numba compiles: math.* functions, float literals for rationals.

    ``reciprocal``: negative powers as 1.0/x**k (numba's x**-k is a call that stops the
    loop vectoriser; the block kernels need straight-line arithmetic)."""

    def __init__(self, reciprocal: bool = False) -> None:
        super().__init__({"fully_qualified_modules": True, "standard": "python3"})
        self.reciprocal = reciprocal

    def _print_Rational(self, expr: sp.Rational) -> str:
        return f"({float(expr.p)!r}/{float(expr.q)!r})"

    def _print_Pow(self, expr: sp.Pow, rational: bool = False) -> str:
        base, exp = expr.as_base_exp()
        if exp == sp.Rational(1, 2):
            return f"math.sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"(1.0/math.sqrt({self._print(base)}))"
        if exp.is_Rational and exp.q == 2:
            # x**(k/2) = sqrt(x)**k: exact integer power of a correctly rounded sqrt.
            if self.reciprocal and exp.p < 0:
                return f"(1.0/math.sqrt({self._print(base)})**{int(-exp.p)})"
            return f"math.sqrt({self._print(base)})**{int(exp.p)}"
        if self.reciprocal and exp.is_Integer and exp < -1:
            return f"(1.0/{self.parenthesize(base, 1000)}**{int(-exp)})"
        return super()._print_Pow(expr, rational)


def emit(name: str, args, outputs: dict[str, sp.Expr], doc: str, reciprocal: bool = False) -> Function:
    """CSE-reduce ``outputs`` and print them as the body of a scalar kernel."""
    printer = KernelPrinter(reciprocal)
    names = list(outputs)
    exprs = [sp.sympify(outputs[k]) for k in names]
    replacements, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("t"), order="canonical")
    body = [(printer.doprint(s), printer.doprint(e)) for s, e in replacements]
    body += [(k, printer.doprint(e)) for k, e in zip(names, reduced)]
    returns = names[0] if len(names) == 1 else "(" + ", ".join(names) + ")"
    arg_names = [str(a) for a in args]
    free = set().union(*(e.free_symbols for e in exprs)) if exprs else set()
    missing = {str(s) for s in free} - set(arg_names)
    if missing:
        raise RuntimeError(f"{name}: expressions use symbols not in the argument list: {missing}")
    return Function(name, arg_names, doc, body, returns)


def dimension_functions(d: int) -> tuple[list[Function], list[int], list[str]]:
    """All kernels for one dimension, and the Sonine orders and sources they came from."""
    from derivations import closures, contact_rule, cooling_rates, equation_of_state, first_sonine
    from derivations import temperature_ratio, thermal_diffusion_factor as tdf
    from derivations.symbols import (
        M, STATE, alpha, alpha0, chi, chi0, contact, dchi, dchi0, dmu0, gamma, omega, phi,
    )

    cl = closures.CLOSURES[d]
    dim = d
    d = sp.Integer(dim)  # exact, so that pi**((d-1)/2) and Gamma(d/2) stay symbolic
    sources = dimension_sources(dim)
    fns = [
        emit("closures", [phi, omega], {
            "chi": cl.chi, "dchi": cl.dchi, "chi0": cl.chi0, "dchi0": cl.dchi0,
            "dmu0": cl.dmu0 if cl.dmu0 is not None else sp.Float(0.0),
        }, f"(chi, dchi/dphi, chi0, dchi0/dphi, phi d(mu0/T)/dphi): {cl.name}. (7.2)-(7.4)"),
        # the standard Enskog equation's value of the slot dmu0 (contact_rule, K6-K7)
        emit("transfer_standard", [phi, omega, chi0, dchi0], {str(dmu0): contact_rule.standard_transfer(d)},
             "X(1/2) = 2^d phi ((1+omega)/2)^d (chi0 + phi dchi0/2): the grad-n transfer coefficient "
             "of the standard Enskog equation (chi0 at the midpoint), in the slot of phi d(mu0/T)/dphi. (K6)"),
        emit("contact_transfer", [phi, omega, chi0, dchi0, contact], {"X": contact_rule.transfer_coefficient(contact, d)},
             "X(c): the grad-n transfer coefficient with chi0 read at the fraction c of sigma12 from the intruder. (K6)"),
        emit("consistent_contact", [phi, omega, chi0, dchi0, dmu0], {"c_star": contact_rule.consistent_contact(d)},
             "c* with X(c*) = phi d(mu0/T)/dphi: the contact point of the revised equation. (K8)"),
        emit("gamma_min", [M, alpha0], {"g": temperature_ratio.gamma_min()},
             "Lower end of the bracket of gamma: the zero of the bracket of (n6)."),
        emit("residual", [gamma, M, omega, alpha, alpha0, chi, chi0],
             {"F": temperature_ratio.residual(d)}, "F = gamma zeta0* - M zeta*. (n4.1)"),
        emit("residual_dgamma", [gamma, M, omega, alpha, alpha0, chi, chi0],
             {"dF": temperature_ratio.residual_dgamma(d)}, "dF/dgamma, for Newton. (n4.1)"),
        emit("gamma_cubic", [M, omega, alpha, alpha0, chi, chi0],
             dict(zip(("p", "q"), temperature_ratio.cubic(d))),
             "(p, q): (n4.1) is s**3 + p s + q = 0 in s = sqrt(M + gamma); the solver's start."),
        emit("dgamma_dphi", [M, omega, alpha, alpha0, gamma, chi, dchi, chi0, dchi0],
             {"dgamma_dphi_": temperature_ratio.dgamma_dphi(d)},
             "d gamma/d phi by implicit differentiation of (n4.1). (n7)"),
        emit("state", [M, omega, phi, alpha, alpha0, gamma, chi, dchi, chi0], {
            "p_star": equation_of_state.pressure(d), "beta": equation_of_state.beta(d),
            "zeta_star": cooling_rates.zeta_star(d), "zeta0_star": cooling_rates.zeta0_star(d),
            "nu_D_star": first_sonine.nu_D_star(d),
        }, "(p*, beta, zeta*, zeta0*, nu_D*). (n1), (2.2), (n5), (n6), (n4)"),
        emit("thermal_diffusion_factor", [tdf.p, tdf.b, tdf.D0, tdf.D, tdf.DT, tdf.g],
             {"Lambda": tdf.thermal_diffusion_factor()}, "Lambda. (4)"),
        emit("strong_gravity_limit", [tdf.b, tdf.D0, tdf.D],
             {"Lambda": tdf.strong_gravity_limit()}, "lim Lambda/|g*| for g* -> -inf. (4), (7)"),
    ]
    orders = []
    for order, entry in SONINE_ORDERS.items():
        orders.append(order)
        if entry.galerkin:
            fns.extend(galerkin_functions(order, d, importlib.import_module(entry.module), entry.labels))
            continue
        c = importlib.import_module(entry.module).coefficients(d)
        fns.append(emit(f"transport_sonine{order}", list(STATE),
                        {k: c[k] for k in ("D0_star", "DT_star", "D_star")},
                        f"(D0*, D^T*, D*) in Sonine order {order}. {entry.labels}"))
    return fns, orders, sources


def dimension_sources(dim: int) -> list[str]:
    """The derivation files (and stored tables) the module for dimension ``dim`` is made from."""
    sources = ["derivations/closures.py", "derivations/contact_rule.py", "derivations/equation_of_state.py",
               "derivations/cooling_rates.py", "derivations/temperature_ratio.py",
               "derivations/first_sonine.py", "derivations/thermal_diffusion_factor.py"]
    for entry in SONINE_ORDERS.values():
        for path in [entry.module.replace(".", "/") + ".py", *entry.extra_sources]:
            path = path.format(d=dim)
            if path not in sources:
                sources.append(path)
    return sources


def stale_digests() -> list[Path]:
    """Generated modules whose header digest is not that of their sources now: the quick
    freshness check (regeneration is deterministic, so equal inputs give equal bytes; the
    full byte comparison, ``--check``, takes minutes with the high Sonine orders)."""
    from derivations.closures import CLOSURES

    stale = []
    for d in sorted(CLOSURES):
        path = GENERATED / f"kernels_d{d}.py"
        want = f"# sources-sha256: {digest(dimension_sources(int(d)))}"
        if not path.exists() or want not in path.read_text().splitlines()[:8]:
            stale.append(path)
    return stale


def elimination(n: int, a, rhs: list[list[str]], tag: str) -> tuple[list[tuple[str, str]], list[list[str]]]:
    """Straight-line Gaussian elimination of the n x n system a x = rhs (a[r][c], rhs[col][r]:
    names of local variables), every right-hand side at once, and back substitution.

    No pivoting: the pivots are the diagonal of the Sonine matrices, which dominate (the
    basis is orthogonal in the Maxwellian weight); measured against 50-digit mpmath on the
    grid of tests/test_sonine_kernels.py, the error equals that of partial pivoting
    (6.8e-12 worst at N = 6). Code without branches is what lets the block loop vectorise.
    Returns the lines and the solution names x[col][r]."""
    a = [list(row) for row in a]
    rhs = [list(col) for col in rhs]
    lines: list[tuple[str, str]] = []
    for c in range(n):
        lines.append((f"{tag}p{c}", f"1.0/{a[c][c]}"))
        for r in range(c + 1, n):
            f = f"{tag}f{r}_{c}"
            lines.append((f, f"{a[r][c]}*{tag}p{c}"))
            for j in range(c + 1, n):
                new = f"{tag}a{r}_{j}_{c}"
                lines.append((new, f"{a[r][j]} - {f}*{a[c][j]}"))
                a[r][j] = new
            for k, col in enumerate(rhs):
                new = f"{tag}b{k}_{r}_{c}"
                lines.append((new, f"{col[r]} - {f}*{col[c]}"))
                col[r] = new
    x = [[""] * n for _ in rhs]
    for c in range(n - 1, -1, -1):
        for k, col in enumerate(rhs):
            terms = "".join(f" - {a[c][j]}*{x[k][j]}" for j in range(c + 1, n))
            x[k][c] = f"{tag}x{k}_{c}"
            lines.append((x[k][c], f"({col[c]}{terms})*{tag}p{c}" if terms else f"{col[c]}*{tag}p{c}"))
    return lines, x


def galerkin_functions(N: int, d: sp.Expr, module, labels: str) -> list[Function]:
    """``transport_block<N>`` and ``transport_sonine<N>`` of a Galerkin order.

    The block kernel is one straight-line body per point, looped over a block of points
    (the loop the compiler vectorises): theta = M/gamma, kappa = (1+alpha0)/(1+M); every
    matrix element and source of ``module.system(N, d)`` (CSE-reduced together); the gas's
    distortions g = G^-1 (gA, gB) (N-1 polynomials S^1 ... S^(N-1)); then
    b = A^-1 (sB, sA - K g_A, sC - K g_B) and D = -gamma b_0 (derivations/higher_sonine.py),
    both solves unrolled (``elimination``). ``transport_sonine<N>`` is the same for one point."""
    from derivations.symbols import STATE

    pieces = module.system(N, d)
    outputs = {}
    for name in SYSTEM_LAYOUT:
        m = pieces[name]
        for i in range(m.rows):
            for j in range(m.cols):
                v = m[i, j]  # a plain number would print as an int
                outputs[f"{name}_{i}_{j}" if m.cols > 1 else f"{name}_{i}"] = sp.Float(float(v)) if v.is_Number else v
    state = [str(a) for a in STATE]
    system = emit(f"transport_block{N}", list(module.SYSTEM_ARGS), outputs, "", reciprocal=True)
    body = [("theta", "M/gamma"), ("kappa", "(1.0 + alpha0)/(1.0 + M)"), *system.body]
    n1 = N - 1
    g_lines, g = elimination(n1, [[f"G_{i}_{j}" for j in range(n1)] for i in range(n1)],
                             [[f"gA_{i}" for i in range(n1)], [f"gB_{i}" for i in range(n1)]], "g")
    body += g_lines
    rhs = [[f"sB_{i}" for i in range(N)]]
    for k, (src, name) in enumerate((("sA", "rA"), ("sC", "rC"))):
        col = []
        for i in range(N):
            body.append((f"{name}_{i}", f"{src}_{i}" + "".join(f" - K_{i}_{j}*{g[k][j]}" for j in range(n1))))
            col.append(f"{name}_{i}")
        rhs.append(col)
    a_lines, b = elimination(N, [[f"A_{i}_{j}" for j in range(N)] for i in range(N)], rhs, "a")
    body += a_lines
    body += [("D0_star", f"-gamma*{b[0][0]}"), ("DT_star", f"-gamma*{b[1][0]}"), ("D_star", f"-gamma*{b[2][0]}")]
    block = Function(f"transport_block{N}", state,
                     f"(D0*, D^T*, D*) in Sonine order {N} at points i < n: {labels}, x: rows {', '.join(state)}.",
                     body, "(D0_star, DT_star, D_star)", block=True)
    one = [("x", f"np.empty(({len(state)}, 1))"), ("r", "np.empty((3, 1))"),
           *[(f"x[{k}, 0]", a) for k, a in enumerate(state)],
           ("_", f"transport_block{N}(x, r, 1)")]
    transport = Function(f"transport_sonine{N}", state,
                         f"(D0*, D^T*, D*) in Sonine order {N} at one point (transport_block{N}).",
                         one, "(r[0, 0], r[1, 0], r[2, 0])")
    return [block, transport]


def digest(paths: list[str]) -> str:
    h = hashlib.sha256()
    for rel in sorted(set(paths) | {"tools/regenerate.py", "derivations/symbols.py",
                                     "tools/templates/dimension_module.py.j2"}):
        h.update(rel.encode())
        h.update((ROOT / rel).read_bytes())
    return h.hexdigest()


def render_all() -> dict[Path, str]:
    """{path: source} for every generated module."""
    from derivations.closures import CLOSURES
    from derivations.contact_rule import KINETIC_EQUATIONS
    from derivations.symbols import PARAMETERS, dmu0

    parameters = tuple(map(str, PARAMETERS))
    slot = str(dmu0)
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES), keep_trailing_newline=True,
                             undefined=jinja2.StrictUndefined)
    template = env.get_template("dimension_module.py.j2")
    out: dict[Path, str] = {}
    for d in sorted(CLOSURES):
        fns, orders, sources = dimension_functions(int(d))
        k = {fn.name: fn for fn in fns}
        if k["residual"].args[0] != "gamma":
            raise RuntimeError("residual must take gamma first: solve_gamma passes its iterate there")
        if k["gamma_cubic"].args != k["residual"].args[1:] or k["gamma_cubic"].args[0] != "M":
            raise RuntimeError("gamma_cubic must take residual's arguments after gamma, M first (gamma = s**2 - M)")
        if k["transfer_standard"].outputs != [slot] or slot not in k["closures"].outputs:
            raise RuntimeError("transfer_standard must write the closures' slot dmu0 that feeds the transport")
        out[GENERATED / f"kernels_d{d}.py"] = template.render(
            d=d, closure_name=CLOSURES[d].name, functions=fns, k=k, parameters=parameters,
            gamma_args=k["residual"].args[1:], orders=orders,
            sources=sources, digest=digest(sources), fields=FIELDS, block=BLOCK, block_options=BLOCK_OPTIONS,
            galerkin=[n for n, e in SONINE_ORDERS.items() if e.galerkin],
            has_mu0=CLOSURES[d].mu0_excess is not None, kinetic_equations=KINETIC_EQUATIONS,
        )
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tools.regenerate", description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if generated/ is stale; write nothing")
    parser.add_argument("--check-digest", action="store_true",
                        help="quick check: exit 1 if a header digest differs from its sources' (no regeneration)")
    args = parser.parse_args(argv)
    if args.check_digest:
        stale = stale_digests()
        for p in stale:
            print(f"stale: {p.relative_to(ROOT)}")
        return 1 if stale else 0
    if os.environ.get("PYTHONHASHSEED") != "0":
        env = dict(os.environ, PYTHONHASHSEED="0")
        return subprocess.call([sys.executable, "-m", "tools.regenerate", *(argv or sys.argv[1:])],
                               cwd=ROOT, env=env)
    stale = []
    for path, text in render_all().items():
        current = path.read_text() if path.exists() else None
        if current != text:
            stale.append(path.relative_to(ROOT))
            if not args.check:
                path.write_text(text)
    if args.check:
        for p in stale:
            print(f"stale: {p}")
        return 1 if stale else 0
    print(f"regenerated {len(stale)} module(s)" + (": " + ", ".join(map(str, stale)) if stale else ""))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
