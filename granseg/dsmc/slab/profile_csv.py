"""The slab run's profiles.csv (the profiles of its result, with their errors)."""
from __future__ import annotations

import csv
import io

from ..outputs import RunFiles, replace_atomic
from .result import SlabResult


# ----------------------------------------------------------------------------------------
# Outputs
# ----------------------------------------------------------------------------------------
PROFILE_COLUMNS = ("z", "lambda", "n", "n_err", "n0", "n0_err", "T", "T_err", "T0", "T0_err",
                   "gamma", "gamma_err", "p", "p_err", "pzz", "pzz_err", "q_snapshot",
                   "q_snapshot_err", "a2", "a2_err", "loss", "nu_gg", "nu_ig")


def write_profiles(paths: RunFiles, res: SlabResult, ncell: int) -> None:
    """profiles.csv: one row per cell (the plane columns: the plane above the cell)."""
    pr = res.profiles
    if not pr:
        return
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(PROFILE_COLUMNS + ("z_plane_above", "q_planes", "q_planes_err"))
    for i in range(ncell):
        row = [repr(float(pr[c][i])) for c in PROFILE_COLUMNS]
        row += [repr(float(pr["z_planes"][i + 1])), repr(float(pr["q_planes"][i + 1])),
                repr(float(pr["q_planes_err"][i + 1]))]
        w.writerow(row)
    replace_atomic(paths.profiles, buf.getvalue())
