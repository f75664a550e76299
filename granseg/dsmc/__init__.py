"""DSMC of the Enskog(-Lorentz) equation for an intruder in a heated granular gas.

    simulate(scene)        one Scene (or a TOML path, built-in name or dict) -> its result:
                           Result (homogeneous box: gamma, zeta*, a2, D0*) or SlabResult
                           (walled slab or periodic box: the thermal diffusion factor Lambda)
    run_campaign(scene)    every point of a sweep, on local processes or a Dask cluster
    load_scene(scene)      parse and validate a scene: the one conversion to a Scene
    reanalyse(run_dir)     a stored run's result recomputed from its checkpoint (optionally
                           over its last batches) by the current estimators

A core (scene, dispatch, results, statistics, kernels + templates/, layout, units, rng,
threads, checkpoint, outputs, campaign, cli) and one wing per geometry: homogeneous/ and
slab/. See docs/DSMC.md, "Module layout".
"""
from .campaign import run_campaign
from .dispatch import reanalyse, simulate
from .homogeneous.analysis import Result
from .scene import Scene, builtin_names, load_scene
from .slab.result import SlabResult

__all__ = ["simulate", "run_campaign", "load_scene", "reanalyse", "Scene", "Result",
           "SlabResult", "builtin_names"]
