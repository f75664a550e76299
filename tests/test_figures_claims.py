"""The qualitative claims of the paper's figures (docs/THEORY.md, "Figures"), asserted on the computed curves.

Where the computation contradicts a claim, docs/findings/ records the evidence and the test
asserts what is true, with the paper's sentence quoted next to it.
"""
import csv
import math

import numpy as np
import pytest

import granseg
from granseg.cli import main
from granseg.figures import NAMES, REGISTRY, diffusion, dilute_lambda, dsmc_points, enskog_fig3, phase, \
    slab_lambda, temperature

GRID = (200, 200)
S1, S1_NODG, S2 = phase.SONINE1, phase.SONINE1_NO_DGAMMA, phase.SONINE2


@pytest.fixture(scope="module")
def dias():
    """{figure: {curve: PhaseDiagram}} for fig3-fig6 at a test-sized grid."""
    return {name: phase.diagrams(name, grid=GRID) for name in ("fig3", "fig4", "fig5", "fig6")}


def lowest(pd, w):
    roots = pd.boundary_at(w)
    assert roots.size, f"no boundary at omega = {w}"
    return roots[0]


# -- fign1 ------------------------------------------------------------------------------------------
def test_fign1_delta_grows_with_phi_and_with_dissipation():
    """'at a given alpha, Delta increases with increasing phi ... Delta also increases with
    increasing collisional dissipation'."""
    c = temperature.delta_curves()
    for a, (phi, delta) in c.items():
        assert delta[0] == 0.0 and np.all(np.diff(delta) > 0), a
    assert np.all(c[0.5][1][1:] > c[0.8][1][1:]) and np.all(c[0.8][1][1:] > c[0.9][1][1:])


# -- fign2 ------------------------------------------------------------------------------------------
def test_fign2_heavier_species_hotter_and_nonequipartition_grows_with_dissipation():
    """'the heavier particles carry generically more kinetic energy than the lighter ones'."""
    c = temperature.gamma_curves()
    (a, g_heavy), (_, g_light) = c[2.0], c[0.125]
    inelastic = a < 1.0
    assert np.all(g_heavy[inelastic] > 1.0) and np.all(g_light[inelastic] < 1.0)
    assert abs(g_heavy[-1] - 1) < 1e-12 and abs(g_light[-1] - 1) < 1e-12
    assert np.all(np.diff(g_heavy) < 0) and np.all(np.diff(g_light) > 0)  # |gamma - 1| grows as alpha drops


# -- fig3 -------------------------------------------------------------------------------------------
def test_fig3_dgamma_matters_little_only_at_moderate_size_ratios(dias):
    """Paper: 'the latter assumption [d gamma/d phi = 0] has no significant effect on the first
    Sonine prediction since both results (dotted and dashed lines) practically coincide in the
    range of diameter ratios studied.' (The paper gives no number.)

    Computed: true within 5 % for omega <= 1.8 only; the curves part by ~19 % in M at omega = 3
    and ~24 % at omega = 5 (docs/findings/F1.md).

    REGRESSION GUARDS of our own computed values, not thresholds from the paper or any outside
    source: the computed relative differences are +4.3 % at omega = 1.8 (guard < 5 %), +18.9 %
    at omega = 3 (guard > 15 %) and +23.8 % at omega = 5 (guard > 20 %); docs/findings/F1.md
    records them (table: +19 %, +24 %)."""
    d = dias["fig3"]
    rel = {w: lowest(d[S1_NODG], w) / lowest(d[S1], w) - 1 for w in (0.8, 1.2, 1.5, 1.8, 3.0, 5.0)}
    # regression guards of the computed values (docs/findings/F1.md), not the paper's claim:
    assert all(abs(rel[w]) < 0.05 for w in (0.8, 1.2, 1.5, 1.8))  # computed max 4.3 % (omega 1.8)
    assert rel[3.0] > 0.15 and rel[5.0] > 0.20  # computed 18.9 % and 23.8 %


def test_fig3_first_sonine_overestimates_rbne_at_large_mass_and_size_ratios(dias):
    """'the first Sonine approximation ... overestimates dramatically the predictions of the second
    Sonine approximation, especially at large mass and size ratios' (RBNE lies below the curve)."""
    d = dias["fig3"]
    for w in np.linspace(1.5, 5.0, 8):
        m2 = lowest(d[S2], w)
        assert m2 < lowest(d[S1], w) and m2 < lowest(d[S1_NODG], w)
    assert lowest(d[S1], 3.0) / lowest(d[S2], 3.0) > 3 and lowest(d[S1], 5.0) / lowest(d[S2], 5.0) > 10
    assert d[S1].region_fractions()["RBNE"] > d[S2].region_fractions()["RBNE"]
    assert [b.above for b in d[S2].branches] == ["BNE"]  # 'Points above the curve correspond to Lambda > 0'


# -- fig4 -------------------------------------------------------------------------------------------
def _max_log_gap(a, b, omegas):
    return max(abs(math.log(lowest(a, w) / lowest(b, w))) for w in omegas)


def test_fig4_dgamma_pair_closer_than_in_fig3(dias):
    """'the quantitative discrepancies ... decrease as the volume fraction phi increases' (here for the
    two first-Sonine curves, whose difference is the d gamma/d phi term)."""
    ws = np.linspace(1.5, 4.5, 7)  # the first-Sonine BNE tongue of fig4 closes near omega = 5
    assert _max_log_gap(dias["fig4"][S1], dias["fig4"][S1_NODG], ws) < \
        _max_log_gap(dias["fig3"][S1], dias["fig3"][S1_NODG], ws)


def test_fig4_sonine_curves_closer_than_in_fig3(dias):
    """'The results also show that the quantitative discrepancies between both Sonine solutions
    decrease as the volume fraction phi increases' (lower branch; fig. fig4 vs fig3)."""
    ws = np.linspace(1.5, 4.5, 7)  # the first-Sonine BNE tongue of fig4 closes near omega = 5
    g4 = _max_log_gap(dias["fig4"][S1], dias["fig4"][S2], ws)
    g3 = _max_log_gap(dias["fig3"][S1], dias["fig3"][S2], ws)
    assert g4 < 0.5 * g3


# -- fig5 -------------------------------------------------------------------------------------------
def test_fig5_curves_collapse(dias):
    """Paper: 'the three curves collapse in a common curve' (|g*| -> inf, phi = 0.2, alpha = 0.9;
    no tolerance given).

    REGRESSION GUARDS of our own computed spread (max - min)/min of the boundary M, not
    thresholds from the paper or any outside source: computed 0.99 % at omega = 3.5 (guard < 1 %
    for omega <= 3.5) and 1.23 % at omega = 5 (guard < 1.5 % over the whole window); recorded in
    docs/findings/F3.md."""
    d = dias["fig5"]
    inner, _ = phase.boundary_spread(d, np.linspace(0.5, 3.5, 13))
    whole, _ = phase.boundary_spread(d, np.linspace(0.5, 5.0, 19))
    # regression guards of the computed 0.99 % and 1.23 % (docs/findings/F3.md), not the paper's claim:
    assert inner < 0.01 and whole < 0.015
    assert len(d) == 3


def test_fig5_rbne_at_large_mass_or_small_size_ratio(dias):
    """'the RBNE regime appears essentially now for both large mass ratio and/or small diameter ratio'."""
    for pd in dias["fig5"].values():
        assert pd.Lambda_at(1.0, 50.0) < 0 and pd.Lambda_at(0.6, 5.0) < 0
        assert pd.Lambda_at(4.0, 1.0) > 0
        assert pd.branches[0].above == "RBNE"


# -- fig2 -------------------------------------------------------------------------------------------
def test_fig2_first_sonine_gives_no_segregation():
    """(7.1): at phi = 0, g* = 0 the first Sonine Lambda vanishes identically."""
    for w, lam in dilute_lambda.lambda_curves(1).values():
        assert np.max(np.abs(lam)) < 1e-12


def test_fig2_second_sonine_lambda_nonzero_and_non_monotonic():
    """'thermal segregation appears (Lambda != 0) for a dilute gas even in the absence of gravity ...
    showing a non monotonic dependence of Lambda on the diameter ratio'."""
    for w, lam in dilute_lambda.lambda_curves(2).values():
        slope = np.sign(np.diff(lam))
        assert np.any(slope > 0) and np.any(slope < 0)
        assert np.max(np.abs(lam)) > 0.05


# -- fig6 -------------------------------------------------------------------------------------------
def test_fig6_dissipation_shrinks_bne_and_nonequipartition_matters_more_at_large_omega(dias):
    """'the main effect of collisional dissipation is to reduce the size of the BNE' and the impact of
    nonequipartition is important 'especially as the size ratio increases'."""
    d = dias["fig6"]
    strong, weak = d[f"{S2}, alpha = 0.5"], d[f"{S2}, alpha = 0.9"]
    eq = d[f"{S2}, alpha = 0.5, T0 = T"]
    assert strong.region_fractions()["BNE"] < weak.region_fractions()["BNE"]
    differ = strong.sign != eq.sign
    w = strong.omega
    assert differ[(w >= 4) & (w <= 5)].mean() > 3 * differ[(w >= 1) & (w <= 2)].mean()


# -- mu2, mu15 --------------------------------------------------------------------------------------
@pytest.mark.parametrize("M", [0.125, 0.2])
def test_mu_first_sonine_underestimates_d0_of_light_intruders(M):
    """'some disagreement appears with the first Sonine approximation for strong dissipation when the
    intruder is lighter than gas particles. In this case, the first Sonine approximation
    underestimates the kinetic diffusion coefficient.' True of D0* itself at every alpha; but the
    absolute gap is largest at alpha = 1, so in the plotted ratio D0(alpha)/D0(1) the first Sonine
    lies *above* the second (docs/findings/F2.md)."""
    alpha = np.linspace(0.5, 1.0, 11)
    d1 = granseg.coefficients(3, M, 2.0, 0.2, alpha, order=1).D0_star
    d2 = granseg.coefficients(3, M, 2.0, 0.2, alpha, order=2).D0_star
    assert np.all(d1 < d2)
    r1, r2 = diffusion.d0_ratio(M, alpha, 1), diffusion.d0_ratio(M, alpha, 2)
    assert np.all(r1[:-1] > r2[:-1])  # the ratio: first Sonine above
    assert abs(r1[0] - r2[0]) > abs(r1[-2] - r2[-2])  # the disagreement grows with dissipation


def test_mu_heavy_intruder_sonine_orders_indistinguishable():
    """Paper: 'when the intruder is heavier than gas particles the first and second Sonine
    approximations are practically indistinguishable in the complete range of values of alpha
    explored' (no tolerance given).

    REGRESSION GUARD of our own computed value, not a threshold from the paper or any outside
    source: max |ratio[1]/ratio[2] - 1| over alpha in [0.5, 1] at M = 2 is computed as 1.6 %
    (at alpha = 0.5: 1.4659 vs 1.4423); guard < 2.5 %. Recorded in docs/findings/F2.md."""
    alpha = np.linspace(0.5, 1.0, 11)
    r1, r2 = diffusion.d0_ratio(2.0, alpha, 1), diffusion.d0_ratio(2.0, alpha, 2)
    # regression guard of the computed 1.6 % (docs/findings/F2.md), not the paper's claim:
    assert np.max(np.abs(r1 / r2 - 1)) < 0.025


# -- the figures and the CLI ------------------------------------------------------------------------
@pytest.fixture
def no_dsmc(monkeypatch):
    monkeypatch.setattr(dsmc_points, "points", lambda *a, **k: ([], "DSMC: skipped in the test"))
    monkeypatch.setattr(slab_lambda, "fast_points", lambda *a, **k: [])
    monkeypatch.setattr(enskog_fig3, "fast_points", lambda *a, **k: [])


def test_reproduce_writes_every_figure_and_a_summary(tmp_path, capsys, no_dsmc):
    assert main(["reproduce", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    for name in NAMES:
        assert (tmp_path / f"{name}.png").stat().st_size > 10_000
        with open(tmp_path / f"{name}.csv") as fh:
            lines = fh.read().splitlines()
        body = [ln for ln in lines if not ln.startswith("#")]
        assert len(body) > 20, name
        assert any(name in ln for ln in out.splitlines())
    assert "DSMC: skipped in the test" in (tmp_path / "fign2.csv").read_text()
    assert "partial" in out  # the DSMC figures name what they lack


def test_reproduce_names_a_failed_figure_without_traceback(tmp_path, capsys, no_dsmc, monkeypatch):
    def broken(out, budget, progress):
        raise RuntimeError("boom")

    monkeypatch.setitem(REGISTRY, "fig2", (broken, "broken"))
    assert main(["reproduce", "--out", str(tmp_path)]) == 1
    cap = capsys.readouterr()
    assert "failed" in cap.out and "fig2" in cap.err and "Traceback" not in cap.err + cap.out


def test_figure_fign1_cli_writes_png_and_csv(tmp_path):
    assert main(["figure", "fign1", "--out", str(tmp_path)]) == 0
    with open(tmp_path / "fign1.csv") as fh:
        rows = list(csv.DictReader(ln for ln in fh if not ln.startswith("#")))
    assert {r["series"] for r in rows} == {f"alpha = alpha0 = {a:g}" for a in (0.9, 0.8, 0.5)}
    assert (tmp_path / "fign1.png").exists()


def test_unknown_figure_is_a_one_line_error(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["figure", "fig99"])
    assert exc.value.code == 2 and len(capsys.readouterr().err.strip().splitlines()) == 1


def test_bad_budget_names_the_parameter():
    from granseg.figures import make

    with pytest.raises(ValueError, match="budget"):
        make("fign1", budget="huge")


@pytest.mark.slow
def test_fign2_with_real_dsmc_on_a_tiny_budget(tmp_path, monkeypatch):
    """The DSMC path end to end (built-in scene fign2, a tiny budget): symbols land in the CSV."""
    monkeypatch.setitem(dsmc_points.BUDGETS, "fast", {
        "budget.particles": 400, "budget.intruders": 400, "budget.equilibration": 1.0,
        "budget.duration": 2.0, "budget.batches": 2})
    res = temperature.build_fign2(tmp_path)
    assert not any("DSMC" in m for m in res.missing)
    text = (tmp_path / "fign2.csv").read_text()
    assert "DSMC, M = 2" in text and "DSMC, M = 0.125" in text
    assert res.numbers["dsmc_max_rel_dev"] < 0.1


def test_fig2_dsmc_chi2_counts_measured_points_against_the_named_order():
    """A point on Lambda[6] adds 0, one 2 sigma off adds 4, a flagged point nothing."""
    from granseg import thermal_diffusion_factor
    lam6 = float(thermal_diffusion_factor(d=3, M=8.0, omega=2.0, phi=0.0, alpha=0.7,
                                          alpha0=0.7, gstar=0.0, order=6))
    row = {"alpha": 0.7, "alpha0": 0.7, "omega": 2.0, "Lambda_err": 0.01}
    rows = [{**row, "Lambda": lam6, "status": "measured"},
            {**row, "Lambda": lam6 + 0.02, "status": "measured"},
            {**row, "Lambda": lam6 + 0.5, "status": "not measured: not relaxed"}]
    chi2, n = slab_lambda.chi2_against(6, rows)
    assert n == 2 and chi2 == pytest.approx(4.0)
