"""simulate(): one Scene in, its geometry's result out; reanalyse(): a stored run again.

Each geometry is one module with ``run(scene, *, out, resume, progress, max_blocks,
threads)`` and ``reanalyse(scene, state, *, last_batches)``: "homogeneous" (granseg.dsmc.homogeneous.run), "slab" and "periodic"
(granseg.dsmc.slab.loop). A new geometry is a new wing plus its key in GEOMETRIES; the
wings import the core, never this module, so there is no import circle.
"""
from __future__ import annotations

import importlib
import json
from pathlib import Path
from typing import Any, Mapping, Union

from . import checkpoint, preflight
from .homogeneous.analysis import Result
from .scene import Scene, load_scene
from .slab.result import SlabResult

#: The module that runs each geometry (Scene.geometry).
GEOMETRIES = {"homogeneous": "granseg.dsmc.homogeneous.run", "slab": "granseg.dsmc.slab.loop",
              "periodic": "granseg.dsmc.slab.loop"}
#: What simulate returns: the homogeneous Result or a SlabResult.
AnyResult = Union[Result, SlabResult]


def simulate(scene: "Scene | str | Path | Mapping[str, Any]", *,
             out: "str | Path | None" = None, resume: bool = False, progress: bool = True,
             max_blocks: int | None = None, threads: int | None = None) -> AnyResult:
    """Run a single-point Scene and return its result: a Result for a homogeneous scene, a
    SlabResult for a slab or periodic box.

    A path, built-in name or dict is turned into a Scene first (the API's edge).
    threads: threads for the homogeneous candidate groups (default: numba's
    NUMBA_NUM_THREADS); the result does not depend on it (each group has its own random
    stream). out: directory for the run's files (checkpoint.npz, result.json, and
    timeseries.csv or profiles.csv), written as the run goes. resume: continue from out's
    checkpoint (bit-identical to an uninterrupted run). max_blocks: stop after this many
    blocks in this call (time slicing; the result then has complete=False and the
    checkpoint allows resumption).
    """
    sc = scene if isinstance(scene, Scene) else load_scene(scene)
    if sc.is_sweep:
        raise ValueError(f"scene {sc.name!r} declares a sweep over {sorted(sc.sweep)}; "
                         "run it with granseg.dsmc.run_campaign (or the CLI)")
    preflight.check(sc, announce=progress)  # refuse what cannot finish; a long run's cost
    wing = importlib.import_module(GEOMETRIES[sc.geometry])
    return wing.run(sc, out=out, resume=resume, progress=progress, max_blocks=max_blocks,
                    threads=threads)


#: The geometry of a checkpoint's format (granseg.dsmc.checkpoint); a wing that reads an
#: older format of its own has ``upgrade(fmt, scene_dict, state) -> (scene_dict, state)``.
_FORMATS = {checkpoint.FORMAT_HOMOGENEOUS: "homogeneous", checkpoint.FORMAT: "slab",
            checkpoint.FORMAT_SLAB_MIDPOINT: "slab"}


def reanalyse(run_dir: "str | Path", *, last_batches: int | None = None) -> AnyResult:
    """The result of a stored run recomputed from its checkpoint by the current estimators.

    run_dir: the run's directory (``<out>/<scene label>``, holding checkpoint.npz and, for
    a finished run, result.json). last_batches: analyse only the last that many production
    batches holding data (a slab's batches are stored; None: all of them). kernel and
    wall_time come from result.json when there is one (the checkpoint does not keep them).
    """
    root = Path(run_dir)
    path = root / "checkpoint.npz"
    if not path.exists():
        raise ValueError(f"run_dir {str(root)!r} holds no checkpoint.npz")
    fmt, scene_dict = checkpoint.format_and_scene(path)
    if fmt not in _FORMATS:
        raise ValueError(f"{path}: checkpoint format {fmt}; allowed: {sorted(_FORMATS)}")
    st = checkpoint.load(path, scene_dict, fmt)
    wing = importlib.import_module(GEOMETRIES[_FORMATS[fmt]])  # slab and periodic: one wing
    if hasattr(wing, "upgrade"):
        scene_dict, st = wing.upgrade(fmt, scene_dict, st)
    sc = load_scene(scene_dict)
    res = wing.reanalyse(sc, st, last_batches=last_batches)
    stored = root / "result.json"
    if stored.exists():
        old = json.loads(stored.read_text())
        res.kernel, res.wall_time = old.get("kernel", ""), old.get("wall_time", 0.0)
    return res
