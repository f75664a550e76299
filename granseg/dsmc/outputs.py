"""Files and progress of a run: its directory ``out/<scene label>/``, atomic writes, result.json,
the progress bar. Each geometry writes its own state files through these (checkpoint.npz,
timeseries.csv or profiles.csv); all writes are atomic (temporary file + os.replace), so an
interrupted run leaves the previous versions intact.
"""
from __future__ import annotations

import json
import os
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .scene import Scene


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

    @property
    def profiles(self) -> Path:
        return self.root / "profiles.csv"


def replace_atomic(path: Path, text: str) -> None:
    """Write text to path atomically (temporary file + os.replace)."""
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def write_result(files: RunFiles, res: Any) -> None:
    """result.json: the statistics of a complete run."""
    replace_atomic(files.json, json.dumps(res.summary(), indent=2, sort_keys=True))


def progress_bar(sc: Scene, total: int, initial: int):
    """The blocks' progress bar on stderr (tqdm; shown after 3 s) of one run."""
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, desc=sc.name, unit="block", file=sys.stderr,
                delay=3.0, leave=False)
