"""Checkpoints: the complete state of a run at a block boundary, in one .npz file.

Contents (homogeneous runs: format 5; slots named in granseg.dsmc.layout): the particle
rows ``gas`` and ``intr``, the gas group boundaries ``gb``, the xoshiro256** states ``rng``
(one per candidate group, then one per regrouping chunk), the per-group NTC remainders and
majorants ``carry``, the counters ``counts``, the step and block indices, every recorded
sample ``ts_*``, and the scene as JSON (the slab's state: granseg.dsmc.slab.setup.initial_state). Since
the kernels draw all their randomness from ``rng``, resuming from a checkpoint continues
the very same trajectory: a resumed run is bit-identical to an uninterrupted one.
Writes are atomic (temporary file + os.replace), so an interrupted write leaves the
previous checkpoint intact.
"""
from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np

#: The slab's: 6 since the cells carry the contact fraction of the kinetic equation.
FORMAT = 6
#: The slab's before that (chi0 at the midpoint, cells one column narrower): read through
#: the slab wing's ``upgrade`` (granseg.dsmc.slab.loop).
FORMAT_SLAB_MIDPOINT = 4
#: The homogeneous run's: 5 since the gas groups' sizes vary (``gb``) and the regrouping
#: draws from one stream per chunk.
FORMAT_HOMOGENEOUS = 5


def save(path: Path, arrays: dict[str, np.ndarray], scene: dict[str, Any],
         fmt: int = FORMAT) -> None:
    """Atomically write the state `arrays` and the `scene` they belong to (format fmt)."""
    path = Path(path)
    tmp = path.with_name(path.name + f".tmp{os.getpid()}")
    with open(tmp, "wb") as fh:
        np.savez(fh, _format=np.int64(fmt),
                 _scene=np.array(json.dumps(scene, sort_keys=True)), **arrays)
    os.replace(tmp, path)


def format_and_scene(path: Path) -> tuple[int, dict[str, Any]]:
    """(format, scene) of a checkpoint, whatever its format."""
    with np.load(Path(path), allow_pickle=False) as z:
        return int(z["_format"]), json.loads(str(z["_scene"]))


def scene_of(path: Path, fmt: int = FORMAT) -> dict[str, Any]:
    """The scene a checkpoint belongs to (ValueError for another format)."""
    with np.load(Path(path), allow_pickle=False) as z:
        if int(z["_format"]) != fmt:
            raise ValueError(f"{path}: checkpoint format {int(z['_format'])}, expected {fmt}")
        return json.loads(str(z["_scene"]))


def load(path: Path, scene: dict[str, Any], fmt: int = FORMAT) -> dict[str, np.ndarray]:
    """The arrays of a checkpoint; ValueError if it belongs to another scene or format."""
    with np.load(Path(path), allow_pickle=False) as z:
        if int(z["_format"]) != fmt:
            raise ValueError(f"{path}: checkpoint format {int(z['_format'])}, expected {fmt}")
        if json.loads(str(z["_scene"])) != json.loads(json.dumps(scene, sort_keys=True)):
            raise ValueError(f"{path}: checkpoint belongs to a different scene; "
                             "remove it or run without --resume")
        return {k: z[k].copy() for k in z.files if not k.startswith("_")}
