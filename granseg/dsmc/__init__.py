"""DSMC of the homogeneous Enskog(-Lorentz) equation for an intruder in a heated granular gas.

    simulate(scene)        one scene (TOML path, built-in name or dict) -> Result
    run_campaign(scene)    every point of a sweep, on local processes or a Dask cluster
    load_scene(scene)      parse and validate a scene

See docs/DSMC.md for the physics, the units, the kernel specialization and checkpoints.
"""
from .campaign import run_campaign
from .scene import Scene, builtin_names, load_scene
from .simulate import Result, simulate

__all__ = ["simulate", "run_campaign", "load_scene", "Scene", "Result", "builtin_names"]
