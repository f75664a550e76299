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


#: The comment lines above the column names: what a row is, and the units.
HEADER = (
    "slab profiles of {name}: one row per cell, pooled over the production batches; *_err one "
    "standard error over the batches",
    "units: m = 1, mean gas density n_ref = 1, times in 1/nu at n = 1 and T = 1/2; z, lambda, "
    "z_plane_above in lambda_ref = 1/(sqrt(2) B_d) (the mean free path at n_ref); n, n0 in n_ref "
    "(the intruders' mean is N0/N); T, T0 (= m <(v - u)^2>/d, m0 for T0) in the units of "
    "walls.T_bottom and walls.T_top, p, pzz in n_ref times those; q_* energy per unit area and time; loss power per volume; nu_gg, nu_ig "
    "collisions per particle per unit time",
    "columns: z (cell centre), lambda (local mean free path), gamma = T0/T, p = n T, pzz = n m "
    "<v_z^2>, q_snapshot (cell sample of the heat flux), a2 (kurtosis), q_planes (energy "
    "crossing the plane z_plane_above)",
)
#: Columns written as positions (z, plane): 12 significant digits (0.3, not 0.30000000000000004).
POSITION_FORMAT = "{:.12g}"


def write_profiles(paths: RunFiles, res: SlabResult, ncell: int) -> None:
    """profiles.csv: '#' comment lines (HEADER), then one row per cell (the plane columns: the
    plane above the cell). Positions to 12 digits, every other number in full (repr)."""
    pr = res.profiles
    if not pr:
        return
    buf = io.StringIO()
    for line in HEADER:
        buf.write("# " + line.format(name=res.name) + "\n")
    w = csv.writer(buf)
    w.writerow(PROFILE_COLUMNS + ("z_plane_above", "q_planes", "q_planes_err"))
    for i in range(ncell):
        row = [POSITION_FORMAT.format(float(pr[c][i])) if c == "z" else repr(float(pr[c][i]))
               for c in PROFILE_COLUMNS]
        row += [POSITION_FORMAT.format(float(pr["z_planes"][i + 1])),
                repr(float(pr["q_planes"][i + 1])), repr(float(pr["q_planes_err"][i + 1]))]
        w.writerow(row)
    replace_atomic(paths.profiles, buf.getvalue())
