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
from typing import Any, Mapping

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


def stored_scene(root: Path) -> "dict[str, Any] | None":
    """The scene of the run stored in a run directory (result.json, else checkpoint.npz);
    None when there is none."""
    result = root / "result.json"
    if result.exists():
        return json.loads(result.read_text()).get("scene")
    if (root / "checkpoint.npz").exists():
        from .checkpoint import format_and_scene

        return format_and_scene(root / "checkpoint.npz")[1]
    return None


def _differences(old: Mapping[str, Any], new: Mapping[str, Any], prefix: str = "") -> list[str]:
    """'key: old -> new' for every dotted key whose value differs."""
    out = []
    for k in sorted(set(old) | set(new)):
        a, b = old.get(k), new.get(k)
        if isinstance(a, Mapping) and isinstance(b, Mapping):
            out += _differences(a, b, f"{prefix}{k}.")
        elif a != b:
            out.append(f"{prefix}{k}: {a!r} -> {b!r}")
    return out


def refuse_overwrite(out: "str | Path", scene: Scene) -> None:
    """ValueError when ``out/<scene label>/`` holds a run of other parameters: a second run
    of the same name with another --set value must not replace the first one's files. The
    same scene again is allowed (it reproduces the run: the seed is in the scene)."""
    root = Path(out) / scene.label()
    old = stored_scene(root)
    if old is None or old == scene.to_dict():
        return
    diff = _differences(old, scene.to_dict())
    shown = "; ".join(diff[:3]) + (f"; and {len(diff) - 3} more" if len(diff) > 3 else "")
    raise ValueError(f"{root} holds a run of other parameters ({shown}); give another --out "
                     "to keep both, or --force to replace it")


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
