"""Files of a run under ``out/<scene label>/``: checkpoint.npz, timeseries.csv, result.json.

All are written atomically (temporary file + os.replace) as the run goes, so an
interrupted run leaves the previous versions intact.
"""
from __future__ import annotations

import csv
import io
import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from . import checkpoint
from .scene import Scene
from .setup import Setup
from .statistics import Result, zeta_star_series

CSV_COLUMNS = ("t", "phase", "T", "T0", "gamma", "a2", "a2_0", "zeta_star", "coll_gg",
               "coll_ig", "msd")


@dataclass(frozen=True)
class RunFiles:
    """Where one point's files live."""

    root: Path

    @classmethod
    def for_scene(cls, out: "str | Path", scene: Scene) -> "RunFiles":
        root = Path(out) / scene.label()
        root.mkdir(parents=True, exist_ok=True)
        return cls(root)

    @property
    def checkpoint(self) -> Path:
        return self.root / "checkpoint.npz"

    @property
    def csv(self) -> Path:
        return self.root / "timeseries.csv"

    @property
    def json(self) -> Path:
        return self.root / "result.json"


def _replace(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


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
    _replace(files.csv, buf.getvalue())


def write_result(files: RunFiles, res: Result) -> None:
    """result.json: the statistics of a complete run."""
    _replace(files.json, json.dumps(res.summary(), indent=2, sort_keys=True))
