"""The BNE/RBNE boundaries of fig3/fig4 under the revised and the standard Enskog equation
(figure fig34-enskog, docs/findings/F25.md): physics assertions that could fail, then a
regression guard of the computed boundary positions."""
import csv

import numpy as np
import pytest

from granseg.figures import enskog_phase as ep

ORDER = ep.DEFAULT_ORDER


@pytest.fixture(scope="module")
def dias():
    # the boundary positions are refined to 1e-9 in M whatever the grid (phase_boundary.boundary_at)
    return ep.diagrams(grid=(46, 200))


def _low(dias, ph, e, w, n=ORDER):
    return float(dias[ph, e, n].boundary_at(w)[0])


@pytest.mark.parametrize("n", ep.ORDERS)
@pytest.mark.parametrize("ph", ep.PHIS)
def test_boundaries_coincide_at_equal_sizes(dias, ph, n):
    """sigma0 = sigma: the two equations are one (X(1/2) = phi d(mu0/T)/dphi), and at
    alpha = alpha0 the mechanically equivalent point M = 1 is on the boundary (Lambda = 0)."""
    rev, std = dias[ph, "revised", n].boundary_at(1.0), dias[ph, "standard", n].boundary_at(1.0)
    assert rev.size == std.size == 1
    assert abs(rev[0] - std[0]) < 1e-9 and abs(rev[0] - 1) < 1e-8


@pytest.mark.parametrize("ph", ep.PHIS)
def test_standard_boundary_lies_below_for_big_intruders_above_for_small(dias, ph):
    """The standard equation's grad-n transfer is weaker (X(1/2) < phi d(mu0/T)/dphi for
    omega > 1, larger for omega < 1): its BNE region reaches lighter big intruders and its
    boundary is lower for every omega > 1, higher for omega < 1."""
    for w in (1.5, 2.0, 3.0, 4.0, 5.0):
        assert _low(dias, ph, "standard", w) < _low(dias, ph, "revised", w)
    for w in (0.5, 0.75):
        assert _low(dias, ph, "standard", w) > _low(dias, ph, "revised", w)


@pytest.mark.parametrize("w", [2.0, 3.0])
def test_shift_grows_with_density(dias, w):
    """M_standard/M_revised of the boundary at omega = 2, 3 falls with phi (0.1 -> 0.3 -> 0.5):
    the two equations differ at second order in phi, so the shift must grow with density."""
    r = [_low(dias, ph, "standard", w) / _low(dias, ph, "revised", w) for ph in ep.PHIS]
    assert r[0] < 1 and np.all(np.diff(r) < 0)


def test_reentrant_rbne_of_heavy_intruders_is_revised_only(dias):
    """The second branch of fig4 (RBNE again for heavy big intruders, M ~ 40 at phi = 0.5)
    exists under the revised equation and not under the standard one, in the window."""
    for ph in (0.3, 0.5):
        assert len(dias[ph, "revised", ORDER].branches) == 2
        assert len(dias[ph, "standard", ORDER].branches) == 1
    assert dias[0.5, "revised", ORDER].boundary_at(4.0).size == 2
    assert dias[0.5, "standard", ORDER].boundary_at(4.0).size == 1


# regression guard of the computed values (docs/findings/F25.md), not a physics claim:
# M of the lowest boundary at omega = 2 and 3, Sonine order 4 and 2, revised and standard.
GUARD = {  # (phi, order): {omega: (revised, standard)}
    (0.1, 4): {2.0: (1.606139, 1.438371), 3.0: (2.187632, 1.762152)},
    (0.3, 4): {2.0: (1.965922, 1.353018), 3.0: (2.964912, 1.511203)},
    (0.5, 4): {2.0: (1.972535, 1.161903), 3.0: (3.059131, 1.234295)},
    (0.1, 2): {2.0: (1.614972, 1.443640), 3.0: (2.206773, 1.772120)},
    (0.3, 2): {2.0: (1.989580, 1.359148), 3.0: (3.015839, 1.518321)},
    (0.5, 2): {2.0: (1.998298, 1.164164), 3.0: (3.115984, 1.236049)},
}


@pytest.mark.parametrize("key", list(GUARD), ids=str)
def test_regression_guard_boundary_positions(dias, key):
    ph, n = key
    for w, (rev, std) in GUARD[key].items():
        assert _low(dias, ph, "revised", w, n) == pytest.approx(rev, abs=2e-6)
        assert _low(dias, ph, "standard", w, n) == pytest.approx(std, abs=2e-6)


def test_figure_writes_png_and_csv_with_both_equations(tmp_path):
    res = ep.build_fig34_enskog(tmp_path)
    assert res.status == "ok" and res.png.stat().st_size > 10_000
    text = res.csv.read_text()
    assert "# kinetic equations: revised = revised Enskog" in text
    with open(res.csv) as fh:
        rows = list(csv.DictReader(ln for ln in fh if not ln.startswith("#")))
    series = {r["series"] for r in rows}
    assert series == {ep.series_name(p, e, n) for p in ep.PHIS for e in ("revised", "standard") for n in ep.ORDERS}
    shift = res.numbers["phi=0.5"][ORDER]["largest_shift"]
    assert shift["ratio"] < res.numbers["phi=0.1"][ORDER]["largest_shift"]["ratio"] < 1


@pytest.fixture(scope="module")
def sonine(dias):
    """First and second Sonine diagrams of fig3 (phi = 0.1) and fig4 (phi = 0.5), both equations."""
    return {(ph, e, n): ep.phase_diagram(3, ph, ep.ALPHA, ep.ALPHA, 0.0, n, enskog=e, omega_range=ep.OMEGA_RANGE,
                                         M_range=ep.M_RANGE, grid=(46, 200))
            for ph in (0.1, 0.5) for e in ("revised", "standard") for n in (1, 2)}


@pytest.mark.parametrize("e", ["revised", "standard"])
def test_paper_fig3_claims_hold_under_both_equations(sonine, e):
    """fig3 (phi = 0.1): 'points above the curve correspond to Lambda > 0 (BNE)', and the
    first Sonine 'overestimates dramatically' the RBNE region of the second at large mass
    and size ratios: its boundary lies more than twice as high at omega = 3, in both equations."""
    s1, s2 = sonine[0.1, e, 1], sonine[0.1, e, 2]
    assert [b.above for b in s2.branches] == ["BNE"]
    assert s1.boundary_at(3.0)[0] > 2 * s2.boundary_at(3.0)[0]
    assert s1.region_fractions()["RBNE"] > s2.region_fractions()["RBNE"]


@pytest.mark.parametrize("e", ["revised", "standard"])
def test_paper_fig4_claim_sonine_gap_shrinks_with_density_under_both(sonine, e):
    """fig4: 'the quantitative discrepancies between both Sonine solutions decrease as the
    volume fraction increases': |M[1]/M[2] - 1| at omega = 2, 3 smaller at phi = 0.5 than 0.1."""
    for w in (2.0, 3.0):
        gap = {ph: abs(sonine[ph, e, 1].boundary_at(w)[0] / sonine[ph, e, 2].boundary_at(w)[0] - 1)
               for ph in (0.1, 0.5)}
        assert gap[0.5] < gap[0.1]


# regression guard of the theory values F25 sets beside the stored Enskog slab runs (sigma0/sigma = 2,
# alpha = alpha0 = 0.8, g* = 0, Sonine 6, at each run's bulk phi): (M, phi_bulk): (revised, standard)
STORED_POINTS = {(1.0, 0.09976573374613003): (-0.7290, -0.5672), (2.5, 0.09933270092879258): (0.4856, 0.6224),
                 (3.5, 0.09953242455242967): (0.6663, 0.7862), (6.0, 0.09981214705882353): (0.6465, 0.7299)}


@pytest.mark.parametrize("point", list(STORED_POINTS), ids=str)
def test_regression_guard_lambda_at_the_stored_slab_points(point):
    from granseg import thermal_diffusion_factor

    (Mv, ph), want = point, STORED_POINTS[point]
    got = [thermal_diffusion_factor(3, Mv, 2.0, ph, 0.8, order=6, enskog=e) for e in ("revised", "standard")]
    assert got == pytest.approx(want, abs=1e-4)
