"""The paper budget of ``granseg reproduce``: its DSMC points checkpoint under the cache and
a second call reuses the finished points instead of running them again."""
import json

from granseg.figures import dsmc_points


def test_paper_budget_points_are_stored_and_reused(tmp_path, monkeypatch):
    monkeypatch.setattr(dsmc_points, "runs_dir", lambda budget: tmp_path / budget)
    monkeypatch.setitem(dsmc_points.BUDGETS, "paper", {
        "budget.particles": 300, "budget.intruders": 300, "budget.equilibration": 0.25,
        "budget.duration": 0.5, "budget.batches": 2, "sweep.M": [2.0], "sweep.alpha": [0.9]})
    rows, why = dsmc_points.points("fign2", "paper")
    assert why is None and len(rows) == 1 and rows[0]["gamma"] > 1  # heavier is hotter
    runs = dsmc_points.runs_dir("paper")
    (point,) = [p for p in runs.iterdir() if p.is_dir()]
    result = point / "result.json"
    assert json.loads(result.read_text())["complete"]
    (point / "checkpoint.npz").unlink()  # a rerun that simulated again would rewrite it
    again, _ = dsmc_points.points("fign2", "paper")
    assert again == rows and not (point / "checkpoint.npz").exists()
