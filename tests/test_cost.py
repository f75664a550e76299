"""granseg cost: structure of the report and the physics it must show.

Physics asserted: a DSMC statistical error falls like 1/sqrt(particles x duration) (within a
factor 2 over a x8 step); the theory's deviation from the top Sonine order is the
independently recomputed |X[N] - X[top]|/|X[top]| and shrinks toward the top order where
there are more than two orders; the bias rungs are set against the stat rung with the same
statistics, and a rerun reuses the stored runs.
"""
from __future__ import annotations

import csv
import math

import pytest

import granseg
from granseg import cli, cost

TINY = [cost.Rung("stat", 500, 4), cost.Rung("stat", 1000, 16), cost.Rung("dt", 1000, 16, 10 * cost.DT_REF)]


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    out = tmp_path_factory.mktemp("cost")
    name, point = cost.resolve_point("sonine-gap")
    logs: list[str] = []
    rep = cost.report(point, name, out, quick=True, log=logs.append, rungs=TINY)
    return out, point, rep, logs


def test_report_files_and_rows(tiny):
    out, point, rep, _ = tiny
    rows = list(csv.DictReader(open(rep["csv"])))
    assert {"method", "quantity", "seconds", "value", "rel_error", "error_kind"} <= set(rows[0])
    orders = granseg.chain.orders(3)
    assert len(rep["theory"]) == len(orders)
    assert sum(r["method"].startswith("DSMC") for r in rows) == 2 * len(TINY)
    assert (out / "cost_sonine-gap.png").stat().st_size > 10_000
    for t in rep["theory"]:
        assert 0 < t["warm_vector_s"] < t["warm_scalar_s"] < t["cold_s"]


def test_dsmc_error_falls_like_inverse_sqrt_cost(tiny):
    stat = [r for r in tiny[2]["dsmc"] if r["role"] == "stat"]
    (a, b) = sorted(stat, key=lambda r: r["particles"] * r["segments"])
    work = (b["particles"] * b["segments"]) / (a["particles"] * a["segments"])
    for q in ("gamma", "D0_star"):
        ratio = (a[f"{q}_err"] / a[q]) / (b[f"{q}_err"] / b[q])
        assert math.sqrt(work) / 2 < ratio < 2 * math.sqrt(work), (q, ratio)
    assert b["seconds"] > a["seconds"]


def test_bias_rung_is_set_against_the_same_statistics(tiny):
    rows = {r["key"]: r for r in tiny[2]["dsmc"]}
    dt, ref = rows[TINY[2].key], rows[TINY[1].key]
    assert dt["dev_D0_star"] == pytest.approx(dt["D0_star"] - ref["D0_star"])
    assert dt["dev_D0_star_err"] == pytest.approx(math.hypot(dt["D0_star_err"], ref["D0_star_err"]))


def test_theory_deviation_from_top_order(tiny):
    point, th = tiny[1], tiny[2]["theory"]
    orders = granseg.chain.orders(3)
    top = granseg.coefficients(**{k: v for k, v in point.items() if k != "gstar"}, order=orders[-1])
    for t in th:
        c = granseg.coefficients(**{k: v for k, v in point.items() if k != "gstar"}, order=t["order"])
        assert t["dev_D0_star"] == pytest.approx(abs(c.D0_star - top.D0_star) / top.D0_star, rel=1e-9)
    assert th[0]["dev_D0_star"] > 0.01  # orders 1 and 2 differ by 2.6 % here (docs/findings/F2.md)
    if len(th) > 2:
        assert th[-2]["dev_D0_star"] < th[0]["dev_D0_star"]


def test_rerun_reuses_stored_runs(tiny):
    out, point, _, _ = tiny
    logs: list[str] = []
    cost.dsmc(point, "sonine-gap", TINY, out / "runs" / "sonine-gap", log=logs.append)
    assert not [m for m in logs if "ran" in m]


@pytest.mark.parametrize("argv", [["cost", "nope"], ["cost", "--M", "1"],
                                  ["cost", "--M", "-1", "--omega", "1", "--phi", "0", "--alpha", "1"],
                                  ["cost", "sonine-gap", "--M", "2"]])
def test_bad_input_one_line_exit_2(argv, capsys):
    assert cli.main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("granseg: error:")


def test_slab_ladder_only_where_the_slab_applies():
    """The Lambda ladder runs the dilute slab at the point's own state (phi = 0, g* = 0,
    d = 3) and is refused elsewhere; its rungs rise x4 in production cost."""
    from granseg.dsmc.scene import load_scene

    _, peak = cost.resolve_point("fig2-peak")
    sc = load_scene(cost.slab_scene(peak, *cost.SLAB_RUNGS[0], "t"))
    sy = sc.system()
    assert (sy["M"], sy["omega"], sy["phi"], sy["alpha0"]) == (peak["M"], peak["omega"], 0.0, 0.7)
    assert cost.slab_scene(cost.resolve_point("sonine-gap")[1], 1500, 25.0, "t") is None
    work = [n * t for n, t in cost.SLAB_RUNGS]
    assert all(b == 4 * a for a, b in zip(work, work[1:]))


def test_markdown_report_holds_the_table_rows_one_section_per_scene(tiny, tmp_path):
    """docs/COST.md is written from the report's own rows (pareto's table, not a second
    computation): one Markdown row per table row with the same numbers; rerunning a scene
    replaces its section, another scene is added beside it, the chart is copied next to it."""
    _, _, rep, _ = tiny
    md = tmp_path / "docs" / "COST.md"
    cost.write_markdown(rep, "sonine-gap", md)
    cost.write_markdown(rep, "sonine-gap", md)  # rerun: replaced, not appended
    other = dict(rep, table=rep["table"][:1])
    cost.write_markdown(other, "other", md)
    text = md.read_text()
    assert text.startswith(cost.MARKDOWN_INTRO)
    assert text.count("## `sonine-gap`") == 1 and text.count("## `other`") == 1
    section = text.split("<!-- granseg cost: sonine-gap -->")[1].split("<!-- /granseg cost: sonine-gap -->")[0]
    rows = [line for line in section.splitlines() if line.startswith("| ") and "---" not in line][1:]
    assert len(rows) == len(rep["table"])
    for line, r in zip(rows, rep["table"]):
        cells = [c.strip() for c in line.strip("|").split("|")]
        assert cells[0] == r["method"] and cells[1] == r["quantity"]
        assert float(cells[2]) == pytest.approx(r["seconds"], rel=5e-3)
        assert float(cells[4]) == pytest.approx(r["rel_error"], rel=5e-3)
    assert (md.parent / "cost_sonine-gap.png").read_bytes() == open(rep["png"], "rb").read()


def test_markdown_option_is_accepted_and_bad_input_still_exits_2(capsys):
    assert cli.main(["cost", "nope", "--markdown", "unused.md"]) == 2
    assert capsys.readouterr().err.strip().startswith("granseg: error:")


def test_chart_legend_is_off_the_markers_and_the_title_names_d(tmp_path, monkeypatch):
    import matplotlib.pyplot as plt

    from granseg import cost

    figs = []
    monkeypatch.setattr(plt, "close", lambda fig=None: figs.append(fig))
    table = [{"method": "Sonine 1 (warm scalar)", "quantity": "D0*", "seconds": 1e-6,
              "rel_error": 0.02, "error_kind": ""},
             {"method": "Sonine 4 (cold)", "quantity": "Lambda", "seconds": 1.0,
              "rel_error": 0.001, "error_kind": ""}]
    cost.chart(table, tmp_path / "c.png", "pt", {"d": 2, "M": 2.0, "omega": 1.0})
    (fig,) = figs
    ax = fig.axes[0]
    assert ax.get_title().startswith("pt: d=2, M=2")
    fig.canvas.draw()
    legend, frame = ax.get_legend().get_window_extent(), ax.get_window_extent()
    assert legend.x0 >= frame.x1  # beside the axes: it covers no marker
