"""What the homogeneous campaigns (paper_points, disk_points) share: the measured columns of
a run, the theory's columns and the ratio D0*(alpha)/D0*(1) within a group of points."""
from __future__ import annotations

import math
from typing import Any, Callable

from ..parameters import COMPARE_ORDERS as ORDERS


def measured(r: Any, seed: int) -> dict[str, Any]:
    """The measured columns of one homogeneous DSMC result."""
    return {"gamma": r.gamma, "gamma_err": r.gamma_err, "D0_star": r.D0_star,
            "D0_star_err": r.D0_star_err, "T": r.T, "a2": r.a2,
            "a2_intruder": r.a2_intruder, "zeta_star": r.zeta_star, "seed": seed}


def theory(**point: float) -> dict[str, float]:
    """D0* in the Sonine orders ORDERS and gamma, from granseg.coefficients (the orders it
    refuses at the point are left out)."""
    import granseg

    out: dict[str, float] = {}
    for order in ORDERS:
        try:
            c = granseg.coefficients(**point, order=order)
        except ValueError:
            continue
        out[f"D0_star_sonine{order}"] = float(c.D0_star)
        out["gamma_theory"] = float(c.gamma)
    return out


def with_ratios(group: Callable[[dict], Any]) -> Callable[[list[dict]], list[dict]]:
    """The arrangement of the rows: by group, alpha descending, each row with
    D0_ratio = D0*(alpha)/D0*(1) of its group (and of the theory's orders)."""
    def arrange(rows: list[dict]) -> list[dict]:
        groups: dict[Any, dict[float, dict]] = {}
        for r in rows:
            groups.setdefault(group(r), {})[r["alpha"]] = r
        out = []
        for _, pts in sorted(groups.items()):
            ref = pts.get(1.0)
            for a, r in sorted(pts.items(), reverse=True):
                row = dict(r)
                if ref is not None:
                    q = r["D0_star"] / ref["D0_star"]
                    row["D0_ratio"] = q
                    row["D0_ratio_err"] = 0.0 if a == 1.0 else q * math.hypot(
                        r["D0_star_err"] / r["D0_star"], ref["D0_star_err"] / ref["D0_star"])
                    for o in ORDERS:
                        k = f"D0_star_sonine{o}"
                        if k in r and k in ref:
                            row[f"D0_ratio_sonine{o}"] = r[k] / ref[k]
                out.append(row)
        return out
    return arrange


def columns(*lead: str) -> tuple[str, ...]:
    """The CSV columns of a homogeneous campaign after its lead columns."""
    return (*lead, "alpha", "alpha0", "gamma", "gamma_err", "gamma_theory", "D0_star",
            "D0_star_err", "D0_ratio", "D0_ratio_err", *(c for o in ORDERS for c in (
                f"D0_star_sonine{o}", f"D0_ratio_sonine{o}")), "T", "a2", "a2_intruder",
            "zeta_star", "seed")
