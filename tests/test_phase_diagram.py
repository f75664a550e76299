"""granseg.phase_diagram: boundary refinement, branches, empty windows, an exact check, the CLI."""
import csv
import math

import numpy as np
import pytest
from scipy.optimize import brentq

import granseg
from granseg.cli import main
from granseg.phase_boundary import (M_XTOL, REFINED_IN_M, REFINED_IN_OMEGA, phase_diagram)

WINDOW = dict(omega_range=(0.5, 5.0), M_range=(0.1, 100.0), grid=(120, 120))


@pytest.fixture(scope="module")
def fig3_like():
    return phase_diagram(3, 0.1, 0.8, **WINDOW)


@pytest.fixture(scope="module")
def fig4_like():
    return phase_diagram(3, 0.5, 0.8, **WINDOW)


def _lam(pd, w, m):
    s = pd.settings
    return float(granseg.thermal_diffusion_factor(3, m, w, s["phi"], s["alpha"], s["alpha0"], s["gstar"],
                                                  s["order"], dgamma=s["dgamma"],
                                                  equipartition=s["equipartition"]))


@pytest.mark.parametrize("which", ["fig3_like", "fig4_like"])
def test_refined_points_bracket_a_sign_change_within_1e8_in_M(which, request):
    pd = request.getfixturevalue(which)
    assert pd.branches
    for b in pd.branches:
        sel = b.refined == REFINED_IN_M
        assert sel.mean() > 0.95  # nearly every vertex refines in M; the rest are turning points
        for w, m in zip(b.omega[sel], b.M[sel]):
            lo, hi = _lam(pd, w, m - 1e-8), _lam(pd, w, m + 1e-8)
            assert lo * hi <= 0.0, (w, m, lo, hi)
            assert abs(_lam(pd, w, m)) <= max(abs(lo), abs(hi))  # |Lambda| at the root: below its neighbours'


def test_tolerance_constant_is_below_1e8():
    assert M_XTOL <= 1e-8


def test_vertices_refined_in_omega_are_on_the_curve(fig4_like):
    pts = [(w, m) for b in fig4_like.branches for w, m, r in zip(b.omega, b.M, b.refined)
           if r == REFINED_IN_OMEGA]
    for w, m in pts:
        assert _lam(fig4_like, w - 1e-8, m) * _lam(fig4_like, w + 1e-8, m) <= 0.0


def test_mechanically_equivalent_point_is_on_the_boundary(fig3_like):
    roots = fig3_like.boundary_at(1.0)
    assert np.any(np.abs(roots - 1.0) < 1e-8)


def test_multivalued_boundary_gives_two_roots_and_labels(fig4_like):
    roots = fig4_like.boundary_at(3.0)
    assert roots.size == 2 and roots[0] < roots[1]
    # BNE between the two roots, RBNE outside (the re-entrant RBNE of heavy intruders at phi = 0.5)
    mid = math.sqrt(roots[0] * roots[1])
    assert _lam(fig4_like, 3.0, mid) > 0 > _lam(fig4_like, 3.0, roots[0] / 2)
    assert _lam(fig4_like, 3.0, 2 * roots[1]) < 0
    labels = {b.above for b in fig4_like.branches}
    assert labels <= {"BNE", "RBNE"}


def test_bne_above_the_curve_without_gravity(fig3_like):
    assert [b.above for b in fig3_like.branches] == ["BNE"]
    fr = fig3_like.region_fractions()
    assert abs(fr["BNE"] + fr["RBNE"] - 1) < 1e-12


def test_empty_window_returns_no_curve_and_says_so():
    # first Sonine: the whole window is BNE there (from the second order on a boundary enters it)
    pd = phase_diagram(3, 0.1, 0.8, omega_range=(0.2, 0.45), M_range=(0.1, 100.0), grid=(40, 40), order=1)
    assert pd.empty and pd.branches == ()
    assert "no Lambda = 0 boundary" in pd.describe() and "BNE" in pd.describe()
    assert pd.boundary_at(0.3).size == 0
    assert np.all(pd.sign == 1)


def _gamma_equals_M(omega, alpha):
    """(7.1) with g* != 0: the dilute first-Sonine boundary is gamma(M) = M, solved independently
    (every root in [0.1, 100]: a scan of gamma(M) - M, then brentq)."""
    f = lambda m: granseg.coefficients(3, m, omega, 0.0, alpha).gamma - m  # noqa: E731
    Ms = np.geomspace(0.1, 100.0, 2001)
    s = np.sign(f(Ms))
    return np.array([brentq(f, Ms[j], Ms[j + 1], xtol=1e-13) for j in np.flatnonzero(s[:-1] != s[1:])])


@pytest.mark.parametrize("gstar", [-0.5, -5.0, -math.inf])
def test_dilute_first_sonine_boundary_is_gamma_equals_M(gstar):
    alpha = 0.7
    pd = phase_diagram(3, 0.0, alpha, gstar=gstar, order=1, **WINDOW)
    for w in (0.7, 1.5, 2.0, 3.0, 4.5):
        roots, exact = pd.boundary_at(w), _gamma_equals_M(w, alpha)
        assert roots.size == exact.size >= 1 and np.max(np.abs(roots - exact)) < 1e-8
    for b in pd.branches:
        for w, m, r in zip(b.omega, b.M, b.refined):
            if r == REFINED_IN_M:
                assert abs(granseg.coefficients(3, m, w, 0.0, alpha).gamma - m) < 1e-7 * m


def test_bad_input_names_the_parameter():
    with pytest.raises(ValueError, match="omega_range"):
        phase_diagram(3, 0.1, 0.8, omega_range=(2.0, 1.0))
    with pytest.raises(ValueError, match="M_range"):
        phase_diagram(3, 0.1, 0.8, M_range=(0.0, 1.0))
    with pytest.raises(ValueError, match="grid"):
        phase_diagram(3, 0.1, 0.8, grid=(2, 50))
    with pytest.raises(ValueError, match="order"):
        phase_diagram(3, 0.1, 0.8, order=7)
    with pytest.raises(ValueError, match="phi"):
        phase_diagram(3, 0.9, 0.8)
    with pytest.raises(ValueError, match="gstar"):
        phase_diagram(3, 0.1, 0.8, gstar=1.0)


def test_cli_phase_writes_png_and_csv(tmp_path, capsys):
    assert main(["phase", "--phi", "0.2", "--alpha", "0.9", "--gstar", "-inf", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "omega = 2: M on the boundary" in out
    pngs, csvs = list(tmp_path.glob("phase_*.png")), list(tmp_path.glob("phase_*.csv"))
    assert len(pngs) == 1 and len(csvs) == 1 and "g-inf" in pngs[0].name
    with open(csvs[0]) as fh:
        rows = list(csv.DictReader(line for line in fh if not line.startswith("#")))
    assert len(rows) > 50 and all(float(r["M"]) > 0 for r in rows)


def test_cli_phase_bad_input_is_one_line_exit_2(tmp_path, capsys):
    assert main(["phase", "--phi", "0.9", "--alpha", "0.8", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "phi" in err[0] and "Traceback" not in err[0]


def test_phase_csv_label_is_the_sign_of_lambda_at_each_point(tmp_path):
    """Every stored point's `above` is the sign of Lambda just above it, evaluated here;
    the header states the real alpha0. At phi = 0.1, alpha = 0.5, alpha0 = 0.6 the boundary
    folds (BNE above one edge, RBNE above the other), so one label per branch, as before,
    is wrong on one edge."""
    import csv as _csv

    from granseg.figures.phase import build_phase

    pd, _, path = build_phase(tmp_path, phi=0.1, alpha=0.5, alpha0=0.6, grid=(60, 60))
    text = path.read_text()
    assert "alpha0=0.6" in text and "alpha0=alpha" not in text
    rows = list(_csv.DictReader(line for line in text.splitlines() if not line.startswith("#")))
    assert {r["above"] for r in rows} == {"BNE", "RBNE"} and len({r["branch"] for r in rows}) == 1
    for r in rows:
        lam = granseg.thermal_diffusion_factor(M=float(r["M"]) * (1 + 1e-6), omega=float(r["omega"]),
                                               phi=0.1, alpha=0.5, alpha0=0.6)
        assert r["above"] == ("BNE" if lam > 0 else "RBNE")
