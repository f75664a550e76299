"""DSMC of the homogeneous Enskog(-Lorentz) equation for an intruder in a heated granular gas.

    simulate(scene)        one Scene (or a TOML path, built-in name or dict) -> Result
    run_campaign(scene)    every point of a sweep, on local processes or a Dask cluster
    load_scene(scene)      parse and validate a scene: the one conversion to a Scene

Modules, one job each: scene (Scene: parse, validate, sweep points), layout (named slots
of the state arrays), kernels (+ templates/: one fragment per operator), setup (constants
and initial state), rng (seeding), run (the loop), statistics (estimators, Result),
outputs (files), checkpoint, campaign, cli. See docs/DSMC.md.
"""
from .campaign import run_campaign
from .run import simulate
from .scene import Scene, builtin_names, load_scene
from .statistics import Result

__all__ = ["simulate", "run_campaign", "load_scene", "Scene", "Result", "builtin_names"]
