"""The homogeneous run's files: checkpoint (state + samples) and timeseries.csv."""
from __future__ import annotations

import csv
import io
from typing import Any

import numpy as np

from .. import checkpoint
from ..outputs import RunFiles, replace_atomic
from .analysis import zeta_star_series
from .setup import Setup


CSV_COLUMNS = ("t", "phase", "T", "T0", "gamma", "a2", "a2_0", "zeta_star", "coll_gg",
               "coll_ig", "msd")


def write_progress(files: RunFiles, st: dict[str, np.ndarray], arrs: dict[str, np.ndarray],
                   scene_dict: dict[str, Any], su: Setup) -> None:
    """Checkpoint (state + every sample) and the time series as CSV."""
    checkpoint.save(files.checkpoint, {**st, **{f"ts_{k}": v for k, v in arrs.items()}},
                    scene_dict, checkpoint.FORMAT_HOMOGENEOUS)
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(CSV_COLUMNS)
    T = arrs["T"]
    zeta = zeta_star_series(arrs["eloss"], T, su.sample_every, st["gas"].shape[0], su.d)
    msd = arrs["msd"].mean(axis=1) if arrs["msd"].size else None
    f = lambda x: repr(float(x))  # noqa: E731  (shortest round-trip text)
    for i in range(arrs["t"].size):
        w.writerow([f"{arrs['t'][i]:.6g}", "equil" if i < su.n_equil else "prod", f(T[i]),
                    f(arrs["T0"][i]), f(arrs["T0"][i] / T[i]), f(arrs["a2"][i]),
                    f(arrs["a2_0"][i]), f(zeta[i]), int(arrs["coll_gg"][i]),
                    int(arrs["coll_ig"][i]), "" if msd is None else f(msd[i])])
    replace_atomic(files.csv, buf.getvalue())
