"""simulate(): one Scene in, its geometry's result out; the geometries are the wings.

Each geometry is one module with ``run(scene, *, out, resume, progress, max_blocks,
threads)``: "homogeneous" (granseg.dsmc.homogeneous.run), "slab" and "periodic"
(granseg.dsmc.slab.loop). A new geometry is a new wing plus its key in GEOMETRIES; the
wings import the core, never this module, so there is no import circle.
"""
from __future__ import annotations

import importlib
from pathlib import Path
from typing import Any, Mapping, Union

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
    wing = importlib.import_module(GEOMETRIES[sc.geometry])
    return wing.run(sc, out=out, resume=resume, progress=progress, max_blocks=max_blocks,
                    threads=threads)
